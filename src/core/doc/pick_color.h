// src/core/doc/pick_color.h — the eyedropper: the colour under a view-plane point.
#pragma once
#include <optional>
#include <string>

#include "core/doc/document.h"

namespace easytoy {

//! The reference image's pixel under `at` (view-plane mm, current camera).
//! \throw InvalidInput when there is no reference image or `at` is outside it
Color pick_background_color(const Document& doc, Vec2 at);
//! The painted colour of the nearest visible object surface under `at` (paint layers included).
//! \throw InvalidInput when no object is under the point
Color pick_surface_color(const Document& doc, Vec2 at);

struct PaintLayerHit {
    std::string object;
    std::string layer;
};
//! The topmost visible paint layer that colours the surface point under `at`, if any.
std::optional<PaintLayerHit> paint_layer_at(const Document& doc, Vec2 at);

}  // namespace easytoy
