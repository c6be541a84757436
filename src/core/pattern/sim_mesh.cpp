// src/core/pattern/sim_mesh.cpp — see sim_mesh.h.
#include "core/pattern/sim_mesh.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/pick.h"
#include "core/ops/band.h"
#include "core/ops/region.h"
#include "core/util/errors.h"
#include "core/util/limits.h"

namespace easytoy {

namespace {

using K = Kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// More would take the solver minutes and gigabytes (10k triangles: ~5 s).
constexpr double kMaxTriangles = 400000;
// A flat triangle with less than this fraction of its 3D area (or turned over) is no rest shape.
constexpr double kMinRestAreaRatio = 1e-3;
// A rest triangle's least height, as a fraction of its longest edge.
constexpr double kMinRestHeight = 1e-4;

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

std::string piece_label(const Patch& p) { return "piece " + std::to_string(p.index + 1); }

// Phase 1: the seams as cut-mesh edges, their corners, and their stretches between corners.
struct Seams {
    std::vector<Vec3> pos;                        // per cut vertex
    std::map<std::uint64_t, int> label;           // undirected cut edge -> seam
    std::vector<std::vector<std::uint32_t>> adj;  // per cut vertex: its seam neighbours
    std::vector<char> corner;                     // per cut vertex: a stretch ends here
    std::vector<std::vector<std::uint32_t>> stretches;

    explicit Seams(const std::vector<Patch>& patches) {
        std::uint32_t n = 0;
        for (const Patch& p : patches)
            for (std::uint32_t s : p.source_vertex) n = std::max(n, s + 1);
        pos.assign(n, Vec3{});
        adj.assign(n, {});
        for (const Patch& p : patches) {
            for (std::size_t v = 0; v < p.positions.size(); ++v) pos[p.source_vertex[v]] = p.positions[v];
            const auto& loop = p.boundary_loops[0];
            for (std::size_t k = 0; k < loop.size(); ++k) {
                const std::uint32_t a = p.source_vertex[loop[k]], b = p.source_vertex[loop[(k + 1) % loop.size()]];
                const int s = p.boundary_seam[0][k];
                if (s < 0)
                    throw InvalidInput(piece_label(p) + " has an open border near " + location(p.positions[loop[k]]) +
                                       ": the preview needs a closed toy");
                if (label.emplace(edge_key(a, b), s).second) adj[a].push_back(b), adj[b].push_back(a);
            }
        }
        for (auto& list : adj) std::sort(list.begin(), list.end());
        corner.assign(n, 0);
        for (std::uint32_t v = 0; v < n; ++v)
            if (!adj[v].empty())
                corner[v] = adj[v].size() != 2 || label.at(edge_key(v, adj[v][0])) != label.at(edge_key(v, adj[v][1]));
        std::map<std::uint64_t, char> walked;
        auto walk = [&](std::uint32_t from, std::uint32_t next) {
            std::vector<std::uint32_t> chain{from};
            std::uint32_t prev = from, v = next;
            walked[edge_key(from, next)] = 1;
            chain.push_back(v);
            while (!corner[v]) {
                const std::uint32_t w = adj[v][0] == prev ? adj[v][1] : adj[v][0];
                walked[edge_key(v, w)] = 1;
                prev = v, v = w;
                chain.push_back(v);
            }
            stretches.push_back(std::move(chain));
        };
        for (std::uint32_t v = 0; v < n; ++v)
            if (corner[v])
                for (std::uint32_t w : adj[v])
                    if (!walked.count(edge_key(v, w))) walk(v, w);
        // Closed stretches without a corner: from their lowest vertex.
        for (std::uint32_t v = 0; v < n; ++v)
            if (!adj[v].empty() && !walked.count(edge_key(v, adj[v][0]))) {
                corner[v] = 1;
                walk(v, adj[v][0]);
            }
    }
};

// Phase 2: the samples of every stretch, at equal 3D arc length, as sim vertices. A stretch at
// refinement level k takes 2^k times as many segments; once that reaches its own edges it keeps
// every vertex of the chain (the pattern's own outline there).
struct Samples {
    std::vector<Vec3> positions;           // per sim vertex
    std::vector<std::uint32_t> corner_id;  // per cut vertex: its sim vertex, if a corner or kept
    // Per directed cut edge a -> b along its stretch: the samples inside it, (t from a, id).
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<double, std::uint32_t>>> on_edge;
    std::map<std::uint64_t, std::uint32_t> stretch_of;  // undirected cut edge -> stretch

    Samples(const Seams& seams, double edge, const std::vector<int>& level) {
        corner_id.assign(seams.pos.size(), kNone);
        for (std::uint32_t v = 0; v < seams.pos.size(); ++v)
            if (seams.corner[v]) {
                corner_id[v] = static_cast<std::uint32_t>(positions.size());
                positions.push_back(seams.pos[v]);
            }
        for (std::size_t c = 0; c < seams.stretches.size(); ++c) {
            const auto& chain = seams.stretches[c];
            for (std::size_t i = 0; i + 1 < chain.size(); ++i) stretch_of[edge_key(chain[i], chain[i + 1])] = static_cast<std::uint32_t>(c);
            double length = 0;
            for (std::size_t i = 0; i + 1 < chain.size(); ++i) length += norm(seams.pos[chain[i + 1]] - seams.pos[chain[i]]);
            // A closed stretch (one corner, both ends) needs three segments to stay a loop.
            const int min_segments = chain.front() == chain.back() ? 3 : 1;
            const double wanted = std::ldexp(std::max<double>(min_segments, std::ceil(length / edge - 1e-9)), level[c]);
            if (wanted >= static_cast<double>(chain.size() - 1)) {  // every vertex of the chain, kept as a corner is
                for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
                    corner_id[chain[i]] = static_cast<std::uint32_t>(positions.size());
                    positions.push_back(seams.pos[chain[i]]);
                }
                continue;
            }
            const int n = static_cast<int>(wanted);
            std::size_t i = 0;
            double at = 0;  // arc length at chain[i]
            for (int j = 1; j < n; ++j) {
                const double s = length * j / n;
                while (i + 2 < chain.size() && at + norm(seams.pos[chain[i + 1]] - seams.pos[chain[i]]) < s)
                    at += norm(seams.pos[chain[i + 1]] - seams.pos[chain[i]]), ++i;
                const Vec3 a = seams.pos[chain[i]], b = seams.pos[chain[i + 1]];
                const double l = norm(b - a);
                const double t = l > 0 ? std::clamp((s - at) / l, 0.0, 1.0) : 0.5;
                on_edge[{chain[i], chain[i + 1]}].emplace_back(t, static_cast<std::uint32_t>(positions.size()));
                positions.push_back(a + t * (b - a));
            }
        }
    }

