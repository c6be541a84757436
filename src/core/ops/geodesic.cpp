#include "core/ops/geodesic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>

#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The distance to C through the edge AB of triangle ABC, from the virtual source S that the known
// distances dA, dB place in the plane of the triangle, unfolded across AB. Infinity when the
// straight line from S to C does not cross AB (the edge updates then carry the front).
double unfolded_distance(Vec3 a, Vec3 b, Vec3 c, double da, double db) {
    const Vec3 e = b - a;
    const double len = norm(e);
    if (!(len > 0)) return kInf;
    const Vec3 ex = (1.0 / len) * e;
    const Vec3 ac = c - a;
    const double cx = dot(ac, ex);
    const double cy = norm(ac - cx * ex);
    if (!(cy > 0)) return kInf;
    const double sx = (da * da - db * db + len * len) / (2 * len);
    const double h2 = da * da - sx * sx;
    if (!(h2 >= 0)) return kInf;
    const double sy = -std::sqrt(h2);
    const double x0 = sx + (cx - sx) * (-sy) / (cy - sy);
    if (x0 < 0 || x0 > len) return kInf;
    return std::hypot(cx - sx, cy - sy);
}

}  // namespace

GeodesicDisk geodesic_disk(const Mesh& mesh, std::span<const VertexId> sources, double radius,
                           const Affine& to_world) {
    if (!(radius >= 0)) throw InvalidInput("a geodesic radius must be zero or positive");
    const SurfaceMesh& sm = mesh.surface();
    const std::size_t n = sm.num_vertices();
    for (VertexId s : sources)
        if (s.idx() >= n || sm.is_removed(s))
            throw InvalidInput("vertex " + std::to_string(s.idx()) + " is not a vertex of the mesh");

    std::vector<double> dist(n, kInf);
    std::vector<std::uint8_t> popped(n, 0);
    std::vector<std::uint32_t> reached;  // every vertex given a finite distance
    const bool identity = to_world.is_identity();
    auto pos = [&](VertexId v) {
        const Vec3 p = mesh.position(v);
        return identity ? p : to_world.apply(p);
    };

    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
    auto offer = [&](VertexId v, double d) {
        double& cur = dist[v.idx()];
        // A relative margin, so rounding noise cannot make a vertex bounce between two values.
        if (cur == kInf) reached.push_back(static_cast<std::uint32_t>(v.idx()));
        else if (!(d < cur - 1e-12 * (1 + cur))) return;
        cur = d;
        heap.emplace(d, static_cast<std::uint32_t>(v.idx()));
    };
    for (VertexId s : sources) offer(s, 0.0);

    // The front runs one edge beyond the radius, so that the vertices just inside it are also
    // updated from triangles whose far corner lies just outside.
    double longest_edge = 0;
    while (!heap.empty()) {
        const auto [d, vi] = heap.top();
        heap.pop();
        if (d > dist[vi]) continue;  // a stale entry
        if (d > radius + longest_edge) break;
        popped[vi] = 1;
        const VertexId v(vi);
        const Vec3 pv = pos(v);
        if (sm.is_isolated(v)) continue;
        for (HalfedgeId h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) {
            const VertexId a = sm.source(h);
            const Vec3 pa = pos(a);
            const double edge = norm(pa - pv);
            longest_edge = std::max(longest_edge, edge);
            offer(a, d + edge);
            if (sm.is_border(h)) continue;
            // The face a → v → b: update each far corner through the edge from v to the other.
            const VertexId b = sm.target(sm.next(h));
            if (popped[b.idx()]) {
                const double t = unfolded_distance(pv, pos(b), pa, d, dist[b.idx()]);
                if (t < kInf) offer(a, t);
            }
            if (popped[a.idx()]) {
                const double t = unfolded_distance(pv, pa, pos(b), d, dist[a.idx()]);
                if (t < kInf) offer(b, t);
            }
        }
    }

    std::vector<std::uint32_t> inside;
    inside.reserve(reached.size());
    for (std::uint32_t i : reached)
        if (dist[i] <= radius) inside.push_back(i);
    std::sort(inside.begin(), inside.end(), [&](std::uint32_t x, std::uint32_t y) {
        return dist[x] < dist[y] || (dist[x] == dist[y] && x < y);
    });
    GeodesicDisk out;
    out.vertices.reserve(inside.size());
    out.distances.reserve(inside.size());
    for (std::uint32_t i : inside) {
        out.vertices.emplace_back(i);
        out.distances.push_back(dist[i]);
    }
    return out;
}

GeodesicDisk geodesic_disk(const Mesh& mesh, VertexId source, double radius, const Affine& to_world) {
    const VertexId s[1] = {source};
    return geodesic_disk(mesh, std::span<const VertexId>(s, 1), radius, to_world);
}

}  // namespace easytoy
