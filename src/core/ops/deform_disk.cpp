#include "core/ops/deform_disk.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/ops/geodesic.h"
#include "core/util/errors.h"

namespace easytoy {

double disk_falloff(double r_prime, double r) {
    if (!(r > 0) || r_prime > r) return 0;
    const double q = (r_prime / r) * (r_prime / r) - 1;
    return q * q;
}

double disk_drag_magnitude(Vec2 drag, Vec2 normal_uv) {
    const double length = norm(drag);
    if (!(length > 0)) return 0;
    const Vec2 side = norm(normal_uv) < kFacingViewerProjection ? Vec2{0, 1} : normal_uv;
    const double s = dot(drag, side);
    return s > 0 ? length : (s < 0 ? -length : 0.0);
}

Vec3 vertex_normal(const Mesh& mesh, VertexId v) {
    const SurfaceMesh& sm = mesh.surface();
    Vec3 n{};
    const Vec3 p = mesh.position(v);
    for (HalfedgeId h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) {
        if (sm.is_border(h)) continue;
        // Face a → v → b (counter-clockwise seen from outside).
        const Vec3 a = mesh.position(sm.source(h)), b = mesh.position(sm.target(sm.next(h)));
        const Vec3 fn = normalized(cross(b - p, a - p));
        const Vec3 e1 = normalized(a - p), e2 = normalized(b - p);
        n = n + std::acos(std::clamp(dot(e1, e2), -1.0, 1.0)) * fn;
    }
    return normalized(n);
}

VertexId nearest_corner(const Mesh& mesh, FaceId face, Vec3 local_point) {
    const auto c = mesh.corners(face);
    VertexId best = c[0];
    double best_d = norm(mesh.position(c[0]) - local_point);
    for (int i = 1; i < 3; ++i) {
        const double d = norm(mesh.position(c[i]) - local_point);
        if (d < best_d) best = c[i], best_d = d;
    }
    return best;
}

DiskSelection::DiskSelection(const Mesh& mesh, VertexId center, double radius, const Affine& to_world)
    : center_(center), radius_(radius) {
    if (!(radius > 0) || !std::isfinite(radius)) throw InvalidInput("the disk's radius must be positive (mm)");
    const SurfaceMesh& sm = mesh.surface();
    if (center.idx() >= sm.num_vertices() || sm.is_removed(center) || sm.is_isolated(center))
        throw InvalidInput("the disk's centre is not a vertex of the surface");

    GeodesicDisk disk = geodesic_disk(mesh, center, radius, to_world);
    vertices_ = std::move(disk.vertices);
    distances_ = std::move(disk.distances);
    weights_.reserve(vertices_.size());
    original_.reserve(vertices_.size());
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
        weights_.push_back(disk_falloff(distances_[i], radius));
        original_.push_back(mesh.position(vertices_[i]));
    }

    // O's normal in the world: the inverse transpose of the linear part maps normals; a mirror
    // (negative determinant) flips the faces, so the outward side is kept by the sign.
    const Vec3 n_local = vertex_normal(mesh, center);
    const Affine inv = to_world.inverse();
    const auto& m = inv.m;  // rows of M⁻¹; columns of M⁻ᵀ
    const Vec3 nw{m[0] * n_local.x + m[3] * n_local.y + m[6] * n_local.z,
                  m[1] * n_local.x + m[4] * n_local.y + m[7] * n_local.z,
                  m[2] * n_local.x + m[5] * n_local.y + m[8] * n_local.z};
    normal_world_ = normalized(to_world.determinant() < 0 ? -nw : nw);
    center_world_ = to_world.apply(mesh.position(center));
    direction_local_ = inv.apply_linear(normal_world_);

    normals_ = NormalPatch(mesh, with_one_ring(mesh, vertices_));
}

void DiskSelection::apply(Mesh& mesh, double magnitude) const {
    const Vec3 d = magnitude * direction_local_;
    for (std::size_t i = 0; i < vertices_.size(); ++i) mesh.set_position(vertices_[i], original_[i] + weights_[i] * d);
}

void DiskSelection::update_normals(const Mesh& mesh, std::vector<Vec3>& normals) const {
    normals_.update(mesh, normals);
}

}  // namespace easytoy
