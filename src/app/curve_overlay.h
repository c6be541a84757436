// src/app/curve_overlay.h — sketched curves drawn over the 3D view with QPainter, and the mapping
// between a curve's own view-plane coordinates and the viewport's pixels.
//
// A curve lives on the view plane of the camera it was drawn with (SceneCurve::view). In a view
// whose screen plane is parallel to that one (same u and v axes; pan and zoom may differ) the
// curve is shown as drawn and can be edited. In any other view it is shown projected (its
// points taken to the world with their own view, then projected with the current camera),
// dashed and grey, and is not editable there: E or the curve's view brings it back.
#pragma once
#include <QColor>
#include <QPointF>

#include "core/doc/document.h"

class QPainter;

namespace easytoy {

class Viewport;

//! True when the curve's view plane is parallel to the current camera's, so its (u, v) map to
//! the screen without distortion and the mouse can edit it.
bool editable_here(const SceneCurve& curve, const Camera& now);
//! Widget pixel of a point given in the curve's own view-plane coordinates.
QPointF curve_to_pixel(const Viewport& viewport, const Camera& now, const SceneCurve& curve, Vec2 uv);
//! The curve-plane point under a widget pixel (meaningful when editable_here()).
Vec2 pixel_to_curve(const Viewport& viewport, const Camera& now, const SceneCurve& curve, QPointF px);

struct CurveLook {
    QColor color{0x33, 0x41, 0x5c};
    double width_px = 2.0;
    bool control_points = false;  //!< squares at the control points and the dashed control polygon
    bool filled_points = false;   //!< the squares filled with the curve's colour (the active curve)
    int hot_point = -1;           //!< this control point drawn larger (under the cursor or dragged)
};

//! Draws `shape` (the curve itself, or an edited copy of it during a drag) in the curve's plane.
//! Curves not editable_here() are drawn projected, dashed, without control points.
void draw_curve(QPainter& p, const Viewport& viewport, const Camera& now, const SceneCurve& curve,
                const BSplineCurve& shape, const CurveLook& look);

//! The overlay other tools show: the curves that are not (yet) the outline or a hole of an
//! object, thin and without control points. Inflated curves are hidden outside the Sketch tool,
//! the object shows them.
void draw_free_curves(QPainter& p, const Viewport& viewport, const Document& doc);

//! True when the curve is the outline or a hole of some object.
bool is_inflated(const Document& doc, const std::string& curve_id);
//! Whether the curve is one a part was drawn from before an edit baked it (a merge, a cut…): the
//! part no longer follows it, so the Sketch tool neither shows nor edits it.
bool is_baked(const Document& doc, const std::string& curve_id);

}  // namespace easytoy
