#include "core/pattern/seam_project.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/mesh/normals.h"
#include "core/mesh/pick.h"
#include "core/ops/mesh_arrays.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"

namespace easytoy {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::string uv_text(Vec2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(u=%.1f, v=%.1f mm)", p.x, p.y);
    return buf;
}

SurfaceAnchor anchor_at(const Mesh& mesh, const std::vector<Vec3>& normals, FaceId f, Vec3 w) {
    w = {std::max(w.x, 0.0), std::max(w.y, 0.0), std::max(w.z, 0.0)};
    const double sum = w.x + w.y + w.z;
    w = sum > 0 ? (1.0 / sum) * w : Vec3{1.0 / 3, 1.0 / 3, 1.0 / 3};
    const auto c = mesh.corners(f);
    SurfaceAnchor a;
    a.face = static_cast<std::uint32_t>(f.idx());
    a.barycentric = w;
    a.point = w.x * mesh.position(c[0]) + w.y * mesh.position(c[1]) + w.z * mesh.position(c[2]);
    a.normal = normalized(w.x * normals[c[0].idx()] + w.y * normals[c[1].idx()] + w.z * normals[c[2].idx()]);
    if (norm(a.normal) == 0) a.normal = face_normal(mesh, f);
    return a;
}

}  // namespace

std::vector<SurfaceAnchor> project_seam(const Mesh& mesh, const Affine& to_world, const Camera& view,
                                        std::span<const Vec2> points, bool closed, double spacing_mm) {
    if (points.empty()) throw InvalidInput("a seam stroke needs at least one point");
    if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
        throw InvalidInput("the seam's sample spacing must be a positive number of mm");
    for (const Vec2& p : points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidInput("a seam stroke point is not finite");
    const std::vector<Vec2> samples = resample_every(points, closed, spacing_mm);
    const MeshPicker picker(mesh, to_world);
    const std::vector<Vec3> normals = vertex_normals(mesh);

    std::vector<SurfaceAnchor> path;
    // Between two samples whose surface points are far apart (a steep flank, or a jump from a
    // part in front to the surface behind it) the stroke is bisected on the view plane: on a
    // continuous surface the gap shrinks, across a jump it does not, and that is refused.
    auto fill = [&](auto& self, Vec2 u0, const SurfaceAnchor& a0, Vec2 u1, const SurfaceAnchor& a1, int depth) -> void {
        if (norm(to_world.apply(a1.point) - to_world.apply(a0.point)) <= 3 * spacing_mm) return;
        if (depth == 12)
            throw InvalidInput("the seam stroke jumps from one surface to another behind it near " + uv_text(u1) +
                               ": draw a seam on one piece of surface at a time");
        const Vec2 um = 0.5 * (u0 + u1);
        const auto hit = picker.first_hit(view.ray(um));
        if (!hit)
            throw InvalidInput("the seam stroke leaves the surface near " + uv_text(um) +
                               ": draw a seam on one piece of surface at a time");
        const SurfaceAnchor am = anchor_at(mesh, normals, hit->face, hit->barycentric);
        self(self, u0, a0, um, am, depth + 1);
        path.push_back(am);
        self(self, um, am, u1, a1, depth + 1);
    };
    std::size_t first_hit = kNone, last_hit = kNone;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto hit = picker.first_hit(view.ray(samples[i]));
        if (!hit) {
            if (closed)
                throw InvalidInput("a closed seam must stay on the surface all the way round, but the stroke leaves "
                                   "it near " + uv_text(samples[i]));
            continue;
        }
        if (last_hit != kNone && last_hit + 1 != i)
            throw InvalidInput("the seam stroke leaves the surface near " + uv_text(samples[last_hit + 1]) +
                               " and comes back: draw a seam on one piece of surface at a time");
        SurfaceAnchor a = anchor_at(mesh, normals, hit->face, hit->barycentric);
        if (first_hit == kNone) first_hit = i;
        else fill(fill, samples[last_hit], path.back(), samples[i], a, 0);
        last_hit = i;
        if (!path.empty() && norm(path.back().point - a.point) < 1e-9 * spacing_mm) continue;
        path.push_back(a);
    }
    if (closed && path.size() > 1) {
        const SurfaceAnchor first = path.front();
        fill(fill, samples.back(), path.back(), samples.front(), first, 0);
    }
    if (path.empty()) throw InvalidInput("the seam stroke never touches the surface of the object");
    if (path.size() < (closed ? 3u : 2u))
        throw InvalidInput("the seam stroke touches the surface at only " + std::to_string(path.size()) +
                           " point(s) near " + uv_text(samples[first_hit]) + ": draw a longer seam");
    return path;
}