    // The samples strictly inside the piece edge a -> b, in order from a: (t from a, id).
    std::vector<std::pair<double, std::uint32_t>> along(std::uint32_t a, std::uint32_t b) const {
        if (auto it = on_edge.find({a, b}); it != on_edge.end()) return it->second;
        std::vector<std::pair<double, std::uint32_t>> out;
        if (auto it = on_edge.find({b, a}); it != on_edge.end())
            for (auto r = it->second.rbegin(); r != it->second.rend(); ++r) out.emplace_back(1 - r->first, r->second);
        return out;
    }
};

// A piece's outline from the samples: points (flat), their sim vertices, and per segment (point
// i to i + 1) the stretch it lies on.
struct Outline {
    std::vector<Vec2> points;
    std::vector<std::uint32_t> ids;
    std::vector<std::uint32_t> stretch;
};

Outline piece_outline(const Patch& p, const FlatPatch& flat, const Samples& samples) {
    Outline o;
    const auto& loop = p.boundary_loops[0];
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const std::uint32_t a = p.source_vertex[loop[k]], b = p.source_vertex[loop[(k + 1) % loop.size()]];
        const Vec2 ua = flat.uv[loop[k]], ub = flat.uv[loop[(k + 1) % loop.size()]];
        const std::uint32_t s = samples.stretch_of.at(edge_key(a, b));
        if (samples.corner_id[a] != kNone) o.points.push_back(ua), o.ids.push_back(samples.corner_id[a]), o.stretch.push_back(s);
        for (const auto& [t, id] : samples.along(a, b)) o.points.push_back(ua + t * (ub - ua)), o.ids.push_back(id), o.stretch.push_back(s);
    }
    return o;
}

// The stretches of every two outline segments that cross (not neighbours along it); O(n²).
std::vector<std::uint32_t> crossing_stretches(const Outline& o) {
    std::vector<std::uint32_t> out;
    const std::size_t n = o.points.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;
            const Vec2 a = o.points[i], b = o.points[(i + 1) % n], c = o.points[j], d = o.points[(j + 1) % n];
            const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a), o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
            if ((o1 > 0) != (o2 > 0) && (o3 > 0) != (o4 > 0) && o1 * o2 <= 0 && o3 * o4 <= 0)
                out.push_back(o.stretch[i]), out.push_back(o.stretch[j]);
        }
    return out;
}

// Phase 3 helper: the flat triangles of a piece in a uniform grid, to find the 3D point of a
// flat one.
class FlatLocator {
public:
    FlatLocator(const Patch& p, const std::vector<Vec2>& uv) : p_(p), uv_(uv) {
        lo_ = hi_ = uv.empty() ? Vec2{} : uv[0];
        for (Vec2 q : uv) lo_ = {std::min(lo_.x, q.x), std::min(lo_.y, q.y)}, hi_ = {std::max(hi_.x, q.x), std::max(hi_.y, q.y)};
        const double area = std::max((hi_.x - lo_.x) * (hi_.y - lo_.y), 1e-12);
        cell_ = std::sqrt(area / std::max<std::size_t>(1, p.triangles.size())) * 2;
        nx_ = std::max(1, static_cast<int>((hi_.x - lo_.x) / cell_) + 1);
        ny_ = std::max(1, static_cast<int>((hi_.y - lo_.y) / cell_) + 1);
        cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
        for (std::uint32_t f = 0; f < p.triangles.size(); ++f) {
            const auto& t = p.triangles[f];
            Vec2 a = uv[t[0]], b = a;
            for (int k = 1; k < 3; ++k)
                a = {std::min(a.x, uv[t[k]].x), std::min(a.y, uv[t[k]].y)}, b = {std::max(b.x, uv[t[k]].x), std::max(b.y, uv[t[k]].y)};
            for (int y = cy(a.y); y <= cy(b.y); ++y)
                for (int x = cx(a.x); x <= cx(b.x); ++x) cells_[index(x, y)].push_back(f);
        }
    }

