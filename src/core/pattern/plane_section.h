// src/core/pattern/plane_section.h — the curves where a plane crosses a patch: the candidate
// seams of "Suggest seams" (pattern/suggest_seams.h), which cuts pieces by planar sections.
//
// Contract: every patch edge whose ends lie on opposite sides of the plane (a vertex on the plane
// counts as in front) is crossed once, at the point where the plane meets it; every triangle with
// corners on both sides joins its two crossed edges. The crossings chain into curves: an arc runs
// from a boundary edge to a boundary edge, a loop closes inside the patch. A crossing within 2 %
// of an edge from an interior vertex is moved onto that vertex (no sliver triangles when the
// seam is cut in; consecutive equal points are merged). O(patch size).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

struct SectionPoint {
    Vec3 position;              //!< object-local, mm, on the patch
    std::uint32_t triangle = 0; //!< a patch triangle it lies on (in its closure)
};

struct SectionCurve {
    std::vector<SectionPoint> points;  //!< in order along the curve (a loop does not repeat its first)
    bool closed = false;               //!< a loop; else an arc whose ends lie on boundary edges
    //! For an arc, per end (front, back): the boundary loop (index into patch.boundary_loops) and
    //! the seam of the boundary edge it ends on (patch.boundary_seam, -1 for an open border).
    std::array<int, 2> end_loop{-1, -1};
    std::array<int, 2> end_seam{-1, -1};
    double length = 0;  //!< 3D length along the points, mm
};

//! The section of `patch` by the plane through `origin` with normal `normal` (need not be unit).
//! Returns no curve when the plane misses the patch or the normal is zero.
std::vector<SectionCurve> plane_section(const Patch& patch, Vec3 origin, Vec3 normal);

}  // namespace easytoy
