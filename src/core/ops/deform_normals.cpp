#include "core/ops/deform_normals.h"

#include <cmath>

namespace easytoy {

std::vector<VertexId> with_one_ring(const Mesh& mesh, const std::vector<VertexId>& vertices) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<std::uint8_t> mark(sm.num_vertices(), 0);
    for (VertexId v : vertices) mark[v.idx()] = 1;
    std::vector<VertexId> out = vertices;
    for (VertexId v : vertices) {
        if (sm.is_isolated(v)) continue;
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm))
            if (!mark[w.idx()]) {
                mark[w.idx()] = 1;
                out.push_back(w);
            }
    }
    return out;
}

NormalPatch::NormalPatch(const Mesh& mesh, std::vector<VertexId> vertices) : vertices_(std::move(vertices)) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<std::int32_t> slot(sm.num_vertices(), -1);
    for (std::size_t i = 0; i < vertices_.size(); ++i) slot[vertices_[i].idx()] = static_cast<std::int32_t>(i);
    std::vector<std::uint8_t> seen(sm.num_faces(), 0);
    for (VertexId v : vertices_) {
        if (sm.is_isolated(v)) continue;
        for (FaceId f : CGAL::faces_around_target(sm.halfedge(v), sm)) {
            if (f == SurfaceMesh::null_face() || seen[f.idx()]) continue;
            seen[f.idx()] = 1;
            const auto c = mesh.corners(f);
            faces_.push_back(c);
            slots_.push_back({slot[c[0].idx()], slot[c[1].idx()], slot[c[2].idx()]});
        }
    }
    sum_.resize(vertices_.size());
}

void NormalPatch::update(const Mesh& mesh, std::vector<Vec3>& normals) const {
    if (normals.size() < mesh.surface().num_vertices()) normals.resize(mesh.surface().num_vertices());
    std::fill(sum_.begin(), sum_.end(), Vec3{});
    for (std::size_t k = 0; k < faces_.size(); ++k) {
        const auto& c = faces_[k];
        const Vec3 p[3] = {mesh.position(c[0]), mesh.position(c[1]), mesh.position(c[2])};
        const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
        const double twice_area = norm(n);
        if (!(twice_area > 0)) continue;
        const Vec3 unit = (1.0 / twice_area) * n;
        for (int i = 0; i < 3; ++i) {
            const std::int32_t s = slots_[k][static_cast<std::size_t>(i)];
            if (s < 0) continue;
            // |e1 × e2| is twice the area at every corner: the angle is atan2(2A, e1 · e2).
            const double angle = std::atan2(twice_area, dot(p[(i + 1) % 3] - p[i], p[(i + 2) % 3] - p[i]));
            sum_[static_cast<std::size_t>(s)] = sum_[static_cast<std::size_t>(s)] + angle * unit;
        }
    }
    for (std::size_t i = 0; i < vertices_.size(); ++i) normals[vertices_[i].idx()] = normalized(sum_[i]);
}

}  // namespace easytoy