    // The design point under flat point q: the triangle that holds it best (largest smallest
    // barycentric weight), its weights clamped into it.
    Vec3 point(Vec2 q) const {
        double best = -std::numeric_limits<double>::infinity();
        Vec3 at{};
        auto test = [&](std::uint32_t f) {
            const auto& t = p_.triangles[f];
            const Vec2 a = uv_[t[0]], b = uv_[t[1]], c = uv_[t[2]];
            const double d = cross(b - a, c - a);
            if (!(std::abs(d) > 0)) return;
            double w1 = cross(q - a, c - a) / d, w2 = cross(b - a, q - a) / d, w0 = 1 - w1 - w2;
            const double worst = std::min({w0, w1, w2});
            if (worst <= best) return;
            best = worst;
            w0 = std::max(w0, 0.0), w1 = std::max(w1, 0.0), w2 = std::max(w2, 0.0);
            const double sum = w0 + w1 + w2;
            at = (1 / sum) * (w0 * p_.positions[t[0]] + w1 * p_.positions[t[1]] + w2 * p_.positions[t[2]]);
        };
        const int x0 = cx(q.x), y0 = cy(q.y);
        for (int ring = 0; ring <= 2 && best < -1e-9; ++ring)
            for (int y = std::max(0, y0 - ring); y <= std::min(ny_ - 1, y0 + ring); ++y)
                for (int x = std::max(0, x0 - ring); x <= std::min(nx_ - 1, x0 + ring); ++x)
                    for (std::uint32_t f : cells_[index(x, y)]) test(f);
        if (best < -1e-9)
            for (std::uint32_t f = 0; f < p_.triangles.size(); ++f) test(f);
        return at;
    }

private:
    int cx(double x) const { return std::clamp(static_cast<int>((x - lo_.x) / cell_), 0, nx_ - 1); }
    int cy(double y) const { return std::clamp(static_cast<int>((y - lo_.y) / cell_), 0, ny_ - 1); }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x); }
    const Patch& p_;
    const std::vector<Vec2>& uv_;
    Vec2 lo_, hi_;
    double cell_ = 1;
    int nx_ = 1, ny_ = 1;
    std::vector<std::vector<std::uint32_t>> cells_;
};

double segment_distance(Vec2 q, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double l2 = dot(d, d);
    const double t = l2 > 0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
    return norm(q - (a + t * d));
}

// Whether the outline is a simple polygon (CGAL's test, which the CDT needs): no crossing, and
// also no two samples at one point and no segment touching another, which crossing_stretches
// does not see.
bool simple_outline(const Outline& o) {
    std::vector<K::Point_2> cg;
    for (Vec2 q : o.points) cg.emplace_back(q.x, q.y);
    return cg.size() >= 3 && CGAL::is_simple_2(cg.begin(), cg.end(), K());
}

