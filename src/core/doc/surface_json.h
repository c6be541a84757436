// src/core/doc/surface_json.h — the stored form of what lies on an object's surface: paint
// layers and seams (project files, recovery files, undo). The editable source (curve, points,
// camera, colour, width) is JSON; the anchored surface paths are one binary buffer per object
// (exact doubles), because a painted toy has tens of thousands of anchors.
//
// Anchor buffer: "ETANCH1\0", u64 path count, then per path u64 anchor count and per anchor
// u32 face, 3 f64 barycentric, 3 f64 point, 3 f64 normal (little-endian).
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/surface_anchor.h"
#include "core/paint/paint_layer.h"
#include "core/pattern/pattern_settings.h"
#include "core/pattern/seam.h"

namespace easytoy {

//! Without the path. \throw InvalidInput naming the field
nlohmann::json paint_layer_to_json(const PaintLayer& layer);
PaintLayer paint_layer_from_json(const nlohmann::json& j);
nlohmann::json seam_to_json(const Seam& seam);
Seam seam_from_json(const nlohmann::json& j);

nlohmann::json pattern_settings_to_json(const PatternSettings& s);
//! Missing fields keep their defaults. \throw InvalidInput naming the field
PatternSettings pattern_settings_from_json(const nlohmann::json& j);
PaintKind parse_paint_kind(const std::string& s);
const char* paint_kind_name(PaintKind k);

std::string anchors_to_bytes(const std::vector<const std::vector<SurfaceAnchor>*>& paths);
//! \throw InvalidInput naming `where` if the buffer is damaged, has another number of paths than
//!        `expected_paths`, a face index >= face_count or a non-finite number. Never allocates
//!        more than the buffer's size justifies.
std::vector<std::vector<SurfaceAnchor>> anchors_from_bytes(std::string_view bytes, std::size_t expected_paths,
                                                           std::size_t face_count, const std::string& where);

}  // namespace easytoy