SeamEndSnap snap_to_seam_ends(std::vector<Vec2>& points, const std::vector<Seam>& seams, const Camera& view,
                              const Affine& to_world, double snap_mm) {
    SeamEndSnap snap;
    if (points.empty()) return snap;
    auto nearest = [&](Vec2 p, std::optional<SurfaceAnchor>& anchor, int& seam_index) {
        double best = snap_mm;
        Vec2 at = p;
        for (std::size_t s = 0; s < seams.size(); ++s) {
            if (seams[s].closed || seams[s].path.empty()) continue;
            for (const SurfaceAnchor* end : {&seams[s].path.front(), &seams[s].path.back()}) {
                const Vec2 q = view.to_view(to_world.apply(end->point));
                if (norm(q - p) <= best) {
                    best = norm(q - p);
                    at = q;
                    anchor = *end;
                    seam_index = static_cast<int>(s);
                }
            }
        }
        return at;
    };
    points.front() = nearest(points.front(), snap.start, snap.start_seam);
    if (points.size() > 1) points.back() = nearest(points.back(), snap.end, snap.end_seam);
    return snap;
}

void attach_snapped_ends(std::vector<SurfaceAnchor>& path, const SeamEndSnap& snap) {
    if (path.empty()) return;
    if (snap.start) path.front() = *snap.start;
    if (snap.end) path.back() = *snap.end;
}

namespace {

// A flat region seen edge-on (a base cut flat, seen from the front) has dot(n, w) = 0 up to
// rounding at all its vertices, and those signs alone zig-zag the silhouette across it from
// triangle to triangle. Each such region (vertices with |s| under kEdgeOn, joined by edges) gets
// s from its depth instead, tiny and signed about the region's own middle in depth: the
// silhouette crosses it straight through its middle (a foot's base, front half and back half).
void break_edge_on_ties(const MeshArrays& m, Vec3 w, std::vector<double>& s) {
    constexpr double kEdgeOn = 1e-9, kTieBreak = 1e-12;
    const std::size_t n = s.size();
    std::vector<std::uint32_t> parent(n);
    for (std::uint32_t v = 0; v < n; ++v) parent[v] = v;
    auto find = [&](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    auto edge_on = [&](std::uint32_t v) { return std::abs(s[v]) < kEdgeOn; };
    bool any = false;
    for (const auto& t : m.tri)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (edge_on(a) && edge_on(b)) parent[find(a)] = find(b), any = true;
        }
    if (!any) return;
    std::vector<double> lo(n, INFINITY), hi(n, -INFINITY);
    for (std::uint32_t v = 0; v < n; ++v)
        if (edge_on(v)) {
            const std::uint32_t r = find(v);
            const double d = dot(m.pos[v], w);
            lo[r] = std::min(lo[r], d), hi[r] = std::max(hi[r], d);
        }
    for (std::uint32_t v = 0; v < n; ++v)
        if (edge_on(v)) {
            const std::uint32_t r = find(v);
            s[v] = kTieBreak * (dot(m.pos[v], w) - 0.5 * (lo[r] + hi[r]));
        }
}

}  // namespace

