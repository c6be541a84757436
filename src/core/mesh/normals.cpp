#include "core/mesh/normals.h"

#include "core/mesh/normals_update.h"

#include <algorithm>

namespace easytoy {

Vec3 face_normal(const Mesh& mesh, FaceId f) {
    auto c = mesh.corners(f);
    const Vec3 a = mesh.position(c[0]);
    return normalized(cross(mesh.position(c[1]) - a, mesh.position(c[2]) - a));
}

double face_area(const Mesh& mesh, FaceId f) {
    auto c = mesh.corners(f);
    const Vec3 a = mesh.position(c[0]);
    return 0.5 * norm(cross(mesh.position(c[1]) - a, mesh.position(c[2]) - a));
}

std::vector<Vec3> vertex_normals(const Mesh& mesh) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<Vec3> n(sm.num_vertices(), Vec3{});
    std::array<VertexId, 3> c;
    Vec3 add[3];
    for (FaceId f : sm.faces()) {
        normals_detail::face_corner_normals(mesh, f, c, add);
        for (int i = 0; i < 3; ++i) n[c[i].idx()] = n[c[i].idx()] + add[i];
    }
    for (Vec3& v : n) v = normalized(v);
    return n;
}

}  // namespace easytoy
