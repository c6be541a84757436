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
//! update() computes each face around them once (one cross product, one square root, the
//! dot products at two corners), then the corner angles in one vectorised loop (util/angle.h; the
//! third is π minus the other two), then sums each vertex's faces in face order; the face and
//! vertex phases are split over the cores (util/parallel.h) when there are thousands.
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
    std::vector<std::uint32_t> first_;     //!< per vertex: its corners in corners_ (size k + 1)
    std::vector<std::uint32_t> corners_;   //!< corner i of face f as i · F + f, per vertex, in face order
    mutable std::vector<Vec3> unit_;       //!< per face: unit normal (zero if degenerate)
    mutable std::vector<double> cosine_;   //!< e1 · e2 at corners 0 (first F) and 1 (next F); then 2A
    mutable std::vector<double> angle_;    //!< corner i of face f at i · F + f
};

}  // namespace easytoy
