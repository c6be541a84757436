// src/core/ops/symmetrize.h — 3D symmetrization (the paper's "Symmetrization", Figure 5b/c): the
// part of an object on one side of a plane is kept, mirrored and joined to itself.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

//! A mirror plane: through `point`, with unit `normal` pointing to the side that is kept.
struct MirrorPlane {
    Vec3 point;
    Vec3 normal;
};

struct SymmetrizeOptions {
    //! Fair a band on both sides of the plane so the halves meet without a crease (the seam is
    //! invisible); the band stays exactly symmetric. Off: the halves meet at whatever angle the
    //! kept half reached the plane with.
    bool smooth_seam = true;
    //! Half-width of that band in mm; 0 chooses 2 × the mean edge length near the plane.
    double seam_radius_mm = 0;
    //! Name used in messages ("the body").
    std::string name = "the object";
    //! Polled (with 0) during the checks of the result; false cancels (OperationCancelled).
    Progress progress = {};
};

struct SymmetrizeResult {
    Mesh mesh;
    //! mirror[v] is the vertex at v's mirror image (itself for vertices on the plane).
    std::vector<VertexId> mirror;
    bool seam_smoothed = false;
    std::vector<std::string> notes;
};

//! Keeps the part of `mesh` on the normal's side of `plane`, mirrors it and joins the halves
//! along the plane. The plane must be given in a frame where the mirror is meant to be exact
//! (the world): the mesh and the plane share coordinates. Vertices closer to the plane than 1e-6
//! of an edge are first pushed off it by that much, so every vertex on the plane lies inside an
//! edge that crossed it (which makes the join a 2-manifold) and no piece is degenerate.
//! Cost: O(n), plus a sparse solve over the seam band.
//! \pre  mesh is a closed 2-manifold (checked)
//! \post validate(mesh).ok; for every vertex v, the mirror image of v is the vertex mirror[v],
//!       within 1e-9 of the object's size; vertices on the plane lie on it exactly (in the plane's
//!       frame)
//! \throw TopologyError for an open or non-manifold input, a plane that misses the object (one
//!        side empty), or a result that is not a clean solid (an input that intersects itself)
//! \throw InvalidInput for a zero normal
SymmetrizeResult symmetrize(const Mesh& mesh, const MirrorPlane& plane, const SymmetrizeOptions& options = {});

}  // namespace easytoy
