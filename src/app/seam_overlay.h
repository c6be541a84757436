// src/app/seam_overlay.h — the seams drawn over the 3D view: each object's sewing lines projected
// into the current view (the side facing the viewer solid, the far side dotted), with labels.
#pragma once
#include <QPointF>

#include <vector>

#include "core/doc/document.h"

class QPainter;

namespace easytoy {

class Viewport;

//! A seam anchor in widget pixels, and whether its surface faces the viewer.
struct ScreenPoint {
    QPointF px;
    bool front;
};
std::vector<ScreenPoint> seam_on_screen(const Viewport& viewport, const Camera& cam, const SceneObject& o, const Seam& s);

//! Draws every visible object's seams with their labels.
void draw_seams(QPainter& p, const Viewport& viewport, const Document& doc);

//! Draws seams proposed for `object` (not in the document yet) in the proposal colour, magenta.
void draw_proposed_seams(QPainter& p, const Viewport& viewport, const Document& doc, const std::string& object,
                         const std::vector<Seam>& seams);

}  // namespace easytoy
