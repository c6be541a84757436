// src/core/pattern/squashed_parts.h — the parts of a flat layout squashed to (nearly) nothing.
//
// A piece that contains a closed sock (a limb, a finger, a tail that no seam opens) cannot lie
// flat: ARAP folds the sock over itself and the fold repair (pattern/flatten) collapses it, so its
// triangles come out with a small fraction of their 3D area. Such a part is where the piece needs
// a seam along it (pattern/suggest_seams cuts through it lengthwise); the rest of the piece may be
// laid out well.
//
// Contract: a triangle is squashed when its signed flat area is under `share` of its 3D area
// (flipped ones too); squashed triangles sharing an edge form a part. Parts come largest first
// (by 3D area, mm²; ties by their first triangle). O(n) in the triangles (a hash of their edges).
#pragma once
#include <cstdint>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

struct SquashedPart {
    std::vector<std::uint32_t> triangles;  //!< indices into patch.triangles, ascending
    double area_mm2 = 0;                   //!< their 3D area
};

//! \throw InvalidInput if uv does not have one point per patch vertex, or share is not in (0, 1]
std::vector<SquashedPart> squashed_parts(const Patch& patch, const std::vector<Vec2>& uv, double share = 0.1);

}  // namespace easytoy