// Phase 3: one piece. Its outline from the samples, lattice points inside, the CDT, and the
// triangles with their 3D points and flat rest shapes appended to the shell.
void mesh_piece(const Patch& p, const FlatPatch& flat, const Outline& o, double edge, SewnShell& shell) {
    const std::vector<Vec2>& outline = o.points;
    const std::vector<std::uint32_t>& ids = o.ids;
    std::vector<K::Point_2> cg;
    for (Vec2 q : outline) cg.emplace_back(q.x, q.y);
    if (!simple_outline(o))
        throw InvalidInput(piece_label(p) + ": its flat outline crosses itself: the preview needs a piece that can be cut out");
    CDT cdt;
    std::vector<CDT::Vertex_handle> handles;
    for (std::size_t i = 0; i < cg.size(); ++i) {
        handles.push_back(cdt.insert(cg[i]));
        handles.back()->info() = ids[i];
    }
    if (cdt.number_of_vertices() != cg.size())
        throw InvalidInput(piece_label(p) + ": two points of its resampled outline coincide");
    for (std::size_t i = 0; i < handles.size(); ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
    // Lattice points at least half an edge inside the outline (the outline's are all below).
    const std::uint32_t first_inner = static_cast<std::uint32_t>(shell.positions.size());
    Vec2 lo = outline[0], hi = outline[0];
    for (Vec2 q : outline) lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    const FlatLocator locate(p, flat.uv);
    const double row = edge * std::sqrt(3.0) / 2;
    for (int i = 0; lo.y + (i + 0.5) * row < hi.y; ++i)
        for (int j = 0; lo.x + (j + 0.5) * edge < hi.x; ++j) {
            const Vec2 q{lo.x + (j + (i % 2 ? 1.0 : 0.5)) * edge, lo.y + (i + 0.5) * row};
            if (!polygon_contains(outline, q)) continue;
            bool clear = true;
            for (std::size_t k = 0; k < outline.size() && clear; ++k)
                clear = segment_distance(q, outline[k], outline[(k + 1) % outline.size()]) >= 0.5 * edge;
            if (!clear) continue;
            const CDT::Vertex_handle v = cdt.insert({q.x, q.y});
            v->info() = static_cast<std::uint32_t>(shell.positions.size());
            shell.positions.push_back(locate.point(q));
        }
    // No inner edge between two outline points: the neighbour across the seam may have the same
    // chord (a sharp tip, an ear's, with no lattice point near), and four triangles on one edge
    // are no closed surface. Each such chord is split at its midpoint, which is inside.
    auto outline_point = [&](CDT::Vertex_handle v) { return v->info() < first_inner; };
    // The chords are split in the order of their end points, not in CGAL's edge order: its edge
    // iterator names each edge from the face at the lower address (Face_handle's operator<), so
    // that order changed from one run to the next, and with it the new vertices' numbers and the
    // triangles' order (Newton's last digits, and a replay's bits, with them).
    for (int round = 0; round < 8; ++round) {
        std::vector<std::array<double, 4>> chords;  // (x, y) of its lesser end, then of the other
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
            for (int k = 0; k < 3; ++k) {
                if (cdt.is_constrained({f, k})) continue;
                const CDT::Vertex_handle a = f->vertex(CDT::cw(k)), b = f->vertex(CDT::ccw(k));
                if (!outline_point(a) || !outline_point(b)) continue;
                std::array<double, 2> u{a->point().x(), a->point().y()}, w{b->point().x(), b->point().y()};
                if (w < u) std::swap(u, w);
                chords.push_back({u[0], u[1], w[0], w[1]});
            }
        std::sort(chords.begin(), chords.end());
        chords.erase(std::unique(chords.begin(), chords.end()), chords.end());
        std::vector<Vec2> splits;
        for (const auto& c : chords) {
            const Vec2 m{0.5 * (c[0] + c[2]), 0.5 * (c[1] + c[3])};
            if (polygon_contains(outline, m)) splits.push_back(m);
        }
        if (splits.empty()) break;
        for (Vec2 m : splits) {
            const CDT::Vertex_handle v = cdt.insert({m.x, m.y});
            v->info() = static_cast<std::uint32_t>(shell.positions.size());
            shell.positions.push_back(locate.point(m));
        }
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        std::array<Vec2, 3> rest;
        std::array<std::uint32_t, 3> tri{};
        for (int k = 0; k < 3; ++k) {
            rest[static_cast<std::size_t>(k)] = {f->vertex(k)->point().x(), f->vertex(k)->point().y()};
            tri[static_cast<std::size_t>(k)] = f->vertex(k)->info();
        }
        if (!polygon_contains(outline, (1.0 / 3) * (rest[0] + rest[1] + rest[2]))) continue;
        shell.triangles.push_back(tri);
        shell.rest.push_back(rest);
    }
}

// Phase 3, for a piece whose flat outline crosses itself: its own triangles, its outline's
// vertices the shared ones (every stretch round it at full resolution), each rest shape its flat
// triangle or, where that is degenerate or turned over, the design's.
void own_triangles(const Patch& p, const FlatPatch& flat, const Samples& samples, SewnShell& shell) {
    std::vector<std::uint32_t> id(p.positions.size(), kNone);
    for (std::uint32_t v : p.boundary_loops[0]) id[v] = samples.corner_id[p.source_vertex[v]];
    for (std::size_t v = 0; v < id.size(); ++v)
        if (id[v] == kNone) {
            id[v] = static_cast<std::uint32_t>(shell.positions.size());
            shell.positions.push_back(p.positions[v]);
        }
    for (const auto& t : p.triangles) {
        shell.triangles.push_back({id[t[0]], id[t[1]], id[t[2]]});
        shell.rest.push_back(usable_rest({p.positions[t[0]], p.positions[t[1]], p.positions[t[2]]},
                                         {flat.uv[t[0]], flat.uv[t[1]], flat.uv[t[2]]}));
    }
}

// The same piece at the preview's resolution: its triangles re-meshed in 3D (CGAL's isotropic
// re-meshing, ops/band.h) at `edge`, the outline kept, every new vertex's flat point read in the
// flat triangle under its nearest design point. Its own triangles when that fails.
void coarse_own_triangles(const Patch& p, const FlatPatch& flat, const Samples& samples, double edge, SewnShell& shell) {
    TriangleSoup soup;
    soup.vertices = p.positions;
    soup.triangles = p.triangles;
    const Mesh design = Mesh::from_soup(soup);
    Mesh work = design;
    std::vector<FaceId> faces(work.surface().faces().begin(), work.surface().faces().end());
    if (!remesh_patch(work, faces, edge, 3)) {
        own_triangles(p, flat, samples, shell);
        return;
    }
    const SurfaceMesh& sm = work.surface();
    std::vector<std::uint32_t> id(sm.num_vertices(), kNone);
    std::vector<Vec2> uv(sm.num_vertices());
    // The outline's vertices are kept where they were, though not always as the same handles
    // (the swap removes a vertex left without faces and adds it again): found by position. A
    // dart's two sides lie on each other in 3D, so one position can be two outline vertices: the
    // one whose neighbours' centroid is nearest that of the re-meshed vertex's is on its side.
    // (Taking either tied a vertex to both sides of the bird's dart, and the piece fell back to
    // its own triangles, 4.6 s of preview instead of under 1.)
    std::map<std::array<double, 3>, std::vector<std::uint32_t>> outline_at;
    for (std::uint32_t v : p.boundary_loops[0]) outline_at[{p.positions[v].x, p.positions[v].y, p.positions[v].z}].push_back(v);
    std::map<std::uint32_t, Vec3> side_of;  // per outline vertex sharing its position: its neighbours' centroid
    for (const auto& [at, vs] : outline_at)
        if (vs.size() > 1)
            for (std::uint32_t v : vs) side_of[v] = Vec3{0, 0, 0};
    if (!side_of.empty()) {
        std::map<std::uint32_t, int> count;
        for (const auto& t : p.triangles)
            for (int k = 0; k < 3; ++k)
                if (auto it = side_of.find(t[k]); it != side_of.end()) {
                    it->second = it->second + p.positions[t[(k + 1) % 3]] + p.positions[t[(k + 2) % 3]];
                    count[t[k]] += 2;
                }
        for (auto& [v, c] : side_of) c = (1.0 / std::max(1, count[v])) * c;
    }
    const MeshPicker picker(design);
    const std::size_t first_new = shell.positions.size();
    for (VertexId v : sm.vertices()) {
        const Vec3 q = work.position(v);
        if (auto it = outline_at.find({q.x, q.y, q.z}); it != outline_at.end()) {
            std::uint32_t w = it->second.front();
            if (it->second.size() > 1) {
                Vec3 centroid{0, 0, 0};
                int n = 0;
                for (VertexId u : CGAL::vertices_around_target(sm.halfedge(v), sm)) centroid = centroid + work.position(u), ++n;
                centroid = (1.0 / std::max(1, n)) * centroid;
                for (std::uint32_t c : it->second)
                    if (norm(side_of[c] - centroid) < norm(side_of[w] - centroid)) w = c;
            }
            id[v.idx()] = samples.corner_id[p.source_vertex[w]];
            uv[v.idx()] = flat.uv[w];
            continue;
        }
        const SurfaceHit hit = picker.closest_point(q);
        const auto c = design.corners(hit.face);
        uv[v.idx()] = hit.barycentric.x * flat.uv[c[0].idx()] + hit.barycentric.y * flat.uv[c[1].idx()] +
                      hit.barycentric.z * flat.uv[c[2].idx()];
        id[v.idx()] = static_cast<std::uint32_t>(shell.positions.size());
        shell.positions.push_back(q);
    }
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::array<Vec2, 3>> rest;
    std::vector<std::uint64_t> directed;
    for (FaceId f : sm.faces()) {
        const auto c = work.corners(f);
        triangles.push_back({id[c[0].idx()], id[c[1].idx()], id[c[2].idx()]});
        rest.push_back(usable_rest({work.position(c[0]), work.position(c[1]), work.position(c[2])},
                                   {uv[c[0].idx()], uv[c[1].idx()], uv[c[2].idx()]}));
        for (int k = 0; k < 3; ++k) directed.push_back((std::uint64_t{triangles.back()[k]} << 32) | triangles.back()[(k + 1) % 3]);
    }
    // A dart's two sides lie on each other in 3D, and the re-meshing can tie a vertex to both
    // (the corpus cat): an edge run twice the same way. Then the piece keeps its own triangles.
    std::sort(directed.begin(), directed.end());
    if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) {
        shell.positions.resize(first_new);
        own_triangles(p, flat, samples, shell);
        return;
    }
    shell.triangles.insert(shell.triangles.end(), triangles.begin(), triangles.end());
    shell.rest.insert(shell.rest.end(), rest.begin(), rest.end());
}

