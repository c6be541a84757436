// src/core/pattern/flatten.h — lays a disk-shaped patch flat, preserving lengths
// (paper: "2D Pattern Generation", energy-based unwrapping; issue 9 "Flattening").
//
// Contract:
//  - Input: a Patch (pattern/patch.h) of disk topology: Euler characteristic 1 and exactly one
//    boundary loop, edge-manifold, consistently oriented. Anything else is refused with a
//    TopologyError naming the patch and telling where a seam is needed (a closed patch needs a
//    seam to open it; a patch with several boundary loops needs a seam joining them, with the
//    nearest points of the loops in the message). Bad indices are InvalidInput.
//  - Method: an initial layout (LSCM, own, complex Hermitian Eigen sparse; or the paper's
//    triangle-by-triangle unfolding, see FlattenStart), then ARAP (Liu et al. 2008: local best
//    rotations, global Poisson solve with one SimplicialLDLT factorisation) with extra springs on
//    the boundary (seam) edges whose targets are their 3D lengths (times the seam's seam_ratio)
//    along their current 2D directions; the springs share the constant matrix, so it is still
//    factorised once. Result: every seam side keeps its 3D length (within ~0.1 % on a sphere
//    gore), so the two sides of a seam come out the same length when sewn — at the price of more
//    interior strain on a doubly curved patch (a sphere gore: 3.1 % mean instead of ARAP's 1.1 %;
//    no flat piece can keep both). flatten_patches.h instead ties the two sides of each seam to
//    each other at the ratio ARAP wants, which keeps the interior at ARAP's strain.
//  - Checks: flipped (inverted or degenerate) triangles are repaired (local untangling, then a
//    guaranteed fold-free Tutte-based restart if needed): the output never has flipped triangles.
//    A boundary that crosses itself (the piece overlapping itself) is relaxed again with the
//    overlap penalty of flatten_overlap.h (unless options.remove_overlaps is off), still without
//    flipped triangles; where its default contact stiffness cannot part the outline (the seam
//    springs resist it), again from the same layout with stiffer contacts (×10/3, then ×10);
//    what remains is detected (layout_check.h) and reported in FlatPatch::boundary_overlaps.
//  - Output: uv per patch vertex in mm, counter-clockwise as the patch is seen from outside;
//    face_strain, mean/max edge strain (pattern/strain.h) and the report fields.
//  - `options.progress` (util/progress.h) is called with the fraction done; when it returns
//    false, flatten throws OperationCancelled and returns nothing (there is no partial result;
//    the input is const anyway).
#pragma once
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "core/util/progress.h"
#include "core/pattern/patch.h"

namespace easytoy {

//! The initial layout that ARAP starts from.
enum class FlattenStart {
    Lscm,    //!< least-squares conformal map: one more factorisation, but close to the result
    Unfold,  //!< the paper's triangle-by-triangle unfolding (least squares): cheaper to make,
             //!< more ARAP iterations to converge
};

struct FlattenOptions {
    FlattenStart start = FlattenStart::Lscm;
    int max_iterations = 400;      //!< ARAP local/global iterations at most
    double tolerance = 1e-5;       //!< stop when the energy drops by less than this fraction
    bool keep_seam_lengths = true; //!< the boundary springs (off: plain ARAP)
    double seam_weight = 5000;     //!< spring stiffness relative to the ARAP stiffness of an edge
    //! Per seam index (Patch::boundary_seam): the target 2D/3D length ratio of its boundary edges;
    //! missing or <= 0: 1 (the 3D length). Open borders (-1) keep their 3D length.
    std::vector<double> seam_ratio;
    //! Per boundary edge, sorted by key: (i << 32 | j) for the edge from patch vertex i to j as
    //! the boundary runs, and its target 2D/3D ratio; overrides seam_ratio where given (> 0).
    //! flatten_patches aims each edge at a ratio that varies along its seam.
    std::vector<std::pair<std::uint64_t, double>> edge_ratio;
    //! flatten_patches: the two sides of a seam must agree within this fraction.
    double seam_tolerance = 0.003;
    //! A start layout (one point per vertex, fold-free) instead of LSCM: for re-flattening.
    std::vector<Vec2> initial_uv;
    //! The overlap penalty (flatten_overlap.h) after ARAP when the outline crosses itself.
    bool remove_overlaps = true;
    double overlap_margin_mm = 0.5;
    //! Strain peaks spread by reweighted ARAP after the rest (flatten.cpp, spread_peaks). Off,
    //! with remove_overlaps off too, for a layout only measured or refined further (suggest_seams'
    //! candidates, flatten_patches' first pass): a third to half of the cost of a piece.
    bool spread_peaks = true;
    //! Called with the fraction done; false cancels (OperationCancelled). Not an input of the
    //! layout: operator== does not compare it (flatten_patches remembers results by options).
    Progress progress = {};
    //! flatten_patches: the patches laid out on this many threads at once (0: every core,
    //! util/parallel.h). Not an input of the layout either (the same on one core as on two).
    std::size_t threads = 0;
    friend bool operator==(const FlattenOptions& a, const FlattenOptions& b) {
        auto inputs = [](const FlattenOptions& o) {
            return std::tie(o.start, o.max_iterations, o.tolerance, o.keep_seam_lengths, o.seam_weight, o.seam_ratio,
                            o.edge_ratio, o.seam_tolerance, o.initial_uv, o.remove_overlaps, o.overlap_margin_mm,
                            o.spread_peaks);
        };
        return inputs(a) == inputs(b);
    }
};

//! Flattens `patch`; see the contract above. Throws TopologyError, InvalidInput, SolverError,
//! OperationCancelled.
FlatPatch flatten(const Patch& patch, const FlattenOptions& options = {});

}  // namespace easytoy
