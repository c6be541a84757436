#include "core/ops/corefine_nodes.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/util/finite.h"

namespace easytoy {
namespace {

bool before(const Vec3& a, const Vec3& b) { return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z; }

void order(Vec3& a, Vec3& b) {
    if (before(b, a)) std::swap(a, b);
}


}  // namespace

std::optional<Vec3> canonical_edge_face_point(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
    order(p, q);
    order(a, b);
    order(b, c);
    order(a, b);
    const Vec3 n = cross(b - a, c - a);
    const double dp = dot(n, p - a), dq = dot(n, q - a);
    if (!(dp != dq)) return std::nullopt;
    const double t = std::clamp(dp / (dp - dq), 0.0, 1.0);
    const Vec3 x = p + t * (q - p);
    return finite(x) ? std::optional<Vec3>(x) : std::nullopt;
}

std::optional<Vec3> canonical_edge_edge_point(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2) {
    order(p1, q1);
    order(p2, q2);
    if (before(p2, p1) || (!before(p1, p2) && before(q2, q1))) std::swap(p1, p2), std::swap(q1, q2);
    const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = dot(d1, d1), b = dot(d1, d2), e = dot(d2, d2), c = dot(d1, r), f = dot(d2, r);
    const double denom = a * e - b * b;
    if (!(denom > 0) || !(e > 0)) return std::nullopt;
    const double s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
    const double t = std::clamp((b * s + f) / e, 0.0, 1.0);
    const Vec3 x = 0.5 * ((p1 + s * d1) + (p2 + t * d2));
    return finite(x) ? std::optional<Vec3>(x) : std::nullopt;
}

void CorefineNodes::set_point(std::size_t node, std::optional<Vec3> point) {
    if (node >= points_.size()) points_.resize(node + 1);
    points_[node] = point;
}

void CorefineNodes::vertex_added(std::size_t node, Vec3 cgal_point) {
    if (node < points_.size() && points_[node]) moves_.emplace(cgal_point, *points_[node]);
}

std::size_t CorefineNodes::snap(Mesh& mesh) const {
    if (moves_.empty()) return 0;
    std::size_t moved = 0;
    for (VertexId v : mesh.surface().vertices()) {
        const auto it = moves_.find(mesh.position(v));
        if (it == moves_.end()) continue;
        mesh.set_position(v, it->second);
        ++moved;
    }
    return moved;
}

}  // namespace easytoy
