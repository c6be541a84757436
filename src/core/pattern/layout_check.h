// src/core/pattern/layout_check.h — what is wrong with a flat layout of a patch: flipped
// triangles and an outline that crosses itself (a piece that overlaps itself cannot be cut).
#pragma once
#include <cstddef>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

//! What is wrong with a flat layout: triangles with signed area <= 0 and pairs of boundary
//! segments (not sharing a vertex) that cross.
struct LayoutCheck {
    std::size_t flipped_triangles = 0;
    std::size_t boundary_crossings = 0;
    //! On the model (the patch's 3D positions): the middle of the first crossing's two segments.
    Vec3 first_crossing;
    //! On the model: the middles of the first crossing's two segments, each on its own stretch
    //! of the outline (far apart on a piece laid out in a curl, which a cut between them opens).
    Vec3 first_crossing_sides[2];
};
//! The outline is found from the triangles (edges used once). Sweep over x: O(n log n) for an
//! outline that does not fold much. Throws InvalidInput if uv does not fit the patch.
LayoutCheck check_layout(const Patch& patch, const std::vector<Vec2>& uv);
//! How many of `patches`, laid out as `flats` (index for index), have an outline that crosses
//! itself (check_layout). Patches without a layout count as not crossing.
int crossing_pieces(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats);

}  // namespace easytoy
