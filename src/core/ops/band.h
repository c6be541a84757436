// src/core/ops/band.h — local surface work around a curve: selecting a band, re-meshing a patch,
// fairing a set of vertices. Shared by merge (the blended fillet), cut (the caps) and symmetrize
// (the seam at the mirror plane).
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/ops/deform_check.h"

namespace easytoy {

//! The band around a curve: vertices within Euclidean distance `radius` of any of `points` (the
//! sampled curve) that are reached from `seeds` (vertices on or near it) through such vertices.
//! O(band + m) with a uniform grid of cell `radius`; the rest of the mesh is not visited.
std::vector<VertexId> band_vertices(const Mesh& mesh, const std::vector<Vec3>& points, double radius,
                                    const std::vector<VertexId>& seeds);

// faces_around(mesh, vertices), the faces with a corner in `vertices`: core/ops/deform_check.h.

//! Mean length of the edges with an end in `vertices` (of all edges when `vertices` is empty).
double mean_edge_length(const Mesh& mesh, const std::vector<VertexId>& vertices = {});

//! Isotropic re-meshing of the patch `faces` towards edge length `edge` (CGAL, `iterations`
//! rounds, on a copy of the patch), projected back onto the patch as it was, then swapped in. The
//! patch border is kept exactly (not split, not moved). O(patch). The old faces, edges and inner
//! vertices stay in the mesh as removed elements until Mesh::compact(), so other handles stay
//! valid; `patch_vertices`, if given, receives the new patch's vertices. A patch that is not a
//! 2-manifold on its own (it pinches at a vertex) is left as it is. Returns false if the new
//! faces could not be put back; the mesh is then unusable, so callers work on a copy. Edges
//! where the surface turns by more than `keep_creases_deg` (0: none) are kept as they are too,
//! so a crease is not rounded off.
bool remesh_patch(Mesh& mesh, const std::vector<FaceId>& faces, double edge, unsigned iterations = 3,
                  std::vector<VertexId>* patch_vertices = nullptr, double keep_creases_deg = 0);

//! Fairs `vertices` (tangent-continuous: the bi-Laplacian with cotangent weights is zero there,
//! every other vertex is fixed), so a crease inside the set becomes a smooth fillet. O(k) sparse
//! solve for k vertices. Returns false and leaves the mesh unchanged when the solver fails.
bool fair_vertices(Mesh& mesh, const std::vector<VertexId>& vertices);

}  // namespace easytoy
