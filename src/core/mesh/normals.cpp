#include "core/mesh/normals.h"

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
    for (FaceId f : sm.faces()) {
        auto c = mesh.corners(f);
        const Vec3 p[3] = {mesh.position(c[0]), mesh.position(c[1]), mesh.position(c[2])};
        const Vec3 fn = normalized(cross(p[1] - p[0], p[2] - p[0]));
        for (int i = 0; i < 3; ++i) {
            const Vec3 e1 = normalized(p[(i + 1) % 3] - p[i]), e2 = normalized(p[(i + 2) % 3] - p[i]);
            const double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
            n[c[i].idx()] = n[c[i].idx()] + angle * fn;
        }
    }
    for (Vec3& v : n) v = normalized(v);
    return n;
}

}  // namespace easytoy