std::vector<SurfaceAnchor> outline_seam(const Mesh& mesh, const Affine& to_world, const Camera& view) {
    const SurfaceMesh& sm = mesh.surface();
    const MeshArrays m = to_arrays(mesh);
    const std::vector<std::uint32_t> opp = opposite_halfedges(m);  // throws TopologyError if open
    const std::vector<Vec3> vn_by_id = vertex_normals(mesh);
    std::vector<Vec3> vn;
    vn.reserve(m.pos.size());
    for (VertexId v : sm.vertices()) vn.push_back(vn_by_id[v.idx()]);
    std::vector<std::uint32_t> face_id;
    for (FaceId f : sm.faces()) face_id.push_back(static_cast<std::uint32_t>(f.idx()));

    // Normals go to the world by the inverse transpose, so dot(n_world, w) ∝ dot(n, M⁻¹ w).
    const Vec3 w = normalized(to_world.inverse().apply_linear(view.w_axis()));
    std::vector<double> s(m.pos.size());
    for (std::size_t v = 0; v < s.size(); ++v) s[v] = dot(vn[v], w);
    break_edge_on_ties(m, w, s);
    // A zero counts as front-facing, so each triangle has 0 or 2 crossed edges.
    auto front = [&](std::uint32_t v) { return s[v] >= 0; };
    auto src = [&](std::uint32_t h) { return m.tri[h / 3][h % 3]; };
    auto dst = [&](std::uint32_t h) { return m.tri[h / 3][(h % 3 + 1) % 3]; };
    auto crossed = [&](std::uint32_t h) { return front(src(h)) != front(dst(h)); };
    auto point_on = [&](std::uint32_t h) {
        const std::uint32_t a = src(h), b = dst(h);
        const double t = s[a] / (s[a] - s[b]);
        return std::pair{t, m.pos[a] + t * (m.pos[b] - m.pos[a])};
    };

    std::vector<char> done(opp.size(), 0);
    std::vector<std::uint32_t> best_loop;
    double best_length = -1;
    for (std::uint32_t h0 = 0; h0 < opp.size(); ++h0) {
        if (done[h0] || !crossed(h0)) continue;
        // Walk face to face: enter a face by one crossed edge, leave by its other one.
        std::vector<std::uint32_t> loop;
        std::uint32_t h = h0;
        double length = 0;
        while (!done[h]) {
            done[h] = done[opp[h]] = 1;
            loop.push_back(h);
            const std::uint32_t f = h / 3;
            std::uint32_t exit = kNone;
            for (std::uint32_t k = 0; k < 3; ++k)
                if (3 * f + k != h && crossed(3 * f + k)) exit = 3 * f + k;
            if (exit == kNone) break;
            length += norm(point_on(exit).second - point_on(h).second);
            h = opp[exit];
        }
        if (length > best_length) best_length = length, best_loop = std::move(loop);
    }
    if (best_loop.size() < 3) throw TopologyError("the object has no silhouette seen from this view");

    std::vector<SurfaceAnchor> path;
    path.reserve(best_loop.size());
    for (std::uint32_t h : best_loop) {
        const auto [t, p] = point_on(h);
        const std::uint32_t f = h / 3, k = h % 3;
        std::array<double, 3> wt{0, 0, 0};  // array-triangle order
        wt[k] = 1 - t;
        wt[(k + 1) % 3] = t;
        SurfaceAnchor a;
        a.face = face_id[f];
        a.barycentric = {wt[1], wt[2], wt[0]};  // Mesh::corners order is (t1, t2, t0)
        a.point = p;
        a.normal = normalized((1 - t) * vn[src(h)] + t * vn[dst(h)]);
        if (norm(a.normal) == 0) a.normal = normalized(cross(m.pos[m.tri[f][1]] - m.pos[m.tri[f][0]], m.pos[m.tri[f][2]] - m.pos[m.tri[f][0]]));
        path.push_back(a);
    }
    double area = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const Vec2 a = view.to_view(to_world.apply(path[i].point));
        const Vec2 b = view.to_view(to_world.apply(path[(i + 1) % path.size()].point));
        area += cross(a, b);
    }
    if (area < 0) std::reverse(path.begin(), path.end());
    return path;
}

}  // namespace easytoy
