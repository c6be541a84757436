// src/core/pattern/flatten_overlap.h — the overlap penalty of the flattening (issue 9: "an
// overlap penalty so that no piece overlaps itself. No flipped triangles.").
//
// ARAP keeps lengths; it does not know that a flat piece must not lie on itself. A strip that
// winds more than a full turn, a shape whose isometric flattening closes past 360°, or a cap
// relaxed too far folds its outline over itself, and such a piece cannot be cut. This relaxes
// the layout again with a penalty on the outline that pushes the overlapping parts apart.
//
// Contract: remove_overlaps(patch, loop, uv, springs, options) with `uv` a fold-free layout of a
// disk patch (every triangle counter-clockwise) and `loop` its boundary loop (patch on the left):
//  - Contacts, found through a uniform grid of the boundary segments (each cell about the mean
//    segment length) and one of the triangles: (a) two boundary segments that cross; (b) when
//    some do, a boundary vertex lying inside the piece (the point just outside it is in a
//    triangle); (c) a boundary vertex closer than options.margin_mm to a boundary segment that
//    is not next to it along the outline (3D arc distance along the loop more than max(8
//    margins, 3 mean segment lengths): the two sides of a narrow dart may be that close near its
//    tip, neighbours along a bend are not contacts).
//  - Relaxation: projective-dynamics local/global steps of the same energy as flatten (ARAP with
//    cotangent weights, the boundary springs given) plus, for every vertex that has been in a
//    contact, w·|x − target|², w = options.weight × the stiffness of an ARAP edge. Targets, from
//    the current layout in every step: a vertex inside the piece a quarter of a mean segment
//    along its own inward normal (overlapping parts retract from each other); the end of a
//    crossing segment that lies on the inner side of the other one, out past it; a near contact,
//    the vertex and the segment's ends apart to the margin; any other vertex of the set, where it
//    is. The matrix is factorised again only when a vertex joins the set.
//  - No flipped triangles: a step that would flip a triangle is shortened (halved, up to 12
//    times) toward the previous fold-free layout; if it still flips, the relaxation stops there.
//  - Once no segments cross (then `resolved`), up to 20 more steps let near contacts open to the
//    margin; the last layout without a crossing is returned. After options.max_iterations
//    without one, the last fold-free layout is returned and `resolved` is false (flatten then
//    reports boundary_overlaps). A layout whose outline does not cross itself at the start is
//    returned untouched (iterations 0): well-behaved pieces pay only the O(B) grid check.
//  - `options.progress` is called with the fraction of max_iterations done, 0..1; when it
//    returns false, remove_overlaps throws OperationCancelled.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/util/progress.h"
#include "core/pattern/patch.h"

namespace easytoy {

struct OverlapOptions {
    double margin_mm = 0.5;  //!< outline parts not adjacent along it are kept this far apart
    //! Contact stiffness relative to an ARAP edge's. Stiffer contacts move the outline ahead of
    //! the interior and fold triangles (on the spiral test: 50 folds, 3–5 resolve in ~35 steps);
    //! flatten tries stiffer ones only where this one does not part the outline.
    double weight = 3;
    int max_iterations = 400;
    //! Called with the fraction done; false cancels (OperationCancelled).
    Progress progress = {};
};

//! flatten's boundary springs: edges[k] (along the loop) pulled toward length[k] with `weight`
//! (0: none).
struct BoundarySprings {
    std::span<const std::array<std::uint32_t, 2>> edges;
    std::span<const double> length;
    double weight = 0;
};

struct OverlapResult {
    int iterations = 0;   //!< local/global steps run
    int contacts = 0;     //!< vertices that were pushed
    bool resolved = true; //!< the outline neither crosses itself nor has a vertex inside the piece
};

//! See the contract above. Throws InvalidInput if uv or loop do not fit the patch.
OverlapResult remove_overlaps(const Patch& patch, std::span<const std::uint32_t> loop, std::vector<Vec2>& uv,
                              const BoundarySprings& springs, const OverlapOptions& options = {});

//! Whether two segments of the outline (not sharing a vertex) cross, through the same grid:
//! O(B) for an outline that does not fold much. A fold-free disk whose outline does not cross
//! itself is embedded, so this is the overlap test.
bool outline_overlaps(std::span<const std::uint32_t> loop, const std::vector<Vec2>& uv);

}  // namespace easytoy
