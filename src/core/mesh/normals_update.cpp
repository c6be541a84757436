#include "core/mesh/normals_update.h"

namespace easytoy {

void update_vertex_normals(const Mesh& mesh, const std::vector<VertexId>& moved, std::vector<Vec3>& normals,
                           std::vector<std::uint32_t>& changed, std::vector<std::uint32_t>* faces) {
    const SurfaceMesh& sm = mesh.surface();
    changed.clear();
    if (faces) faces->clear();
    // Vertex marks: 1 moved, 2 its normal changes. Face marks: 1 around a moved vertex, 2 around
    // a changed one (what the changed normals sum).
    std::vector<std::uint8_t> vmark(sm.num_vertices(), 0), fmark(sm.num_faces(), 0);
    const auto around = [&](VertexId v, std::uint8_t bit) {
        if (sm.is_isolated(v)) return;
        for (FaceId f : CGAL::faces_around_target(sm.halfedge(v), sm))
            if (f != SurfaceMesh::null_face()) fmark[f.idx()] |= bit;
    };
    for (VertexId v : moved) {
        if (vmark[v.idx()] & 1) continue;
        vmark[v.idx()] |= 1;
        around(v, 1);
    }
    for (FaceId f : sm.faces()) {
        if (!(fmark[f.idx()] & 1)) continue;
        for (VertexId v : mesh.corners(f)) vmark[v.idx()] |= 2;
    }
    for (VertexId v : sm.vertices()) {
        if (!(vmark[v.idx()] & 2)) continue;
        changed.push_back(static_cast<std::uint32_t>(v.idx()));
        normals[v.idx()] = Vec3{};
        around(v, 2);
    }
    // The sums in face order, as vertex_normals() runs them, so each comes out bit for bit.
    std::array<VertexId, 3> c;
    Vec3 add[3];
    for (FaceId f : sm.faces()) {
        if (!(fmark[f.idx()] & 2)) continue;
        if (faces) faces->push_back(static_cast<std::uint32_t>(f.idx()));
        normals_detail::face_corner_normals(mesh, f, c, add);
        for (int i = 0; i < 3; ++i)
            if (vmark[c[i].idx()] & 2) normals[c[i].idx()] = normals[c[i].idx()] + add[i];
    }
    for (std::uint32_t v : changed) normals[v] = normalized(normals[v]);
}

}  // namespace easytoy
