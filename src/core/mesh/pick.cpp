#include "core/mesh/pick.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/util/errors.h"

namespace easytoy {

namespace {
using Triangle3 = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;

Vec3 barycentric_of(const Triangle3& t, Vec3 p) {
    const Vec3 a = to_vec3(t[0]), b = to_vec3(t[1]), c = to_vec3(t[2]);
    const Vec3 n = cross(b - a, c - a);
    const double nn = dot(n, n);
    if (!(nn > 0)) return {1, 0, 0};
    const double wa = dot(cross(c - b, p - b), n) / nn;
    const double wb = dot(cross(a - c, p - c), n) / nn;
    return {wa, wb, 1 - wa - wb};
}
}  // namespace

struct MeshPicker::Impl {
    std::vector<Triangle3> triangles;
    std::vector<FaceId> faces;
    Tree tree;
};

MeshPicker::MeshPicker(const Mesh& mesh, const Affine& to_world)
    : MeshPicker(mesh, std::vector<FaceId>(mesh.surface().faces().begin(), mesh.surface().faces().end()), to_world) {}

MeshPicker::MeshPicker(const Mesh& mesh, const std::vector<FaceId>& faces, const Affine& to_world)
    : impl_(std::make_unique<Impl>()) {
    impl_->triangles.reserve(faces.size());
    impl_->faces.reserve(faces.size());
    for (FaceId f : faces) {
        auto c = mesh.corners(f);
        impl_->triangles.emplace_back(to_point(to_world.apply(mesh.position(c[0]))),
                                      to_point(to_world.apply(mesh.position(c[1]))),
                                      to_point(to_world.apply(mesh.position(c[2]))));
        impl_->faces.push_back(f);
    }
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.build();
    if (!impl_->triangles.empty()) impl_->tree.accelerate_distance_queries();
}

std::optional<SurfaceHit> first_hit(const Mesh& mesh, const Affine& to_world, const Ray& ray) {
    // Möller–Trumbore, in world coordinates.
    constexpr double kTolerance = 1e-9;
    std::optional<SurfaceHit> best;
    double best_t = std::numeric_limits<double>::infinity();
    for (FaceId f : mesh.surface().faces()) {
        const auto c = mesh.corners(f);
        const Vec3 a = to_world.apply(mesh.position(c[0]));
        const Vec3 e1 = to_world.apply(mesh.position(c[1])) - a;
        const Vec3 e2 = to_world.apply(mesh.position(c[2])) - a;
        const Vec3 p = cross(ray.direction, e2);
        const double det = dot(e1, p);
        const double scale = norm(e1) * norm(e2) * norm(ray.direction);
        if (!(std::abs(det) > 1e-12 * scale)) continue;  // parallel to the face's plane (or degenerate)
        const double inv = 1.0 / det;
        const Vec3 s = ray.origin - a;
        const double u = dot(s, p) * inv;
        if (u < -kTolerance || u > 1 + kTolerance) continue;
        const Vec3 q = cross(s, e1);
        const double v = dot(ray.direction, q) * inv;
        if (v < -kTolerance || u + v > 1 + kTolerance) continue;
        const double t = dot(e2, q) * inv;
        if (!(t >= 0) || t >= best_t) continue;
        best_t = t;
        const Vec3 point = ray.origin + t * ray.direction;
        best = SurfaceHit{f, point, {1 - u - v, u, v}, norm(point - ray.origin)};
    }
    return best;
}

MeshPicker::~MeshPicker() = default;
MeshPicker::MeshPicker(MeshPicker&&) noexcept = default;
MeshPicker& MeshPicker::operator=(MeshPicker&&) noexcept = default;

std::optional<SurfaceHit> MeshPicker::first_hit(const Ray& ray) const {
    if (impl_->triangles.empty()) return std::nullopt;
    const Kernel::Ray_3 r(to_point(ray.origin), to_point(ray.origin + ray.direction));
    auto hit = impl_->tree.first_intersection(r);
    if (!hit) return std::nullopt;
    const Point3* p = boost::get<Point3>(&hit->first);
    if (!p) {
        // The ray runs inside a triangle's plane: take the nearer end of the segment.
        const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&hit->first);
        if (!s) return std::nullopt;
        p = &s->source();
    }
    const std::size_t index = static_cast<std::size_t>(hit->second - impl_->triangles.cbegin());
    const Vec3 point = to_vec3(*p);
    return SurfaceHit{impl_->faces[index], point, barycentric_of(impl_->triangles[index], point),
                      norm(point - ray.origin)};
}

SurfaceHit MeshPicker::closest_point(Vec3 p) const {
    if (impl_->triangles.empty()) throw InvalidInput("closest point on an empty mesh");
    auto [q, it] = impl_->tree.closest_point_and_primitive(to_point(p));
    const std::size_t index = static_cast<std::size_t>(it - impl_->triangles.cbegin());
    const Vec3 point = to_vec3(q);
    return SurfaceHit{impl_->faces[index], point, barycentric_of(impl_->triangles[index], point), norm(point - p)};
}

}  // namespace easytoy
