// src/core/ops/simplify.h — quadric error metric simplification (Garland–Heckbert), globally or
// inside a region.
//
// Edges collapse cheapest first (within 1% of cost: a bucket queue with lazy invalidation) to the point that minimises
// the sum of the area-weighted plane quadrics of both ends. A collapse is refused when it would
// break the surface: the link condition (the two ends share exactly the two opposite vertices,
// so the result stays a closed 2-manifold), or a neighbouring face that would turn its normal by
// more than `max_normal_turn_deg` or become degenerate (no flipped faces). Arrays, not the
// halfedge structure, are edited; the Mesh is rebuilt once at the end.
#pragma once
#include <cstddef>

#include "core/mesh/mesh.h"
#include "core/ops/mesh_arrays.h"
#include "core/ops/region.h"
#include "core/util/progress.h"

namespace easytoy {

struct SimplifyOptions {
    //! Faces the whole mesh should have afterwards; 0: use `ratio` instead.
    std::size_t target_faces = 0;
    //! Fraction of the faces in scope (the region, or the whole mesh) to keep, (0, 1].
    double ratio = 0.5;
    //! A collapse may turn a neighbouring face's normal by at most this much.
    double max_normal_turn_deg = 60;
    //! Called with the fraction done; false cancels (OperationCancelled, the mesh unchanged).
    Progress progress = {};
};

struct SimplifyResult {
    std::size_t faces = 0;      //!< faces afterwards
    bool reached_target = true; //!< false when no further collapse was allowed before the target
};

//! Simplifies the whole mesh, or only the faces of `region`: its border vertices stay where they
//! are and the faces outside keep their vertices' positions bit for bit (only vertices whose
//! faces all lie in the region are removed or moved). O(F log F).
//! \pre mesh is a closed 2-manifold, compact when a region is given
//! \post a closed 2-manifold with no flipped face; old vertex order kept among the survivors
//! \throw InvalidInput for a target out of range or a region naming faces not in the mesh;
//!        TopologyError if the mesh is open or non-manifold; OperationCancelled when
//!        options.progress says stop (the mesh is then unchanged)
SimplifyResult simplify(Mesh& mesh, const Region& region = {}, const SimplifyOptions& options = {});

}  // namespace easytoy
