// src/core/ops/smooth.h — umbrella-operator (uniform Laplacian) smoothing.
//
// Each iteration moves every vertex a fraction `strength` of the way to the average of its
// neighbours (Jacobi order). The uniform weights even out edge lengths, which round plush shapes
// want (the paper's choice). Locally, each vertex's step is scaled by a weight that rises from 0 on
// the region's border to 1 `fade_rings` edge rings inside, so the smoothed patch joins the rest
// without a crease and everything outside stays exactly as it was.
#pragma once
#include "core/mesh/mesh.h"
#include "core/ops/mesh_arrays.h"
#include "core/ops/region.h"
#include "core/util/progress.h"

namespace easytoy {

struct SmoothOptions {
    int iterations = 10;           //!< 1..10000
    double strength = 0.5;         //!< fraction of the umbrella vector per iteration, (0, 1]
    bool tangential = false;       //!< move only within the tangent plane: evens edges, keeps the shape
    bool preserve_volume = true;   //!< restore the enclosed volume (umbrella smoothing shrinks)
    int fade_rings = 3;            //!< local: edge rings over which the weight rises from 0 to 1
    //! Called every iteration; false cancels (OperationCancelled, the mesh unchanged).
    Progress progress = {};
};

//! Smooths the whole mesh, or the faces of `region` (their vertices off the region's border).
//! Connectivity is unchanged; only positions move. O(iterations · V) on a CSR adjacency.
//! \pre mesh is a closed 2-manifold
//! \post vertices outside the region and on its border keep their positions bit for bit
//! \throw InvalidInput for options out of range or a region naming faces not in the mesh;
//!        TopologyError if the mesh is open or non-manifold; OperationCancelled when
//!        options.progress says stop (the mesh is then unchanged)
void smooth(Mesh& mesh, const Region& region = {}, const SmoothOptions& options = {});

}  // namespace easytoy
