// src/core/ops/refine.h — 1:4 refinement, globally or inside a region (1:2 around it).
#pragma once
#include "core/mesh/mesh.h"
#include "core/ops/mesh_arrays.h"
#include "core/ops/region.h"
#include "core/util/progress.h"

namespace easytoy {

//! Options for refine(). Defaults give the paper's plain 1:4 split (new vertices at edge midpoints).
struct RefineOptions {
    //! Loop subdivision: new vertices by the 3/8–1/8 edge rule, old ones by Loop's β rule. Locally
    //! the rules apply where their whole stencil is split; elsewhere points stay / are midpoints.
    bool loop_positions = false;
    //! Called with the fraction done; false cancels (OperationCancelled, the mesh unchanged).
    Progress progress = {};
};

//! Splits every face of `region` 1:4 and the faces bordering it 1:2, so the result is conforming
//! (no T-junctions). An empty region means the whole mesh (F → 4F faces, V → V + E vertices).
//! A face outside the region with two or three split edges joins the 1:4 set (red–green closure),
//! so every remaining neighbour has exactly one split edge. Old vertices keep their indices; new
//! vertices follow. O(F).
//! \pre mesh is a closed 2-manifold, compact when a region is given
//! \post faces not in the (closed) 1:4 set and not beside it are unchanged; without Loop
//!       positions no old vertex moves
//! \throw InvalidInput if the region names faces not in the mesh; TopologyError if not closed;
//!        OperationCancelled when options.progress says stop (the mesh is then unchanged)
void refine(Mesh& mesh, const Region& region = {}, const RefineOptions& options = {});

//! Loop's β for an old vertex of valence n: (1/n)(5/8 − (3/8 + cos(2π/n)/4)²).
double loop_beta(int n);
//! The point an old vertex of valence n converges to under repeated Loop subdivision:
//! (1 − n·χ) p + χ Σ neighbours, χ = 1 / (3/(8β) + n).
Vec3 loop_limit_position(Vec3 p, const std::vector<Vec3>& neighbours);

}  // namespace easytoy
