// src/core/ops/mesh_arrays.h — flat arrays of a closed triangle mesh, the working form of the
// smoothness operations (simplify, smooth, refine): positions and triangles, opposite halfedges,
// vertex adjacency in CSR form, and a direct halfedge builder back to a Mesh.
//
// Halfedge h = 3·f + k runs from tri[f][k] to tri[f][(k+1) % 3]. Array order is the Mesh's
// iteration order, so on a compact mesh (no garbage) vertex i is VertexId(i) and face f is FaceId(f).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"
#include "core/util/errors.h"

namespace easytoy {

struct MeshArrays {
    std::vector<Vec3> pos;
    std::vector<std::array<std::uint32_t, 3>> tri;
};

//! The mesh as arrays (garbage skipped; indices follow the iteration order). O(n).
MeshArrays to_arrays(const Mesh& mesh);

//! The next and the previous halfedge of halfedge h = 3f+k inside its triangle f (k = 0, 1, 2:
//! from corner k to corner k+1).
constexpr std::uint32_t next_halfedge(std::uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
constexpr std::uint32_t prev_halfedge(std::uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

//! Opposite of every halfedge 3f+k. O(n).
//! \throw TopologyError if an edge has no opposite (open) or more than one (non-manifold), naming it
std::vector<std::uint32_t> opposite_halfedges(const MeshArrays& m);

//! Builds the Surface_mesh directly from the arrays (no per-face searches): vertex i becomes
//! VertexId(i), triangle f FaceId(f) (vertices no triangle uses are dropped, shifting the later ones).
//! \pre the triangles form a closed oriented 2-manifold without pinched vertices
//! \throw TopologyError if an edge is open or shared by more than two triangles
Mesh to_mesh(const MeshArrays& m);
//! Same, with the opposite halfedges already known (as opposite_halfedges() would give them).
Mesh to_mesh(const MeshArrays& m, std::vector<std::uint32_t> opposite);

//! Vertex → neighbour vertices (one ring), compressed rows. O(n).
struct VertexAdjacency {
    std::vector<std::uint32_t> offset;     //!< size vertices + 1
    std::vector<std::uint32_t> neighbour;  //!< neighbours of v at [offset[v], offset[v+1])
};
VertexAdjacency vertex_adjacency(const MeshArrays& m);

//! Region as a face mask of the array order; empty `faces` means every face.
std::vector<char> face_mask(std::size_t face_count, const std::vector<std::uint32_t>& faces);

}  // namespace easytoy
