// src/core/ops/deform_normals.h — keeping vertex normals current during a drag without
// recomputing the whole mesh's: only the vertices that a move touches, each face once.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

//! The vertices and every neighbour of them, each once (those whose normals a move changes).
std::vector<VertexId> with_one_ring(const Mesh& mesh, const std::vector<VertexId>& vertices);

//! Recomputes the unit angle-weighted normals (as vertex_normals() defines them, to rounding) of a
//! fixed set of vertices after their neighbourhood moved. Precomputation O(k) for k vertices;
//! update() computes each face around them once (one cross product, one square root and three
//! atan2 a face).
class NormalPatch {
public:
    NormalPatch() = default;
    NormalPatch(const Mesh& mesh, std::vector<VertexId> vertices);
    const std::vector<VertexId>& vertices() const { return vertices_; }
    //! Writes normals[v.idx()] for the patch's vertices (resizing normals if it is too short).
    void update(const Mesh& mesh, std::vector<Vec3>& normals) const;

private:
    std::vector<VertexId> vertices_;
    std::vector<std::array<VertexId, 3>> faces_;
    std::vector<std::array<std::int32_t, 3>> slots_;  //!< corner → index in vertices_, or −1
    mutable std::vector<Vec3> sum_;
};

}  // namespace easytoy