// The rough preview's version of coarse_own_triangles: the folded piece re-meshed in 3D with its
// outline at the samples' resolution too, so the pieces around it are not sewn at full
// resolution along it (the corpus bird and bunny: 3,300 triangles for a 400-a-piece preview).
// The samples are put on the outline (each cut design edge split at its samples, the triangles
// along it fanned from their centroid), pinned with the corners, and CGAL's isotropic
// re-meshing, free to collapse the outline's other vertices along it, runs at `edge` (without
// edge flips); outline vertices it left are collapsed into their neighbour along the outline and
// the inside evened once more. (A dart's sides stay at full resolution: sim_mesh's make_own.) Each
// pinned vertex keeps its sim vertex and its flat point on the flat outline (as piece_outline
// puts it); an inner vertex's flat point is read under its nearest design point. False, with
// `shell` unchanged, when an outline vertex other than a sample survives, or the result is not
// sewable (an edge run twice the same way): the caller then keeps the full outline.
bool coarse_outline_triangles(const Patch& p, const FlatPatch& flat, const Samples& samples, double edge, SewnShell& shell) {
    namespace PMP = CGAL::Polygon_mesh_processing;
    const auto& loop = p.boundary_loops[0];
    std::vector<Vec3> pos = p.positions;
    std::vector<Vec2> uv = flat.uv;
    std::vector<std::uint32_t> sim(p.positions.size(), kNone);  // pinned: its sim vertex
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> inserted;  // loop edge u -> w
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const std::uint32_t u = loop[k], w = loop[(k + 1) % loop.size()];
        const std::uint32_t a = p.source_vertex[u], b = p.source_vertex[w];
        if (samples.corner_id[a] != kNone) sim[u] = samples.corner_id[a];
        for (const auto& [t, id] : samples.along(a, b)) {
            inserted[{u, w}].push_back(static_cast<std::uint32_t>(pos.size()));
            pos.push_back(samples.positions[id]);
            uv.push_back(flat.uv[u] + t * (flat.uv[w] - flat.uv[u]));
            sim.push_back(id);
        }
    }
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (const auto& t : p.triangles) {
        std::vector<std::uint32_t> poly;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t x = t[k], y = t[(k + 1) % 3];
            poly.push_back(x);
            if (auto it = inserted.find({x, y}); it != inserted.end()) poly.insert(poly.end(), it->second.begin(), it->second.end());
            else if (auto jt = inserted.find({y, x}); jt != inserted.end()) poly.insert(poly.end(), jt->second.rbegin(), jt->second.rend());
        }
        if (poly.size() == 3) {
            tris.push_back(t);
            continue;
        }
        const std::uint32_t c = static_cast<std::uint32_t>(pos.size());
        pos.push_back((1.0 / 3) * (p.positions[t[0]] + p.positions[t[1]] + p.positions[t[2]]));
        uv.push_back((1.0 / 3) * (flat.uv[t[0]] + flat.uv[t[1]] + flat.uv[t[2]]));
        sim.push_back(kNone);
        for (std::size_t j = 0; j < poly.size(); ++j) tris.push_back({poly[j], poly[(j + 1) % poly.size()], c});
    }
    SurfaceMesh sub;
    std::vector<VertexId> vid;
    vid.reserve(pos.size());
    for (const Vec3& q : pos) vid.push_back(sub.add_vertex(Point3(q.x, q.y, q.z)));
    for (const auto& t : tris)
        if (sub.add_face(vid[t[0]], vid[t[1]], vid[t[2]]) == SurfaceMesh::null_face()) return false;
    auto pinned = sub.add_property_map<VertexId, bool>("v:_pinned", false).first;
    auto sim_of = sub.add_property_map<VertexId, std::uint32_t>("v:_sim", kNone).first;
    auto uv_of = sub.add_property_map<VertexId, Vec2>("v:_uv", Vec2{0, 0}).first;
    for (std::size_t i = 0; i < pos.size(); ++i) {
        pinned[vid[i]] = sim[i] != kNone;
        sim_of[vid[i]] = sim[i];
        uv_of[vid[i]] = uv[i];
    }
    auto border = sub.add_property_map<EdgeId, bool>("e:_border", false).first;
    for (EdgeId e : sub.edges()) border[e] = sub.is_border(e);
    PMP::isotropic_remeshing(CGAL::faces(sub), edge, sub,
                             CGAL::parameters::number_of_iterations(3)
                                 .edge_is_constrained_map(border)
                                 .vertex_is_constrained_map(pinned)
                                 .protect_constraints(false)
                                 .do_flip(false));
    // Outline vertices the re-mesh could not collapse (the edges that would leave were too long):
    // collapsed into their neighbour along the outline, a pinned one where there is one, then
    // the inside evened again with the outline fixed.
    bool collapsed = false;
    for (bool progress = true; progress;) {
        progress = false;
        for (VertexId v : sub.vertices()) {
            if (sub.is_removed(v) || pinned[v] || !sub.is_border(v)) continue;
            HalfedgeId in = SurfaceMesh::null_halfedge();  // the border halfedge into v
            for (HalfedgeId g : CGAL::halfedges_around_target(sub.halfedge(v), sub))
                if (sub.is_border(g)) in = g;
            if (in == SurfaceMesh::null_halfedge()) continue;
            const VertexId prev = sub.source(in), next = sub.target(sub.next(in));
            const bool to_prev = pinned[prev] || !pinned[next];
            const HalfedgeId h = to_prev ? in : sub.next(in);
            const VertexId keep = to_prev ? prev : next;
            if (!CGAL::Euler::does_satisfy_link_condition(sub.edge(h), sub)) continue;
            const Point3 at = sub.point(keep);
            const bool pin = pinned[keep];
            const std::uint32_t id_kept = sim_of[keep];
            const Vec2 uv_kept = uv_of[keep];
            const VertexId r = CGAL::Euler::collapse_edge(sub.edge(h), sub);
            sub.point(r) = at;
            pinned[r] = pin;
            sim_of[r] = id_kept;
            uv_of[r] = uv_kept;
            progress = collapsed = true;
        }
    }
    if (collapsed) {
        for (EdgeId e : sub.edges()) border[e] = sub.is_border(e);
        PMP::isotropic_remeshing(CGAL::faces(sub), edge, sub,
                                 CGAL::parameters::number_of_iterations(1)
                                     .edge_is_constrained_map(border)
                                     .vertex_is_constrained_map(pinned)
                                     .protect_constraints(true));
    }
    // An inner edge between two pinned vertices that are sewn as an outline edge of the piece
    // (a dart's two sides are one seam: the re-mesh closed the corpus bird's dart near its tip
    // with an edge from one side to the other) would run along that seam edge a second time:
    // such an edge is split at its middle, each of its two triangles split in two from there
    // (as mesh_piece splits a chord). Before, the piece kept its full outline and the bird's
    // rough preview had 3,296 triangles.
    {
        std::vector<std::uint64_t> sewn;  // the outline's edges, as pairs of sim vertices
        for (HalfedgeId h : sub.halfedges())
            if (sub.is_border(h)) sewn.push_back(edge_key(sim_of[sub.source(h)], sim_of[sub.target(h)]));
        std::sort(sewn.begin(), sewn.end());
        std::vector<EdgeId> across;
        for (EdgeId e : sub.edges()) {
            const VertexId a = sub.vertex(e, 0), b = sub.vertex(e, 1);
            if (sub.is_border(e) || !pinned[a] || !pinned[b]) continue;
            if (std::binary_search(sewn.begin(), sewn.end(), edge_key(sim_of[a], sim_of[b]))) across.push_back(e);
        }
        for (EdgeId e : across) {
            const HalfedgeId h = sub.halfedge(e);
            const Point3 mid = CGAL::midpoint(sub.point(sub.source(h)), sub.point(sub.target(h)));
            const HalfedgeId hnew = CGAL::Euler::split_edge(h, sub);  // source(h) -> v, then h: v -> target
            const VertexId v = sub.target(hnew);
            sub.point(v) = mid;
            pinned[v] = false;
            sim_of[v] = kNone;
            CGAL::Euler::split_face(hnew, sub.next(h), sub);
            const HalfedgeId o = sub.opposite(h);  // target -> v
            CGAL::Euler::split_face(o, sub.next(sub.opposite(hnew)), sub);
        }
    }
    sub.collect_garbage();
    TriangleSoup soup;
    soup.vertices = p.positions;
    soup.triangles = p.triangles;
    const Mesh design = Mesh::from_soup(soup);
    const MeshPicker picker(design);
    std::vector<std::uint32_t> id(sub.num_vertices(), kNone);
    std::vector<Vec2> flat_of(sub.num_vertices());
    std::vector<Vec3> added;
    for (VertexId v : sub.vertices()) {
        if (pinned[v]) {
            id[v.idx()] = sim_of[v];
            flat_of[v.idx()] = uv_of[v];
            continue;
        }
        if (sub.is_border(v)) return false;  // an outline vertex between the samples survived
        const Vec3 q = to_vec3(sub.point(v));
        const SurfaceHit hit = picker.closest_point(q);
        const auto c = design.corners(hit.face);
        flat_of[v.idx()] = hit.barycentric.x * flat.uv[c[0].idx()] + hit.barycentric.y * flat.uv[c[1].idx()] +
                           hit.barycentric.z * flat.uv[c[2].idx()];
        id[v.idx()] = static_cast<std::uint32_t>(shell.positions.size() + added.size());
        added.push_back(q);
    }
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::array<Vec2, 3>> rest;
    std::vector<std::uint64_t> directed;
    for (FaceId f : sub.faces()) {
        std::array<VertexId, 3> c{};
        int k = 0;
        for (VertexId v : CGAL::vertices_around_face(sub.halfedge(f), sub)) c[static_cast<std::size_t>(k++)] = v;
        triangles.push_back({id[c[0].idx()], id[c[1].idx()], id[c[2].idx()]});
        rest.push_back(usable_rest({to_vec3(sub.point(c[0])), to_vec3(sub.point(c[1])), to_vec3(sub.point(c[2]))},
                                   {flat_of[c[0].idx()], flat_of[c[1].idx()], flat_of[c[2].idx()]}));
        for (int j = 0; j < 3; ++j) directed.push_back((std::uint64_t{triangles.back()[j]} << 32) | triangles.back()[(j + 1) % 3]);
    }
    std::sort(directed.begin(), directed.end());
    if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
    shell.positions.insert(shell.positions.end(), added.begin(), added.end());
    shell.triangles.insert(shell.triangles.end(), triangles.begin(), triangles.end());
    shell.rest.insert(shell.rest.end(), rest.begin(), rest.end());
    return true;
}

