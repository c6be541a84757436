// src/core/ops/boolean.h — Boolean operations on closed solids with exact predicates (the paper's
// "Boolean Operations", done with CGAL's corefinement instead of floating-point tracing).
//
// The paper gives up with "Wrong placement" whenever its tolerance-based tracing meets contact.
// Here every intersection is decided exactly; what is refused is only what cannot make a clean
// solid worth sewing: inputs that are not solids, parts that do not meet, parts that only touch
// (face to face, along a line, at a point, or tangentially so the overlap is a sliver), and one
// part lying wholly inside the other. Each refusal is a TopologyError whose message says what is
// wrong and what to do; nothing is changed.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

//! Options for merge(). Defaults: a small blended fillet along the intersection curve.
struct MergeOptions {
    //! Refine and fair a narrow band around the intersection curve so the parts meet in a smooth
    //! fillet, as sewn stuffed parts do. If the faired band would break the solid (very thin
    //! parts), the sharp union is kept and a note says so.
    bool blend = true;
    //! Half-width of the blended band in mm; 0 chooses 3 × the mean edge length along the curve.
    double blend_radius_mm = 0;
    //! Overlap volume below this fraction of the smaller part counts as "only touching".
    double min_overlap_fraction = 1e-3;
    //! Check the whole of each input for self-intersections (O(n log n) more). Off, only the
    //! faces near the intersection are checked (by the corefinement itself); a fold elsewhere is
    //! not touched by the merge and stays as it was.
    bool check_whole_inputs = false;
    //! Corefine the whole parts with CGAL instead of the faces near the other part only (the
    //! default, boolean.cpp: the same union, 40 % of the time for two 130k-triangle parts, with
    //! this as its fallback wherever it cannot decide). Tests compare the two.
    bool whole_corefinement = false;
    //! Names used in messages ("the body", "the head").
    std::array<std::string, 2> names{"the first part", "the second part"};
    //! Called with the fraction done, also from inside the corefinement; false cancels the merge
    //! (OperationCancelled), leaving the inputs as they were.
    Progress progress = {};
};

struct MergeResult {
    Mesh mesh;                         //!< the union, compacted
    double volume_a = 0, volume_b = 0;  //!< of the inputs (mm³)
    double volume_overlap = 0;         //!< vol(A ∩ B) = vol(A) + vol(B) − vol(A ∪ B) before blending
    double volume_union = 0;           //!< of the sharp union, before blending
    std::size_t curve_edges = 0;       //!< edges on the intersection curve
    //! The intersection curve's closed loops on the sharp union (mm, the inputs' frame; the
    //! first point not repeated), where the parts join: one loop where a leg meets a body, two
    //! where a handle's ends do. Pieces of curve between points where it branches are left out.
    //! The same loops, points and order in every run.
    std::vector<std::vector<Vec3>> curves;
    bool blended = false;
    double blend_radius_mm = 0;        //!< the fillet's half-width when blended, else 0
    std::vector<std::string> notes;    //!< facts worth telling the user (a skipped blend…)
};

//! The union of two closed solids given in the same coordinates: one closed, outward-oriented
//! 2-manifold without self-intersections or degenerate faces. Properties of the inputs' elements
//! are not carried over (no paint or seam lives in mesh properties yet).
//! Cost: O(n_a + n_b) for the input checks (both parts at once on two cores), for finding the
//! faces near the other part and for joining the union, O(near log near) for corefining those
//! faces, plus O(band) for the blend: about 60 ms for two 20k-triangle parts and 0.32 s for two
//! 130k ones (bench/boolean_bench; the whole corefinement, the fallback, took 0.1 and 0.62 s).
//! \pre  nothing: the inputs are checked (closed, 2-manifold, outward, no degenerate face, no
//!       self-intersection where they meet, or anywhere with check_whole_inputs) and refused
//!       otherwise
//! \post validate(result.mesh).ok when the inputs do not intersect themselves anywhere; the
//!       result is checked (O(n), and for self-intersections near the intersection curve, where
//!       the merge changed the surface)
//! \throw TopologyError for inputs that are not solids, and for placements that cannot give a
//!        clean solid (see the file comment); the message names the part and suggests the fix
//! \throw InvalidInput for empty inputs or a negative blend radius
MergeResult merge(const Mesh& a, const Mesh& b, const MergeOptions& options = {});

struct CheckSolidOptions {
    //! Polled (with 0) during the self-intersection test; false cancels (OperationCancelled).
    Progress progress = {};
};

//! Throws TopologyError (naming `name`) unless `mesh` is a closed, outward-oriented 2-manifold
//! without degenerate faces or self-intersections. O(n log n).
//! \throw OperationCancelled when options.progress says stop
void check_solid(const Mesh& mesh, const std::string& name, const CheckSolidOptions& options = {});

struct SplitOptions {
    //! Called with the fraction done, from inside the corefinement; false cancels (OperationCancelled).
    Progress progress = {};
};

//! The two sides of a solid split by another closed solid (the cut's swept stroke).
struct SolidSplit {
    Mesh inside;   //!< solid ∩ cutter
    Mesh outside;  //!< solid − cutter
};

//! Splits `solid` by `cutter` (both closed solids in the same coordinates). Faces that come from
//! the cutter's surface (the caps closing each side) carry the face property "f:cap" = true.
//! Either side may be empty (the cutter misses the solid or contains it).
//! Cost: one corefinement, O((n + m) log).
//! \pre  `solid` passes check_solid(); `cutter` is a closed solid
//! \throw TopologyError if a side would not be a 2-manifold (the cutter only grazes the solid)
//! \throw OperationCancelled when options.progress returns false
SolidSplit split_by_solid(const Mesh& solid, const Mesh& cutter, const SplitOptions& options = {});

//! The intersection A ∩ B of two closed solids (used to check merges: vol(A ∪ B) = vol(A) +
//! vol(B) − vol(A ∩ B)); empty when they do not overlap. One corefinement, O((n + m) log).
//! \throw TopologyError if it is not a 2-manifold (the solids only touch) or an input intersects itself
Mesh intersect(const Mesh& a, const Mesh& b);

//! Signed volume by the divergence theorem (mm³); positive for an outward closed solid. O(n).
double mesh_volume(const Mesh& mesh);

}  // namespace easytoy
