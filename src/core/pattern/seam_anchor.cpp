// src/core/pattern/seam_anchor.cpp — see seam_anchor.h.
#include "core/pattern/seam_anchor.h"

#include <algorithm>

namespace easytoy {

SurfaceAnchor anchor_on_face(const Mesh& mesh, const std::vector<Vec3>& vertex_normals, FaceId face, Vec3 p) {
    const auto c = mesh.corners(face);
    const Vec3 a = mesh.position(c[0]), b = mesh.position(c[1]), q = mesh.position(c[2]);
    const Vec3 n = cross(b - a, q - a);
    const double nn = dot(n, n);
    Vec3 w{1.0 / 3, 1.0 / 3, 1.0 / 3};
    if (nn > 0) {
        w.x = dot(cross(q - b, p - b), n) / nn;
        w.y = dot(cross(a - q, p - q), n) / nn;
        w.z = 1 - w.x - w.y;
        w = {std::max(w.x, 0.0), std::max(w.y, 0.0), std::max(w.z, 0.0)};
        const double s = w.x + w.y + w.z;
        w = s > 0 ? (1.0 / s) * w : Vec3{1.0 / 3, 1.0 / 3, 1.0 / 3};
        // Exactly 1 in total (seam_cut checks the sum to 1e-6; keep it far inside that).
        w.z = 1 - w.x - w.y;
    }
    SurfaceAnchor anchor;
    anchor.face = static_cast<std::uint32_t>(face.idx());
    anchor.barycentric = w;
    anchor.point = w.x * a + w.y * b + w.z * q;
    Vec3 normal{};
    for (int k = 0; k < 3; ++k)
        if (c[k].idx() < vertex_normals.size()) normal = normal + w[k] * vertex_normals[c[k].idx()];
    anchor.normal = norm(normal) > 0 ? normalized(normal) : normalized(n);
    return anchor;
}

}  // namespace easytoy