// The pieces (piece_of: per triangle) of the triangles that run along an edge in the same
// direction as another triangle.
std::vector<std::size_t> pieces_sewn_the_same_way(const SewnShell& shell, const std::vector<std::size_t>& piece_of) {
    std::vector<std::pair<std::uint64_t, std::size_t>> directed;  // (edge, triangle)
    directed.reserve(3 * shell.triangles.size());
    for (std::size_t t = 0; t < shell.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            directed.push_back({(std::uint64_t{shell.triangles[t][k]} << 32) | shell.triangles[t][(k + 1) % 3], t});
    std::sort(directed.begin(), directed.end());
    std::vector<std::size_t> pieces;
    for (std::size_t i = 1; i < directed.size(); ++i)
        if (directed[i].first == directed[i - 1].first) {
            pieces.push_back(piece_of[directed[i].second]);
            pieces.push_back(piece_of[directed[i - 1].second]);
        }
    std::sort(pieces.begin(), pieces.end());
    pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
    return pieces;
}

}  // namespace

double fabric_area_mm2(const std::vector<Patch>& patches) {
    double area = 0;
    for (const Patch& p : patches)
        for (const auto& t : p.triangles)
            area += 0.5 * norm(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
    return area;
}

double sim_edge_for(double area_mm2, double triangles, double min_edge_mm) {
    if (!(area_mm2 > 0) || !(triangles > 0)) return min_edge_mm;
    return std::max(min_edge_mm, std::sqrt(4 * area_mm2 / (std::sqrt(3.0) * triangles)));
}

SewnShell sim_mesh(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats, const SimMeshOptions& options) {
    if (!(options.edge_mm > 0) || !std::isfinite(options.edge_mm))
        throw InvalidInput("sim_mesh: edge_mm must be a positive number of millimetres");
    if (patches.size() != flats.size())
        throw InvalidInput("sim_mesh: " + std::to_string(patches.size()) + " pieces but " + std::to_string(flats.size()) +
                           " flat layouts");
    for (const Patch& p : patches) {
        if (p.boundary_loops.size() != 1 || p.boundary_seam.size() != 1 || p.boundary_seam[0].size() != p.boundary_loops[0].size())
            throw InvalidInput("sim_mesh: " + piece_label(p) + " is not a disk with one seamed outline");
        if (p.source_vertex.size() != p.positions.size() || flats[static_cast<std::size_t>(&p - patches.data())].uv.size() != p.positions.size())
            throw InvalidInput("sim_mesh: " + piece_label(p) + " has mismatched vertex lists");
    }
    const double area = fabric_area_mm2(patches);
    if (area / (0.43 * options.edge_mm * options.edge_mm) > kMaxTriangles)
        throw InvalidInput("sim_mesh: an edge of " + format_mm(options.edge_mm) + " would make more than " +
                           std::to_string(static_cast<long long>(kMaxTriangles)) + " triangles on " +
                           std::to_string(static_cast<long long>(area)) + " mm² of fabric");
    const Seams seams(patches);
    // Outlines that cross themselves once resampled (chords across a narrow notch: the corpus
    // bear's ear) get their stretches there resampled twice as finely, for a few rounds, then at
    // the pattern's own outline. A piece whose own outline crosses itself (its flattening folded)
    // keeps its own triangles, its whole outline at full resolution.
    std::vector<int> level(seams.stretches.size(), 0);
    std::vector<char> own(patches.size(), 0);
    constexpr int kFull = 30, kRefineRounds = 4;
    // A piece re-meshed in 3D: with its outline at full resolution (kOwnFullOutline), or, with
    // options.coarse_folded_outlines, first at the samples' (its stretches back at level 0: the
    // crossing that made it so is its flat outline's, which a 3D re-mesh does not use).
    constexpr char kOwnFullOutline = 1, kOwnCoarseOutline = 2;
    // Both sides of a dart are on the one piece: those stretches stay at full resolution (at one
    // segment a side, the re-mesh closed the corpus bird's dart with a triangle from one side to
    // the other, two corners the same sewn vertex).
    auto make_own = [&](std::size_t i, const Outline& outline) {
        own[i] = options.coarse_folded_outlines ? kOwnCoarseOutline : kOwnFullOutline;
        std::map<std::uint32_t, int> runs;  // per stretch: how many separate runs along the outline
        const std::size_t n = outline.stretch.size();
        for (std::size_t k = 0; k < n; ++k)
            if (outline.stretch[k] != outline.stretch[(k + n - 1) % n]) ++runs[outline.stretch[k]];
        for (std::uint32_t c : outline.stretch) level[c] = options.coarse_folded_outlines && runs[c] < 2 ? 0 : kFull;
    };
    for (int round = 0;; ++round) {
        const Samples samples(seams, options.edge_mm, level);
        std::vector<Outline> outlines;
        std::vector<std::uint32_t> crossing;
        std::vector<std::size_t> crossing_pieces;
        for (std::size_t i = 0; i < patches.size(); ++i) {
            outlines.push_back(piece_outline(patches[i], flats[i], samples));
            if (own[i]) continue;
            const std::vector<std::uint32_t> c = crossing_stretches(outlines.back());
            if (!c.empty()) crossing_pieces.push_back(i);
            crossing.insert(crossing.end(), c.begin(), c.end());
        }
        if (!crossing.empty()) {
            std::sort(crossing.begin(), crossing.end());  // each raised once a round
            crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
            bool raised = false;
            for (std::uint32_t c : crossing)
                if (level[c] < kFull) level[c] = round < kRefineRounds ? level[c] + 1 : kFull, raised = true;
            if (!raised)  // at full resolution already: those pieces keep their own triangles
                for (std::size_t i : crossing_pieces) make_own(i, outlines[i]);
            continue;
        }
        // An outline that crosses nowhere but is not simple either (it touches itself: design
        // 178 of the soak, whose whole body fell back to the pattern's 21,714 triangles and ran
        // for minutes) is not helped by finer samples: that piece keeps its own triangles.
        bool touching = false;
        for (std::size_t i = 0; i < patches.size(); ++i)
            if (!own[i] && !simple_outline(outlines[i])) {
                make_own(i, outlines[i]);
                touching = true;
            }
        if (touching) continue;
        SewnShell shell;
        shell.positions = samples.positions;
        std::vector<std::size_t> piece_of;  // per triangle
        bool outline_kept = false;
        for (std::size_t i = 0; i < patches.size() && !outline_kept; ++i) {
            if (own[i] == kOwnCoarseOutline) {
                if (!coarse_outline_triangles(patches[i], flats[i], samples, options.edge_mm, shell)) {
                    own[i] = kOwnFullOutline;  // its outline at full resolution after all
                    for (std::uint32_t c : outlines[i].stretch) level[c] = kFull;
                    outline_kept = true;
                }
            } else if (own[i]) {
                coarse_own_triangles(patches[i], flats[i], samples, options.edge_mm, shell);
            } else {
                mesh_piece(patches[i], flats[i], outlines[i], options.edge_mm, shell);
            }
            piece_of.resize(shell.triangles.size(), i);
        }
        if (outline_kept) continue;
        // Re-meshed pieces sewn the wrong way round at a seam (two triangles running along an
        // edge in the same direction: the bird's beak, two tips 0.2 mm apart either side of its
        // middle seam) keep their own triangles instead, and the rest stays re-meshed; before,
        // the whole object fell back to the pattern's 41k triangles and ran for minutes.
        std::vector<std::size_t> wrong = pieces_sewn_the_same_way(shell, piece_of);
        wrong.erase(std::remove_if(wrong.begin(), wrong.end(), [&](std::size_t i) { return own[i] == kOwnFullOutline; }),
                    wrong.end());
        if (!wrong.empty()) {
            for (std::size_t i : wrong)
                if (own[i] == kOwnCoarseOutline) {
                    own[i] = kOwnFullOutline;
                    for (std::uint32_t c : outlines[i].stretch) level[c] = kFull;
                } else {
                    make_own(i, outlines[i]);
                }
            continue;
        }
        validate_sewn_shell(shell);
        return shell;
    }
}

std::array<Vec2, 3> usable_rest(const std::array<Vec3, 3>& design, const std::array<Vec2, 3>& flat) {
    // A rest shape the simulation can use: counter-clockwise, its height at least kMinRestHeight
    // of its longest edge (validate_sewn_shell refuses far less).
    auto usable = [](const std::array<Vec2, 3>& r) {
        const double l2 = std::max({dot(r[1] - r[0], r[1] - r[0]), dot(r[2] - r[1], r[2] - r[1]), dot(r[0] - r[2], r[0] - r[2])});
        return l2 > 0 && cross(r[1] - r[0], r[2] - r[0]) > kMinRestHeight * l2;
    };
    const Vec3 e1 = design[1] - design[0], e2 = design[2] - design[0];
    const double area3 = 0.5 * norm(cross(e1, e2));
    const double area2 = 0.5 * cross(flat[1] - flat[0], flat[2] - flat[0]);
    if (area2 > kMinRestAreaRatio * area3 && usable(flat)) return flat;
    const double l1 = norm(e1);
    const std::array<Vec2, 3> laid = l1 > 0 ? std::array<Vec2, 3>{Vec2{0, 0}, Vec2{l1, 0}, Vec2{dot(e1, e2) / l1, 2 * area3 / l1}}
                                            : std::array<Vec2, 3>{Vec2{0, 0}, Vec2{0, 0}, Vec2{0, 0}};
    if (usable(laid)) return laid;
    // The design triangle is a needle or a point too (the re-meshing put two of its corners at
    // one place: the corpus bunny's foot, whose whole preview fell back to the pattern's 32,844
    // triangles and ran for 15 minutes): its longest edge, and the least height allowed. It
    // carries next to no area, so it pushes back next to nothing.
    const double length = std::max({norm(e1), norm(e2), norm(design[2] - design[1]), 1e-3});
    return {Vec2{0, 0}, Vec2{length, 0}, Vec2{0.5 * length, 2 * kMinRestHeight * length}};
}

}  // namespace easytoy
