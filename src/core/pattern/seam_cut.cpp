#include "core/pattern/seam_cut.h"

#include "core/pattern/seam_cut_phases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <numbers>

#include "core/ops/mesh_arrays.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Edges shorter than this fraction of the input's mean edge are welded after the seams are in
// (seam_cut.h). Measured on the corpus bear's middle seam: at 0.05 its flat pieces kept edges of
// 0.1 mm beside the seam, stretched to 2.3 mm (1,687 %); at 0.2 the worst edge is 86 %.
constexpr double kWeldFraction = 0.2;
// A triangle with an angle over this is a cap, whose long edge is flipped when it is on no seam.
constexpr double kCapDegrees = 160;
// A vertex whose triangles' angles sum to this much less than 360° is a cone tip (a cone ear's
// point: the cat's have 84°); one beside a seam is put on it (route_through_tips).
constexpr double kTipDeficitDegrees = 180;

// Halfedge h = 3f + k runs from tri[f][k] to tri[f][(k + 1) % 3] (the mesh_arrays layout).
constexpr auto nxt = next_halfedge;  // ops/mesh_arrays.h
constexpr auto prv = prev_halfedge;

std::string seam_name(const std::vector<Seam>& seams, std::size_t s) {
    return "seam \"" + (seams[s].id.empty() ? std::to_string(s) : seams[s].id) + "\"";
}

// The mesh being cut, as arrays that split in O(1): positions, triangles, opposite halfedges,
// a seam label per halfedge (both halves of an edge carry the same), one outgoing halfedge per
// vertex (to walk its star), and for every face the input face it is part of.
struct Cutter {
    std::vector<Vec3> pos;
    std::vector<std::array<std::uint32_t, 3>> tri;
    std::vector<std::uint32_t> opp;
    std::vector<int> label;
    std::vector<std::uint32_t> out;
    std::vector<std::uint32_t> origin;
    // The faces an input face has been split into, as a linked list starting at the input face
    // itself (face indices below the input's count are their own heads): an anchor is located
    // among these, so locating stays O(pieces of one face) without a list per face.
    std::vector<std::uint32_t> next_piece;
    double snap = 0;      // anchors this close to a vertex or edge land on it
    double plane_tol = 0; // vertices this close to a walk's plane are on it
    double edge = 1;      // mean edge length of the input
    // A crossing within this fraction of its edge from a free vertex moves the vertex onto it.
    // Why so far (a twentieth of the edge, not a hair): a crossing at 1 % of an edge leaves a
    // triangle with a 1 % side along the seam; flattening such slivers on a piece's outline folds
    // them, and the seam sides of the teddy's body then differed by 1.5 %.
    double move_fraction = 0.05;
    std::vector<char> pinned;  // anchors and seam vertices: never moved

    std::uint32_t src(std::uint32_t h) const { return tri[h / 3][h % 3]; }
    std::uint32_t dst(std::uint32_t h) const { return tri[h / 3][(h % 3 + 1) % 3]; }
    void link(std::uint32_t h, std::uint32_t o) {
        opp[h] = o;
        opp[o] = h;
    }
    std::uint32_t new_vertex(Vec3 p) {
        pos.push_back(p);
        out.push_back(kNone);
        pinned.push_back(0);
        return static_cast<std::uint32_t>(pos.size() - 1);
    }
    std::uint32_t new_face(std::uint32_t like) {
        const auto f = static_cast<std::uint32_t>(tri.size());
        tri.push_back({});
        opp.insert(opp.end(), 3, kNone);
        label.insert(label.end(), 3, -1);
        const std::uint32_t head = origin[like];
        origin.push_back(head);
        next_piece.push_back(next_piece[head]);
        next_piece[head] = f;
        return f;
    }

    // Splits the edge of halfedge h at p (on it): faces (a,b,c) and (b,a,d) become four.
    std::uint32_t split_edge(std::uint32_t h, Vec3 p) {
        const std::uint32_t f = h / 3, o = opp[h], g = o / 3;
        const std::uint32_t a = src(h), b = dst(h), c = dst(nxt(h)), d = dst(nxt(o));
        const std::uint32_t hbc = nxt(h), hca = prv(h), had = nxt(o), hdb = prv(o);
        const std::uint32_t e_bc = opp[hbc], e_ca = opp[hca], e_ad = opp[had], e_db = opp[hdb];
        const int l_ab = label[h], l_bc = label[hbc], l_ca = label[hca], l_ad = label[had], l_db = label[hdb];
        const std::uint32_t x = new_vertex(p);
        const std::uint32_t f2 = new_face(f), g2 = new_face(g);
        tri[f] = {a, x, c};
        tri[f2] = {x, b, c};
        tri[g] = {b, x, d};
        tri[g2] = {x, a, d};
        const int lf[3] = {l_ab, -1, l_ca}, lf2[3] = {l_ab, l_bc, -1}, lg[3] = {l_ab, -1, l_db}, lg2[3] = {l_ab, l_ad, -1};
        for (int k = 0; k < 3; ++k) {
            label[3 * f + k] = lf[k];
            label[3 * f2 + k] = lf2[k];
            label[3 * g + k] = lg[k];
            label[3 * g2 + k] = lg2[k];
        }
        link(3 * f, 3 * g2);
        link(3 * f2, 3 * g);
        link(3 * f + 1, 3 * f2 + 2);
        link(3 * g + 1, 3 * g2 + 2);
        link(3 * f + 2, e_ca);
        link(3 * f2 + 1, e_bc);
        link(3 * g + 2, e_db);
        link(3 * g2 + 1, e_ad);
        out[x] = 3 * f + 1;
        out[a] = 3 * f;
        out[b] = 3 * g;
        out[c] = 3 * f + 2;
        out[d] = 3 * g + 2;
        return x;
    }

    // Splits face f at p (inside it) into three.
    std::uint32_t split_face(std::uint32_t f, Vec3 p) {
        const auto [a, b, c] = tri[f];
        const std::uint32_t e_ab = opp[3 * f], e_bc = opp[3 * f + 1], e_ca = opp[3 * f + 2];
        const int l_ab = label[3 * f], l_bc = label[3 * f + 1], l_ca = label[3 * f + 2];
        const std::uint32_t x = new_vertex(p);
        const std::uint32_t f2 = new_face(f), f3 = new_face(f);
        tri[f] = {a, b, x};
        tri[f2] = {b, c, x};
        tri[f3] = {c, a, x};
        label[3 * f] = l_ab;
        label[3 * f2] = l_bc;
        label[3 * f3] = l_ca;
        for (std::uint32_t g : {f, f2, f3}) label[3 * g + 1] = label[3 * g + 2] = -1;
        link(3 * f, e_ab);
        link(3 * f2, e_bc);
        link(3 * f3, e_ca);
        link(3 * f + 1, 3 * f2 + 2);
        link(3 * f2 + 1, 3 * f3 + 2);
        link(3 * f3 + 1, 3 * f + 2);
        out[x] = 3 * f + 2;
        out[a] = 3 * f;
        out[b] = 3 * f2;
        out[c] = 3 * f3;
        return x;
    }

    // The vertex at input-face point p (input face `face`): an existing vertex or edge point
    // within `snap`, else a new vertex splitting the piece of the face that holds p.
    std::uint32_t insert_point(std::uint32_t face, Vec3 p) {
        std::uint32_t best = kNone;
        double best_score = -std::numeric_limits<double>::infinity();
        for (std::uint32_t c = face; c != kNone; c = next_piece[c]) {
            const Vec3 a = pos[tri[c][0]], b = pos[tri[c][1]], q = pos[tri[c][2]];
            const Vec3 n = cross(b - a, q - a);
            const double nn = dot(n, n);
            if (!(nn > 0)) continue;
            const double wa = dot(cross(q - b, p - b), n) / nn, wb = dot(cross(a - q, p - q), n) / nn;
            const double score = std::min({wa, wb, 1 - wa - wb});
            if (score > best_score) best_score = score, best = c;
        }
        if (best == kNone) best = face;
        for (std::uint32_t v : tri[best])
            if (norm(pos[v] - p) <= snap) return v;
        // Anchors are often closer together than the mesh's edges (an outline seam has one every
        // ~0.7 mm): one a few % of an edge from a vertex or an edge would leave a sliver on the
        // seam, which flattening folds (the teddy's body had ~100 such seam edges and its seam
        // sides differed by 2 %). So a vertex that close takes the anchor (a free one moves onto
        // it; a held one, an anchor or seam vertex, is used as it is, a hair from the anchor),
        // and an edge that close is split there, its new vertex moved onto the anchor.
        const Vec3 fa = pos[tri[best][0]], fb = pos[tri[best][1]], fc = pos[tri[best][2]];
        const double near = move_fraction * (norm(fb - fa) + norm(fc - fb) + norm(fa - fc)) / 3;
        std::uint32_t closest = kNone;
        for (std::uint32_t v : tri[best])
            if (norm(pos[v] - p) <= near && (closest == kNone || norm(pos[v] - p) < norm(pos[closest] - p))) closest = v;
        if (closest != kNone) {
            if (pinned[closest]) return closest;
            if (can_move(closest, p)) {
                pos[closest] = p;
                return closest;
            }
        }
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t h = 3 * best + k;
            const Vec3 a = pos[src(h)], e = pos[dst(h)] - a;
            const double t = dot(p - a, e) / dot(e, e);
            const Vec3 q = a + t * e;
            if (t > 0 && t < 1 && norm(q - p) <= std::max(snap, near)) {
                // Split there, then the new vertex onto the anchor itself (keeping anchors exact).
                const std::uint32_t x = split_edge(h, q);
                if (can_move(x, p)) pos[x] = p;
                return x;
            }
        }
        return split_face(best, p);
    }

    // Whether vertex v may move to q (along one of its edges) without folding a face round it
    // or leaving one with less than a quarter of its area: a move of a twentieth of an edge on a
    // mesh with a thin triangle at v could.
    bool can_move(std::uint32_t v, Vec3 q) const {
        std::uint32_t h = out[v];
        do {
            const std::uint32_t f = h / 3, k = h % 3;
            const Vec3 b = pos[tri[f][(k + 1) % 3]], c = pos[tri[f][(k + 2) % 3]];
            const Vec3 before = cross(b - pos[v], c - pos[v]), after = cross(b - q, c - q);
            if (!(dot(before, after) > 0.25 * dot(before, before))) return false;
            h = opp[prv(h)];
        } while (h != out[v]);
        return true;
    }

    std::uint32_t halfedge_between(std::uint32_t v, std::uint32_t w) const {
        std::uint32_t h = out[v];
        do {
            if (dst(h) == w) return h;
            h = opp[prv(h)];
        } while (h != out[v]);
        return kNone;
    }

    struct Step {
        double score;
        std::uint32_t vertex;  // an existing vertex on the plane, or kNone
        std::uint32_t edge;    // else the halfedge whose edge the plane crosses
        Vec3 point;
        bool move = false;     // the vertex moves to `point` (a hair away, along an edge)
    };

    // The ways the plane (through `origin`, unit normal n) leaves vertex v, best first by the
    // direction's agreement with `dir`, never back to `prev`.
    std::vector<Step> steps_from(std::uint32_t v, std::uint32_t prev, Vec3 origin, Vec3 n, Vec3 dir) const {
        std::vector<Step> steps;
        const Vec3 pv = pos[v], u = normalized(dir);
        auto add = [&](std::uint32_t w, std::uint32_t e, Vec3 q, bool move = false) {
            if (w != kNone && (w == prev || w == v)) return;
            for (const Step& s : steps)
                if (w != kNone && s.vertex == w) return;
            steps.push_back({dot(normalized(q - pv), u), w, e, q, move});
        };
        std::uint32_t h = out[v];
        do {
            const std::uint32_t e = nxt(h);
            const std::uint32_t a = src(e), b = dst(e);
            const double da = dot(pos[a] - origin, n), db = dot(pos[b] - origin, n);
            const bool on_a = std::abs(da) <= plane_tol, on_b = std::abs(db) <= plane_tol;
            if (on_a) add(a, kNone, pos[a]);
            if (on_b) add(b, kNone, pos[b]);
            if (!on_a && !on_b && (da > 0) != (db > 0)) {
                // A crossing a hair from a vertex would leave a sliver: the vertex (if no seam
                // holds it) moves onto the plane along the edge instead.
                const double t = da / (da - db);
                const Vec3 q = pos[a] + t * (pos[b] - pos[a]);
                if (t < move_fraction && !pinned[a] && can_move(a, q))
                    add(a, kNone, q, true);
                else if (1 - t < move_fraction && !pinned[b] && can_move(b, q))
                    add(b, kNone, q, true);
                else
                    add(kNone, e, q);
            }
            h = opp[prv(h)];
        } while (h != out[v]);
        std::sort(steps.begin(), steps.end(), [](const Step& x, const Step& y) { return x.score > y.score; });
        return steps;
    }

    // Inserts the seam segment from vertex va to vb as a chain of edges labelled `seam`, appending
    // the vertices after va to `chain`. Returns false (labels undone) if the walk wanders off.
    bool walk(std::uint32_t va, std::uint32_t vb, Vec3 n, int seam, bool backwards,
              std::vector<std::uint32_t>& chain) {
        const Vec3 pa = pos[va], pb = pos[vb];
        const double limit = 4 * norm(pb - pa) + 8 * edge;
        std::vector<std::pair<std::uint32_t, int>> relabelled;  // halfedge, its label before
        std::vector<std::pair<std::uint32_t, Vec3>> moved;      // vertex, its position before
        std::vector<std::uint32_t> newly_pinned;
        std::vector<std::uint32_t> visited;
        std::uint32_t v = va, prev = kNone;
        Vec3 dir = pb - pa;
        double length = 0;
        bool first = true;
        while (v != vb) {
            std::vector<Step> steps = steps_from(v, prev, pa, n, dir);
            if (steps.empty() || length > limit || visited.size() > tri.size()) {
                // Undone, so that the other direction starts from the mesh as it was (the edges
                // split on the way stay split: harmless extra vertices on straight edges).
                for (auto it = relabelled.rbegin(); it != relabelled.rend(); ++it)
                    label[it->first] = label[opp[it->first]] = it->second;
                for (auto it = moved.rbegin(); it != moved.rend(); ++it) pos[it->first] = it->second;
                for (std::uint32_t x : newly_pinned) pinned[x] = 0;
                return false;
            }
            // The retry starts the other way: the direction furthest from the chord.
            const Step s = first && backwards ? steps.back() : steps.front();
            first = false;
            if (s.move) {
                moved.push_back({s.vertex, pos[s.vertex]});
                pos[s.vertex] = s.point;
            }
            const std::uint32_t w = s.vertex != kNone ? s.vertex : split_edge(s.edge, s.point);
            const std::uint32_t h = halfedge_between(v, w);
            relabelled.push_back({h, label[h]});
            label[h] = label[opp[h]] = seam;
            for (std::uint32_t x : {v, w})
                if (!pinned[x]) {
                    pinned[x] = 1;
                    newly_pinned.push_back(x);
                }
            length += norm(pos[w] - pos[v]);
            dir = pos[w] - pos[v];
            prev = v;
            v = w;
            visited.push_back(w);
        }
        chain.insert(chain.end(), visited.begin(), visited.end());
        return true;
    }

    // The seam segment from va to vb along existing edges, when no plane walk gets there (the
    // outline of a merged toy can jump where a limb meets the body, and a plane through two
    // anchors there runs into held vertices): the shortest path of edges (Dijkstra) that passes
    // through no held vertex and no seam edge, within the walk's length limit. Appends the
    // vertices after va to `chain`; false when there is none.
    bool edge_path(std::uint32_t va, std::uint32_t vb, int seam, std::vector<std::uint32_t>& chain) {
        const double limit = 4 * norm(pos[vb] - pos[va]) + 8 * edge;
        std::vector<std::pair<std::uint32_t, double>> touched;  // vertex, its distance (to reset)
        std::vector<double>& dist = scratch_dist;
        std::vector<std::uint32_t>& from = scratch_from;
        dist.resize(pos.size(), std::numeric_limits<double>::infinity());
        from.resize(pos.size(), kNone);
        using Item = std::pair<double, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
        dist[va] = 0;
        touched.push_back({va, 0});
        queue.push({0, va});
        bool reached = false;
        while (!queue.empty()) {
            const auto [d, v] = queue.top();
            queue.pop();
            if (d > dist[v]) continue;
            if (v == vb) {
                reached = true;
                break;
            }
            if (v != va && pinned[v]) continue;  // no path through a held vertex
            std::uint32_t h = out[v];
            do {
                const std::uint32_t w = dst(h);
                const double nd = d + norm(pos[w] - pos[v]);
                if (label[h] < 0 && nd <= limit && nd < dist[w]) {
                    if (dist[w] == std::numeric_limits<double>::infinity()) touched.push_back({w, 0});
                    dist[w] = nd;
                    from[w] = v;
                    queue.push({nd, w});
                }
                h = opp[prv(h)];
            } while (h != out[v]);
        }
        std::vector<std::uint32_t> path;
        if (reached)
            for (std::uint32_t v = vb; v != va; v = from[v]) path.push_back(v);
        for (const auto& [v, unused] : touched) {
            dist[v] = std::numeric_limits<double>::infinity();
            from[v] = kNone;
        }
        if (!reached) return false;
        std::reverse(path.begin(), path.end());
        std::uint32_t prev = va;
        for (std::uint32_t w : path) {
            const std::uint32_t h = halfedge_between(prev, w);
            label[h] = label[opp[h]] = seam;
            pinned[prev] = pinned[w] = 1;
            prev = w;
        }
        chain.insert(chain.end(), path.begin(), path.end());
        return true;
    }
    std::vector<double> scratch_dist;
    std::vector<std::uint32_t> scratch_from;

    // --- Welding: no edge shorter than a fraction of the mesh's edges -------------------------
    //
    // Anchors a hair from a held vertex, a seam doubling back on itself or several seams meeting
    // leave edges of a hundredth of the mesh's edge length on the seams (the merged teddy body's
    // outline had triangles of 1e-4 mm²). Flat, any error of a tenth of a millimetre on such an
    // edge is a strain of hundreds of %, and flattening them folds the outline. Every edge shorter
    // than `min_len` is collapsed before the patches are made, so both sides of a seam lose the
    // same edges: a free vertex moves onto a seam vertex, a seam vertex onto the next one along
    // its seam; ends of open seams, crossings and junctions (rank 2) never move. A weld that would
    // pinch a vertex, join two different seams, or turn a face over is not made at all: the
    // arrays are left as they were and false is returned.

    // 0: off the seams; 1: inside one seam; 2: an end, a crossing or a junction of seams.
    std::vector<char> vertex_rank() const {
        std::vector<int> degree(pos.size(), 0), first(pos.size(), -1);
        std::vector<char> rank(pos.size(), 0);
        for (std::uint32_t h = 0; h < label.size(); ++h) {
            if (label[h] < 0) continue;
            const std::uint32_t v = src(h);
            ++degree[v];
            if (first[v] < 0) first[v] = label[h];
            else if (first[v] != label[h]) rank[v] = 2;
        }
        for (std::size_t v = 0; v < pos.size(); ++v)
            if (degree[v] > 0 && rank[v] == 0) rank[v] = degree[v] == 2 ? 1 : 2;
        return rank;
    }

    // The halfedge a -> b, or kNone.
    std::uint32_t halfedge(std::uint32_t a, std::uint32_t b) const {
        std::uint32_t h = out[a];
        for (std::size_t n = 0; h != kNone && n < tri.size(); ++n) {
            if (dst(h) == b) return h;
            h = opp[prv(h)];
            if (h == out[a]) break;
        }
        return kNone;
    }

    // A seam chain records the vertices its walk made; an edge of it split later (another seam
    // ending on it inserts its end there: the ring's strokes on its outline) leaves a step that
    // is no longer an edge. The vertices in between, along that seam's labelled edges, go back in.
    void refresh_chains(std::vector<std::vector<std::uint32_t>>& chains, const std::vector<char>& closed) const {
        for (std::size_t s = 0; s < chains.size(); ++s) {
            auto& chain = chains[s];
            const std::size_t steps = closed[s] ? chain.size() : (chain.empty() ? 0 : chain.size() - 1);
            std::vector<std::uint32_t> next;
            for (std::size_t i = 0; i < steps; ++i) {
                const std::uint32_t v = chain[i], w = chain[(i + 1) % chain.size()];
                next.push_back(v);
                if (v == w || halfedge(v, w) != kNone) continue;
                // Along edges labelled s from v to w, breadth first, a few steps at most.
                std::vector<std::pair<std::uint32_t, std::uint32_t>> seen{{v, kNone}};  // (vertex, parent index)
                std::size_t found = kNone;
                for (std::size_t k = 0; k < seen.size() && found == kNone && seen.size() < 64; ++k) {
                    const std::uint32_t x = seen[k].first;
                    std::uint32_t h = out[x];
                    for (std::size_t n = 0; h != kNone && n < 64; ++n) {
                        const std::uint32_t y = dst(h);
                        bool known = false;
                        for (const auto& q : seen) known = known || q.first == y;
                        if (label[h] == static_cast<int>(s) && !known) {
                            seen.push_back({y, static_cast<std::uint32_t>(k)});
                            if (y == w) {
                                found = seen.size() - 1;
                                break;
                            }
                        }
                        h = opp[prv(h)];
                        if (h == out[x]) break;
                    }
                }
                if (found == kNone) continue;  // left as it was: the weld then keeps its hands off
                std::vector<std::uint32_t> between;
                for (std::size_t k = seen[found].second; k != 0; k = seen[k].second) between.push_back(seen[k].first);
                next.insert(next.end(), between.rbegin(), between.rend());
            }
            if (!closed[s] && !chain.empty()) next.push_back(chain.back());
            chain = std::move(next);
        }
    }

    bool weld_short_edges(double min_len, std::vector<std::vector<std::uint32_t>>& chains,
                          const std::vector<char>& closed) {
        refresh_chains(chains, closed);
        // Phase 1: which vertices join which (union-find, shortest edges first). A vertex whose
        // move turned a face over in an earlier round is frozen (never moves) in the next.
        std::vector<char> rank = vertex_rank();
        for (std::size_t s = 0; s < chains.size(); ++s)
            if (!closed[s] && !chains[s].empty()) rank[chains[s].front()] = rank[chains[s].back()] = 2;
        std::vector<std::pair<double, std::uint32_t>> shorts;
        for (std::uint32_t h = 0; h < opp.size(); ++h) {
            if (h > opp[h]) continue;
            const double l = norm(pos[dst(h)] - pos[src(h)]);
            if (l < min_len) shorts.emplace_back(l, h);
        }
        if (shorts.empty()) return true;
        std::sort(shorts.begin(), shorts.end());
        std::vector<char> frozen(pos.size(), 0);
        std::vector<std::uint32_t> root(pos.size()), index;
        auto find = [&](std::uint32_t x) {
            while (root[x] != x) x = root[x] = root[root[x]];
            return x;
        };
        std::vector<Vec3> new_pos;
        std::vector<std::array<std::uint32_t, 3>> new_tri;
        std::vector<int> new_label;
        std::vector<std::uint32_t> new_origin;
        // Phases 1-3 again, with more vertices frozen, when two seams would come to share an
        // edge (hand-drawn seams meeting at a corner of the cat's middle seam did).
        std::vector<std::uint32_t> new_opp, corners, new_out;
        std::vector<std::vector<std::uint32_t>> new_chains;
        for (int attempt = 0;; ++attempt) {
        if (attempt == 16) return false;
        for (int round = 0;; ++round) {
            if (round == 8) return false;
            std::iota(root.begin(), root.end(), 0u);
            std::vector<char> set_frozen = frozen;  // per root: a member is frozen
            bool any = false;
            for (const auto& [length, h] : shorts) {
                std::uint32_t a = find(src(h)), b = find(dst(h));
                if (a == b || norm(pos[a] - pos[b]) >= min_len) continue;
                const bool seam_edge = label[h] >= 0;
                if (seam_edge ? (rank[a] == 2 && rank[b] == 2) : std::min(rank[a], rank[b]) > 0) continue;
                if (rank[b] > rank[a] || (rank[b] == rank[a] && b < a)) std::swap(a, b);
                if (set_frozen[b]) {  // b's set may not move: a's, if it may
                    if (rank[a] != rank[b] || set_frozen[a]) continue;
                    std::swap(a, b);
                }
                root[b] = a;  // b's set moves onto a
                set_frozen[a] = set_frozen[a] || set_frozen[b];
                any = true;
            }
            if (!any) return true;
            // Phase 2: the welded arrays; a face turned over freezes the corners that moved.
            index.assign(pos.size(), kNone);
            new_pos.clear();
            new_tri.clear();
            new_label.clear();
            new_origin.clear();
            bool flipped = false;
            for (std::uint32_t f = 0; f < tri.size(); ++f) {
                std::array<std::uint32_t, 3> t{};
                for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = find(tri[f][static_cast<std::size_t>(k)]);
                if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
                const Vec3 before = cross(pos[tri[f][1]] - pos[tri[f][0]], pos[tri[f][2]] - pos[tri[f][0]]);
                const Vec3 after = cross(pos[t[1]] - pos[t[0]], pos[t[2]] - pos[t[0]]);
                if (!(dot(before, after) > 0.05 * dot(before, before))) {
                    for (std::uint32_t v : tri[f])
                        if (find(v) != v) frozen[v] = 1;
                    flipped = true;
                    continue;
                }
                for (auto& v : t) {
                    if (index[v] == kNone) {
                        index[v] = static_cast<std::uint32_t>(new_pos.size());
                        new_pos.push_back(pos[v]);
                    }
                    v = index[v];
                }
                new_tri.push_back(t);
                for (int k = 0; k < 3; ++k) new_label.push_back(label[3 * f + static_cast<std::uint32_t>(k)]);
                new_origin.push_back(origin[f]);
            }
            if (!flipped) break;
        }
        // The vertices that moved into any of these (welded) vertices stay where they are in the
        // next attempt; false when none had moved (nothing to undo).
        auto freeze_into = [&](const std::vector<char>& bad) {
            bool any_frozen = false;
            for (std::uint32_t v = 0; v < pos.size(); ++v) {
                const std::uint32_t w = index[find(v)];
                if (find(v) != v && w != kNone && bad[w] && !frozen[v]) frozen[v] = 1, any_frozen = true;
            }
            return any_frozen;
        };
        // An edge with other than one face on each side (two collapses pinched it): undone.
        {
            std::vector<std::uint64_t> sides;
            sides.reserve(3 * new_tri.size());
            for (const auto& t : new_tri)
                for (int k = 0; k < 3; ++k) sides.push_back((std::uint64_t{t[k]} << 32) | t[(k + 1) % 3]);
            std::sort(sides.begin(), sides.end());
            std::vector<char> bad(new_pos.size(), 0);
            bool any_bad = false;
            for (std::size_t i = 0; i < sides.size(); ++i) {
                const std::uint64_t e = sides[i], r = (e << 32) | (e >> 32);
                if ((i + 1 < sides.size() && sides[i + 1] == e) || !std::binary_search(sides.begin(), sides.end(), r))
                    bad[e >> 32] = bad[e & 0xffffffffu] = 1, any_bad = true;
            }
            if (any_bad) {
                if (!freeze_into(bad)) return false;
                continue;
            }
        }
        MeshArrays welded{new_pos, new_tri};
        try {
            new_opp = opposite_halfedges(welded);
        } catch (const TopologyError&) {
            return false;
        }
        // No pinched vertex: the faces round each vertex form one fan.
        corners.assign(new_pos.size(), 0);
        new_out.assign(new_pos.size(), kNone);
        for (std::uint32_t h = 0; h < 3 * new_tri.size(); ++h) {
            const std::uint32_t v = new_tri[h / 3][h % 3];
            ++corners[v];
            new_out[v] = h;
        }
        {
            std::vector<char> pinched(new_pos.size(), 0);
            bool any_pinched = false;
            for (std::uint32_t v = 0; v < new_pos.size(); ++v) {
                std::uint32_t h = new_out[v], n = 0;
                do {
                    ++n;
                    h = new_opp[prv(h)];
                } while (h != new_out[v] && n <= corners[v]);
                if (n != corners[v]) pinched[v] = 1, any_pinched = true;
            }
            if (any_pinched) {
                if (!freeze_into(pinched)) return false;
                continue;
            }
        }
        // Phase 3: the seams' chains on the welded vertices, and the edge labels again from them
        // (each seam edge is a step of its chain): two seams on one edge, or a step that is no
        // longer an edge, and nothing is welded.
        new_chains = chains;
        for (auto& chain : new_chains) {
            std::vector<std::uint32_t> next;
            for (std::uint32_t v : chain) {
                const std::uint32_t w = index[find(v)];
                if (w == kNone) return false;
                if (next.empty() || next.back() != w) next.push_back(w);
            }
            chain = std::move(next);
        }
        for (std::size_t s = 0; s < new_chains.size(); ++s)
            if (closed[s] && new_chains[s].size() > 1 && new_chains[s].back() == new_chains[s].front()) new_chains[s].pop_back();
        std::fill(new_label.begin(), new_label.end(), -1);
        std::uint32_t conflict[2] = {kNone, kNone};
        std::vector<char> moved(new_pos.size(), 0);  // per welded vertex: a vertex moved into it
        for (std::uint32_t v = 0; v < pos.size(); ++v)
            if (find(v) != v && index[find(v)] != kNone) moved[index[find(v)]] = 1;
        for (std::size_t s = 0; s < new_chains.size() && conflict[0] == kNone; ++s) {
            const auto& chain = new_chains[s];
            const std::size_t steps = closed[s] ? chain.size() : (chain.empty() ? 0 : chain.size() - 1);
            if (closed[s] && chain.size() < 3) return false;
            for (std::size_t i = 0; i < steps; ++i) {
                const std::uint32_t v = chain[i], w = chain[(i + 1) % chain.size()];
                std::uint32_t h = new_out[v], n = 0, found = kNone;
                do {  // round v's fan for the halfedge v -> w
                    if (new_tri[h / 3][(h % 3 + 1) % 3] == w) found = h;
                    h = new_opp[prv(h)];
                } while (h != new_out[v] && ++n <= corners[v]);
                if (found == kNone) {  // the weld took the edge away (both its faces collapsed)
                    if (!moved[v] && !moved[w]) return false;
                    conflict[0] = v, conflict[1] = w;
                    break;
                }
                const int seam = static_cast<int>(s);
                if (new_label[found] >= 0 && new_label[found] != seam) {
                    // Two seams on one edge. If the weld made it so, that weld is undone below;
                    // if they shared it already (two drawn seams overlapping), the first keeps it,
                    // as the walk left it.
                    if (!moved[v] && !moved[w]) continue;
                    conflict[0] = v, conflict[1] = w;
                    break;
                }
                new_label[found] = new_label[new_opp[found]] = seam;
            }
        }
        if (conflict[0] == kNone) break;
        // Two seams on one edge, or a seam step lost: the vertices that moved into its ends stay
        // where they are.
        std::vector<char> ends(new_pos.size(), 0);
        ends[conflict[0]] = ends[conflict[1]] = 1;
        if (!freeze_into(ends)) return false;
        }
        chains = std::move(new_chains);
        std::vector<char> new_pinned(new_pos.size(), 0);
        for (std::uint32_t v = 0; v < pos.size(); ++v)
            if (index[find(v)] != kNone && pinned[v]) new_pinned[index[find(v)]] = 1;
        pos = std::move(new_pos);
        tri = std::move(new_tri);
        label = std::move(new_label);
        opp = std::move(new_opp);
        origin = std::move(new_origin);
        out = std::move(new_out);
        pinned = std::move(new_pinned);
        next_piece.assign(tri.size(), kNone);  // the anchors are all placed: no more locating
        return true;
    }

    // --- Relaxing: no short edge left at a free vertex ---------------------------------------
    //
    // A short edge the weld had to leave (collapsing it would have turned a face over: the
    // merged teddy's crotch kept a 0.07 mm edge from a free vertex to its outline, stretched by
    // 971 % once flat) is lengthened instead: its free end (off the seams, not an anchor) moves
    // to the centre of its neighbours, in its tangent plane, when no face round it turns over or
    // keeps less than a twentieth of its area. The surface moves by a fraction of an edge, along
    // itself. Returns the number of moves.
    int relax_short_edges(double min_len) {
        const std::vector<char> rank = vertex_rank();
        auto free_vertex = [&](std::uint32_t v) { return rank[v] == 0 && !pinned[v] && out[v] != kNone; };
        int moves = 0;
        for (int pass = 0; pass < 4; ++pass) {
            std::vector<std::uint32_t> ends;
            for (std::uint32_t h = 0; h < opp.size(); ++h)
                if (norm(pos[dst(h)] - pos[src(h)]) < min_len && free_vertex(src(h))) ends.push_back(src(h));
            std::sort(ends.begin(), ends.end());
            ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
            int this_pass = 0;
            for (std::uint32_t v : ends) {
                // The fan round v: its neighbours and its faces.
                Vec3 centre{}, normal{};
                std::vector<std::uint32_t> fan;
                std::uint32_t h = out[v];
                do {
                    fan.push_back(h);
                    centre = centre + pos[dst(h)];
                    normal = normal + cross(pos[dst(h)] - pos[v], pos[dst(nxt(h))] - pos[v]);
                    h = opp[prv(h)];
                } while (h != out[v] && fan.size() <= tri.size());
                if (h != out[v] || !(norm(normal) > 0)) continue;
                centre = (1.0 / static_cast<double>(fan.size())) * centre;
                const Vec3 n = normalized(normal), d = centre - pos[v];
                const Vec3 q = pos[v] + (d - dot(d, n) * n);
                bool ok = true;
                for (std::uint32_t g : fan) {
                    const Vec3 b = pos[dst(g)], c = pos[dst(nxt(g))];
                    const Vec3 before = cross(b - pos[v], c - pos[v]), after = cross(b - q, c - q);
                    if (!(dot(before, after) > 0.05 * dot(before, before))) ok = false;
                }
                if (!ok) continue;
                pos[v] = q;
                ++this_pass;
            }
            moves += this_pass;
            if (this_pass == 0) break;
        }
        return moves;
    }

    // --- Flips: no cap off the seams ---------------------------------------------------------
    //
    // A cap is a triangle with one angle near 180°: its apex lies almost on its long edge. The
    // exact union leaves them where two parts meet (the teddy's armpits, crotch and neck), and a
    // seam walk leaves them beside a vertex it passed close to. Flat, a cap's cotangent weight is
    // large and negative, and ARAP folds the piece there. Flipping the long edge (when it is on
    // no seam) replaces the cap and its neighbour by two triangles that meet at the apex: the
    // surface moves by at most the cap's height, and the labels and the input faces stay.
    // Returns the number of flips made.
    int flip_caps(double cap_deg) {
        const double cap_cos = std::cos(cap_deg * std::numbers::pi / 180);
        auto cos_at = [&](std::uint32_t f, int k) {  // cosine of the angle of face f at corner k
            const Vec3 p = pos[tri[f][k]], u = pos[tri[f][(k + 1) % 3]] - p, w = pos[tri[f][(k + 2) % 3]] - p;
            const double d = norm(u) * norm(w);
            return d > 0 ? dot(u, w) / d : -1.0;
        };
        auto worst_cos = [&](std::uint32_t f) { return std::min({cos_at(f, 0), cos_at(f, 1), cos_at(f, 2)}); };
        auto normal_of = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
            return cross(pos[b] - pos[a], pos[d] - pos[a]);
        };
        int flips = 0;
        for (int pass = 0; pass < 8; ++pass) {
            int this_pass = 0;
            for (std::uint32_t f = 0; f < tri.size(); ++f) {
                int k = -1;  // the obtuse corner, if f is a cap
                for (int j = 0; j < 3; ++j)
                    if (cos_at(f, j) < cap_cos) k = j;
                if (k < 0) continue;
                const std::uint32_t h = 3 * f + static_cast<std::uint32_t>((k + 1) % 3);  // the long edge a -> b
                if (label[h] >= 0) continue;
                const std::uint32_t o = opp[h], g = o / 3;
                const std::uint32_t a = src(h), b = dst(h), c = tri[f][k], d = dst(nxt(o));
                if (c == d || halfedge(c, d) != kNone) continue;
                // The new faces (c, a, d) and (d, b, c) must face the old ones' way and be better.
                const Vec3 nf = normal_of(a, b, c), ng = normal_of(b, a, d);
                const Vec3 n1 = normal_of(c, a, d), n2 = normal_of(d, b, c);
                const Vec3 up = nf + ng;
                if (!(dot(n1, up) > 0 && dot(n2, up) > 0 && dot(n1, ng) > 0 && dot(n2, ng) > 0)) continue;
                const double before = std::min(worst_cos(f), worst_cos(g));
                const std::uint32_t xf1 = opp[nxt(h)], xf2 = opp[prv(h)];  // b->c, c->a
                const std::uint32_t yg1 = opp[nxt(o)], yg2 = opp[prv(o)];  // a->d, d->b
                const int lf1 = label[nxt(h)], lf2 = label[prv(h)], lg1 = label[nxt(o)], lg2 = label[prv(o)];
                const auto old_f = tri[f], old_g = tri[g];
                tri[f] = {c, a, d};
                tri[g] = {d, b, c};
                if (std::min(worst_cos(f), worst_cos(g)) <= before) {
                    tri[f] = old_f, tri[g] = old_g;
                    continue;
                }
                // Halfedges: f = c->a, a->d, d->c; g = d->b, b->c, c->d.
                link(3 * f + 0, xf2), label[3 * f + 0] = lf2;
                link(3 * f + 1, yg1), label[3 * f + 1] = lg1;
                link(3 * g + 0, yg2), label[3 * g + 0] = lg2;
                link(3 * g + 1, xf1), label[3 * g + 1] = lf1;
                link(3 * f + 2, 3 * g + 2), label[3 * f + 2] = label[3 * g + 2] = -1;
                out[c] = 3 * f + 0, out[a] = 3 * f + 1, out[d] = 3 * g + 0, out[b] = 3 * g + 1;
                ++this_pass;
            }
            flips += this_pass;
            if (this_pass == 0) break;
        }
        return flips;
    }

    // A cone tip (an angle sum under 360° − kTipDeficitDegrees) one triangle away from a seam is
    // put on the seam: the seam edge a → b opposite it becomes a → tip → b, the tip's triangle
    // going to the other side. No vertex moves, and both sides of the seam follow the new chain.
    // Flat, a tip inside a piece must open to 360°, which crushes the triangles round it: the
    // cat's cone ears, whose tips the front/back section passed 0.2 mm from, had an edge 81 % off.
    // On the seam, the tip is a corner of both pieces. Of the seam edges opposite the tip, the one
    // whose triangle's angle at the tip is nearest half the angle sum is taken, so that neither
    // piece gets a spike. Returns the number of tips put on seams.
    int route_through_tips(std::vector<std::vector<std::uint32_t>>& chains, const std::vector<char>& closed) {
        std::vector<double> angle_sum(pos.size(), 0.0);
        auto angle_at = [&](std::uint32_t f, int k) {
            const Vec3 p = pos[tri[f][k]], u = pos[tri[f][(k + 1) % 3]] - p, w = pos[tri[f][(k + 2) % 3]] - p;
            const double d = norm(u) * norm(w);
            return d > 0 ? std::acos(std::clamp(dot(u, w) / d, -1.0, 1.0)) : 0.0;
        };
        for (std::uint32_t f = 0; f < tri.size(); ++f)
            for (int k = 0; k < 3; ++k) angle_sum[tri[f][k]] += angle_at(f, k);
        const double tip_sum = (360 - kTipDeficitDegrees) * std::numbers::pi / 180;
        std::vector<std::uint32_t> tips;
        for (std::uint32_t v = 0; v < pos.size(); ++v)
            if (angle_sum[v] < tip_sum) tips.push_back(v);
        int routed = 0;
        // Again while tips move onto seams: one put on a seam can bring another beside it (the
        // bird's beak, two tips 0.2 mm apart either side of its middle seam).
        for (int pass = 0, before = -1; pass < 4 && routed != before; ++pass) {
        before = routed;
        const std::vector<char> rank = vertex_rank();
        for (std::uint32_t t = 0; t < pos.size(); ++t) {
            if (rank[t] != 0 || out[t] == kNone || !(angle_sum[t] < tip_sum)) continue;
            std::uint32_t best = kNone;  // the halfedge a -> b opposite t, in t's face
            double best_gap = std::numeric_limits<double>::infinity();
            bool twin_tip = false;  // another tip within an edge's length
            for (std::uint32_t w : tips) twin_tip = twin_tip || (w != t && norm(pos[w] - pos[t]) < edge);
            std::uint32_t h = out[t];
            for (std::size_t n = 0; n < tri.size(); ++n) {
                const std::uint32_t ab = nxt(h);  // h: t -> a, nxt(h): a -> b
                if (label[ab] >= 0) {
                    const double gap = std::abs(angle_at(h / 3, static_cast<int>(h % 3)) - 0.5 * angle_sum[t]);
                    if (gap < best_gap) best_gap = gap, best = ab;
                }
                h = opp[prv(h)];
                if (h == out[t]) break;
            }
            // Two tips side by side (the bird's beak, mirrored onto itself by symmetrize: one tip
            // either side of its middle seam) are left as they are: putting one on the seam crushed
            // the other against it (an edge 93 % off).
            if (best == kNone || twin_tip) continue;
            const int seam = label[best];
            const std::uint32_t a = src(best), b = dst(best), ta = prv(best), bt = nxt(best);
            // The chain runs a, b or b, a: put t between them.
            auto& chain = chains[static_cast<std::size_t>(seam)];
            const std::size_t m = chain.size();
            std::size_t at = kNone;
            for (std::size_t i = 0; i < m && at == kNone; ++i) {
                const std::size_t j = i + 1 < m ? i + 1 : (closed[static_cast<std::size_t>(seam)] ? 0 : kNone);
                if (j == kNone) break;
                if ((chain[i] == a && chain[j] == b) || (chain[i] == b && chain[j] == a)) at = i + 1;
            }
            if (at == kNone) continue;  // the chain skips this edge (a weld left it): leave it
            chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(at), t);
            label[best] = label[opp[best]] = -1;
            label[ta] = label[opp[ta]] = label[bt] = label[opp[bt]] = seam;
            ++routed;
        }
        }
        return routed;
    }
};

Vec3 checked_barycentric(const SurfaceAnchor& a, const std::vector<Seam>& seams, std::size_t s, std::size_t i) {
    const Vec3 w = a.barycentric;
    const std::string where = seam_name(seams, s) + ", anchor " + std::to_string(i);
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || std::abs(w.x + w.y + w.z - 1) > 1e-6)
        throw InvalidInput(where + ": barycentric weights must be finite and sum to 1");
    if (std::min({w.x, w.y, w.z}) < -1e-6) throw InvalidInput(where + ": the point lies outside its face");
    return w;
}

}  // namespace

DiskCheck disk_check(const Patch& patch) {
    DiskCheck t;
    std::size_t boundary = 0;
    for (const auto& loop : patch.boundary_loops) boundary += loop.size();
    const auto V = static_cast<long>(patch.positions.size()), F = static_cast<long>(patch.triangles.size());
    const long E = (3 * F + static_cast<long>(boundary)) / 2;
    t.euler = static_cast<int>(V - E + F);
    t.boundary_loops = static_cast<int>(patch.boundary_loops.size());
    t.is_disk = t.euler == 1 && t.boundary_loops == 1;
    if (t.is_disk) return t;
    // A vertex of the patch near its centroid tells where it is (the centroid of a tube or a
    // closed piece lies in the air).
    Vec3 c{};
    for (const Vec3& p : patch.positions) c = c + p;
    if (V > 0) c = (1.0 / static_cast<double>(V)) * c;
    Vec3 near = c;
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& p : patch.positions)
        if (norm(p - c) < best) best = norm(p - c), near = p;
    const std::string piece = "piece " + std::to_string(patch.index) + " (" + location(near) + ")";
    const int genus = (2 - t.boundary_loops - t.euler) / 2;
    if (t.boundary_loops == 0)
        t.message = piece + " is closed: add a seam" + (genus > 0 ? " around each of its handles and one more" : "");
    else if (t.boundary_loops == 2 && genus == 0)
        t.message = piece + " is a tube: add a seam from one of its borders to the other";
    else if (t.boundary_loops > 2 && genus == 0)
        t.message = piece + " has " + std::to_string(t.boundary_loops) +
                    " separate borders: add seams joining each border to the next";
    else
        t.message = piece + " has " + std::to_string(genus) + " handle" + (genus > 1 ? "s" : "") +
                    ": add a seam around each handle";
    return t;
}

namespace {

// seam_cut_detail::assemble on the cutter's arrays (merge_slivers assembles trial copies too).
SeamCut assemble_arrays(const Cutter& c, const std::vector<std::vector<std::uint32_t>>& chains,
                        const std::vector<std::uint32_t>& face_id) {
    SeamCut result;
    result.seam_vertices = chains;
    // The cut mesh and its edge labels.
    const std::size_t nf = c.tri.size();
    result.original_face.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) result.original_face[f] = face_id[c.origin[f]];
    {
        MeshArrays cut_arrays{c.pos, c.tri};
        result.mesh = to_mesh(cut_arrays, c.opp);
    }
    const SurfaceMesh& cm = result.mesh.surface();
    result.edge_seam.assign(cm.number_of_edges(), -1);
    for (std::uint32_t f = 0; f < nf; ++f) {
        HalfedgeId h = cm.halfedge(FaceId(f));
        // to_mesh keeps the array layout: the face's first halfedge leaves tri[f][0].
        while (cm.source(h).idx() != c.tri[f][0]) h = cm.next(h);
        for (std::uint32_t k = 0; k < 3; ++k, h = cm.next(h)) result.edge_seam[cm.edge(h).idx()] = c.label[3 * f + k];
    }

    // Patches: faces joined across unlabelled edges; patch vertices: corners joined likewise.
    std::vector<std::uint32_t> uf(3 * nf);
    std::iota(uf.begin(), uf.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (uf[x] != x) x = uf[x] = uf[uf[x]];
        return x;
    };
    auto unite = [&](std::uint32_t x, std::uint32_t y) {
        x = find(x), y = find(y);
        if (x != y) uf[std::max(x, y)] = std::min(x, y);
    };
    result.patch_of_face.assign(nf, kNone);
    std::uint32_t patches = 0;
    std::vector<std::uint32_t> stack;
    for (std::uint32_t f0 = 0; f0 < nf; ++f0) {
        if (result.patch_of_face[f0] != kNone) continue;
        result.patch_of_face[f0] = patches;
        stack = {f0};
        while (!stack.empty()) {
            const std::uint32_t f = stack.back();
            stack.pop_back();
            for (std::uint32_t k = 0; k < 3; ++k) {
                const std::uint32_t h = 3 * f + k;
                if (c.label[h] >= 0) continue;
                const std::uint32_t g = c.opp[h] / 3;
                if (result.patch_of_face[g] == kNone) {
                    result.patch_of_face[g] = patches;
                    stack.push_back(g);
                }
            }
        }
        ++patches;
    }
    for (std::uint32_t h = 0; h < 3 * nf; ++h)
        if (c.label[h] < 0) {
            const std::uint32_t o = c.opp[h];
            unite(h, nxt(o));
            unite(nxt(h), o);
        }
    result.patches.resize(patches);
    {
        std::vector<std::size_t> faces_in(patches, 0);
        for (std::uint32_t f = 0; f < nf; ++f) ++faces_in[result.patch_of_face[f]];
        for (std::uint32_t i = 0; i < patches; ++i) {
            Patch& p = result.patches[i];
            p.triangles.reserve(faces_in[i]);
            p.source_face.reserve(faces_in[i]);
            p.positions.reserve(faces_in[i] / 2 + 64);  // V ≈ F/2 on a surface
            p.source_vertex.reserve(faces_in[i] / 2 + 64);
        }
    }
    std::vector<std::uint32_t> corner_vertex(3 * nf, kNone);  // corner -> patch vertex
    for (std::uint32_t f = 0; f < nf; ++f) {
        Patch& p = result.patches[result.patch_of_face[f]];
        std::array<std::uint32_t, 3> t{};
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t root = find(3 * f + k);
            if (corner_vertex[root] == kNone) {
                corner_vertex[root] = static_cast<std::uint32_t>(p.positions.size());
                p.positions.push_back(c.pos[c.tri[f][k]]);
                p.source_vertex.push_back(c.tri[f][k]);
            }
            t[k] = corner_vertex[3 * f + k] = corner_vertex[root];
        }
        p.triangles.push_back(t);
        p.source_face.push_back(f);
    }
    // Boundary loops: every boundary patch vertex has exactly one outgoing boundary halfedge
    // (its fan of corners ends at one seam edge on each side).
    std::vector<std::vector<std::uint32_t>> boundary_out(patches);
    for (std::uint32_t i = 0; i < patches; ++i)
        boundary_out[i].assign(result.patches[i].positions.size(), kNone);
    for (std::uint32_t h = 0; h < 3 * nf; ++h)
        if (c.label[h] >= 0) boundary_out[result.patch_of_face[h / 3]][corner_vertex[h]] = h;
    for (std::uint32_t i = 0; i < patches; ++i) {
        Patch& p = result.patches[i];
        p.index = static_cast<int>(i);
        std::vector<char> used(p.positions.size(), 0);
        for (std::uint32_t v0 = 0; v0 < p.positions.size(); ++v0) {
            if (boundary_out[i][v0] == kNone || used[v0]) continue;
            std::vector<std::uint32_t> loop;
            std::vector<int> loop_seam;
            std::uint32_t v = v0;
            while (!used[v] && boundary_out[i][v] != kNone) {
                used[v] = 1;
                const std::uint32_t h = boundary_out[i][v];
                loop.push_back(v);
                loop_seam.push_back(c.label[h]);
                v = corner_vertex[nxt(h)];
            }
            p.boundary_loops.push_back(std::move(loop));
            p.boundary_seam.push_back(std::move(loop_seam));
        }
        result.topology.push_back(disk_check(p));
    }
    return result;
}

}  // namespace

// Patches smaller than 1 % of the object's area (or than 100 mm² when that is under a tenth of
// it) are slivers: a seam doubling back or two seams almost meeting cut them off, and nobody
// can sew a piece of a few mm². Each is joined to the neighbour it shares the longest seam with
// (those seam edges are no longer cut), as long as every piece stays a disk.
double patch_area(const Patch& p) {
    double a = 0;
    for (const auto& t : p.triangles) a += 0.5 * norm(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
    return a;
}

std::uint64_t patch_fingerprint(const Patch& p) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](std::uint64_t x) { h = (h ^ x) * 1099511628211ull; };
    for (const Vec3& v : p.positions)
        for (double c : {v.x, v.y, v.z}) {
            std::uint64_t bits;
            std::memcpy(&bits, &c, sizeof bits);
            mix(bits);
        }
    for (const auto& t : p.triangles) mix((std::uint64_t(t[0]) << 42) ^ (std::uint64_t(t[1]) << 21) ^ t[2]);
    return h;
}

namespace {

std::size_t non_disks(const SeamCut& cut) {
    return static_cast<std::size_t>(std::count_if(cut.topology.begin(), cut.topology.end(), [](const DiskCheck& t) { return !t.is_disk; }));
}

}  // namespace

namespace seam_cut_detail {

struct CutMesh::Arrays : Cutter {};

void merge_slivers(CutMesh& cut, SeamCut& result, const std::vector<std::uint32_t>& face_id, std::size_t max_merges) {
    Cutter& c = cut.arrays();
    // Only a cut whose pieces are all disks, the one that gets flattened: the intermediate cuts
    // of suggest_seams, with pieces still to open, keep their structure.
    if (non_disks(result) > 0) return;
    std::vector<Vec3> given_up;  // a point of each sliver that could not be merged
    // Until none is left or max_merges passes: every pass merges a sliver (one patch fewer) or
    // gives one up, so there are at most as many passes as patches. (Eight passes, the limit
    // before session 25, were too few for a merged toy whose limbs' soles, rims and seam ends
    // leave a dozen small pieces: the elephant sewn at its joins.)
    for (std::size_t pass = 0; pass < max_merges; ++pass) {
        std::vector<double> area(result.patches.size());
        double total = 0;
        for (std::size_t i = 0; i < area.size(); ++i) total += area[i] = patch_area(result.patches[i]);
        auto tried = [&](std::size_t i) {
            for (const Vec3& q : given_up)
                for (const Vec3& v : result.patches[i].positions)
                    if (v == q) return true;
            return false;
        };
        std::size_t sliver = area.size();
        for (std::size_t i = 0; i < area.size(); ++i)
            if ((area[i] < 0.01 * total || (area[i] < 100 && area[i] < 0.1 * total)) &&
                (sliver == area.size() || area[i] < area[sliver]) && !tried(i))
                sliver = i;
        if (sliver == area.size()) return;
        // The neighbour across the longest stretch of seam, and the seam of that stretch.
        std::vector<double> shared(area.size(), 0);
        std::map<std::pair<std::size_t, int>, double> by_seam;
        for (std::uint32_t h = 0; h < c.label.size(); ++h)
            if (c.label[h] >= 0 && result.patch_of_face[h / 3] == sliver && result.patch_of_face[c.opp[h] / 3] != sliver) {
                const double l = norm(c.pos[c.dst(h)] - c.pos[c.src(h)]);
                shared[result.patch_of_face[c.opp[h] / 3]] += l;
                by_seam[{result.patch_of_face[c.opp[h] / 3], c.label[h]}] += l;
            }
        const std::size_t into = static_cast<std::size_t>(std::max_element(shared.begin(), shared.end()) - shared.begin());
        if (!(shared[into] > 0)) return;
        int along = -1;
        for (const auto& [k, l] : by_seam)
            if (k.first == into && (along < 0 || l > by_seam[{into, along}])) along = k.second;
        // First its whole border uncut (a loop of seam that only cuts off the sliver goes away
        // with no slit left behind), else only the stretch along that neighbour, else only that
        // stretch's longest seam (a lens between two seams that run side by side for a while,
        // as the ring's front and back strokes did over its rim: uncutting both would leave a
        // hole in the neighbour).
        enum class Uncut { Whole, Neighbour, Seam };
        auto uncut = [&](Uncut what) {
            Cutter trial = c;
            for (std::uint32_t h = 0; h < trial.label.size(); ++h)
                if (trial.label[h] >= 0 && result.patch_of_face[h / 3] == sliver &&
                    (what == Uncut::Whole || (result.patch_of_face[trial.opp[h] / 3] == into &&
                                              (what == Uncut::Neighbour || trial.label[h] == along))))
                    trial.label[h] = trial.label[trial.opp[h]] = -1;
            SeamCut next = assemble_arrays(trial, result.seam_vertices, face_id);
            next.slivers_merged = result.slivers_merged;
            return std::pair<Cutter, SeamCut>{std::move(trial), std::move(next)};
        };
        auto [trial, next] = uncut(Uncut::Whole);
        if (non_disks(next) > 0) std::tie(trial, next) = uncut(Uncut::Neighbour);
        if (non_disks(next) > 0) std::tie(trial, next) = uncut(Uncut::Seam);
        if (non_disks(next) > 0) {
            given_up.push_back(result.patches[sliver].positions.at(0));
            continue;
        }
        c = std::move(trial);
        result = std::move(next);
        ++result.slivers_merged;
    }
}


InputFaces checked_input(const Mesh& mesh, const std::vector<Seam>& seams) {
    const SurfaceMesh& sm = mesh.surface();
    // Input face ids (with garbage) -> array index.
    InputFaces faces;
    faces.index.assign(sm.num_faces(), kNone);
    for (FaceId f : sm.faces()) {
        faces.index[f.idx()] = static_cast<std::uint32_t>(faces.id.size());
        faces.id.push_back(static_cast<std::uint32_t>(f.idx()));
    }
    for (std::size_t s = 0; s < seams.size(); ++s) {
        const Seam& seam = seams[s];
        if (seam.path.empty()) throw InvalidInput(seam_name(seams, s) + " has no path on the surface");
        if (seam.closed && seam.path.size() < 3)
            throw InvalidInput(seam_name(seams, s) + " is closed but has only " + std::to_string(seam.path.size()) +
                               " anchors (a loop needs at least 3)");
        if (!seam.closed && seam.path.size() < 2)
            throw InvalidInput(seam_name(seams, s) + " has a single anchor (an open seam needs at least 2)");
        for (std::size_t i = 0; i < seam.path.size(); ++i) {
            const std::uint32_t f = seam.path[i].face;
            if (f >= faces.index.size() || faces.index[f] == kNone)
                throw InvalidInput(seam_name(seams, s) + ", anchor " + std::to_string(i) + " refers to face " +
                                   std::to_string(f) + ", but the mesh has " + std::to_string(sm.number_of_faces()) +
                                   " faces");
            checked_barycentric(seam.path[i], seams, s, i);
        }
    }
    return faces;
}

CutMesh::CutMesh(const Mesh& mesh) : arrays_(std::make_unique<Arrays>()) {
    Cutter& c = *arrays_;
    MeshArrays arrays = to_arrays(mesh);
    c.opp = opposite_halfedges(arrays);  // throws TopologyError naming an open edge
    c.pos = std::move(arrays.pos);
    c.tri = std::move(arrays.tri);
    const std::size_t nf0 = c.tri.size();
    // Room for the seams' new faces, so the arrays rarely move while they grow.
    const std::size_t room = nf0 + nf0 / 16 + 1024;
    c.tri.reserve(room);
    c.opp.reserve(3 * room);
    c.label.reserve(3 * room);
    c.origin.reserve(room);
    c.next_piece.reserve(room);
    c.pos.reserve(c.pos.size() + room / 2);
    c.out.reserve(c.pos.capacity());
    c.pinned.reserve(c.pos.capacity());
    c.label.assign(3 * nf0, -1);
    c.out.assign(c.pos.size(), kNone);
    c.pinned.assign(c.pos.size(), 0);
    for (std::uint32_t h = 0; h < 3 * nf0; ++h) c.out[c.src(h)] = h;
    c.origin.resize(nf0);
    std::iota(c.origin.begin(), c.origin.end(), 0u);
    c.next_piece.assign(nf0, kNone);
    double edge_sum = 0;
    for (std::uint32_t h = 0; h < 3 * nf0; ++h) edge_sum += norm(c.pos[c.dst(h)] - c.pos[c.src(h)]);
    const double mean_edge = nf0 > 0 ? edge_sum / static_cast<double>(3 * nf0) : 1.0;
    c.edge = mean_edge;
    c.snap = 1e-4 * mean_edge;
    c.plane_tol = 1e-10 * mean_edge;
}

CutMesh::~CutMesh() = default;
CutMesh::CutMesh(const CutMesh& other) : arrays_(std::make_unique<Arrays>(*other.arrays_)) {}
CutMesh& CutMesh::operator=(const CutMesh& other) {
    *arrays_ = *other.arrays_;
    return *this;
}
std::size_t CutMesh::num_vertices() const { return arrays_->pos.size(); }
std::size_t CutMesh::num_faces() const { return arrays_->tri.size(); }
Vec3 CutMesh::position(std::uint32_t v) const { return arrays_->pos.at(v); }
double CutMesh::mean_edge() const { return arrays_->edge; }
int CutMesh::edge_label(std::uint32_t a, std::uint32_t b) const {
    const Cutter& c = *arrays_;
    for (std::uint32_t h = 0; h < c.label.size(); ++h)
        if (c.src(h) == a && c.dst(h) == b) return c.label[h];
    return -2;
}

std::vector<std::vector<std::uint32_t>> anchor_vertices(CutMesh& cut, const std::vector<Seam>& seams,
                                                        const InputFaces& faces) {
    Cutter& c = cut.arrays();
    // Anchor positions from the input faces, before any face is split.
    std::vector<std::vector<Vec3>> anchor_point(seams.size());
    for (std::size_t s = 0; s < seams.size(); ++s)
        for (std::size_t i = 0; i < seams[s].path.size(); ++i) {
            const SurfaceAnchor& a = seams[s].path[i];
            // Mesh::corners order is (t1, t2, t0) of the array triangle.
            const Vec3 w = checked_barycentric(a, seams, s, i);
            const auto& t = c.tri[faces.index[a.face]];
            anchor_point[s].push_back(w.z * c.pos[t[0]] + w.x * c.pos[t[1]] + w.y * c.pos[t[2]]);
        }
    // Every anchor becomes a vertex first, so that the walks below run between vertices.
    std::vector<std::vector<std::uint32_t>> anchor_vertex(seams.size());
    for (std::size_t s = 0; s < seams.size(); ++s)
        for (std::size_t i = 0; i < seams[s].path.size(); ++i) {
            const std::uint32_t v = c.insert_point(faces.index[seams[s].path[i].face], anchor_point[s][i]);
            c.pinned[v] = 1;
            anchor_vertex[s].push_back(v);
        }
    return anchor_vertex;
}

std::vector<std::vector<std::uint32_t>> trace_seams(CutMesh& cut, const std::vector<Seam>& seams,
                                                    const std::vector<std::vector<std::uint32_t>>& anchor_vertex) {
    Cutter& c = cut.arrays();
    std::vector<std::vector<std::uint32_t>> chains(seams.size());
    for (std::size_t s = 0; s < seams.size(); ++s) {
        const Seam& seam = seams[s];
        const std::size_t n = seam.path.size();
        std::vector<std::uint32_t>& chain = chains[s];
        chain.push_back(anchor_vertex[s][0]);
        const std::size_t segments = seam.closed ? n : n - 1;
        for (std::size_t i = 0; i < segments; ++i) {
            const std::size_t j = (i + 1) % n;
            const std::uint32_t va = anchor_vertex[s][i], vb = anchor_vertex[s][j];
            if (va == vb) continue;
            const Vec3 pa = c.pos[va], pb = c.pos[vb];
            Vec3 mean = normalized(seam.path[i].normal) + normalized(seam.path[j].normal);
            const Vec3 plane = cross(pb - pa, mean);
            const std::string where = seam_name(seams, s) + " between anchors " + std::to_string(i) + " and " +
                                      std::to_string(j) + " (" + location(pa) + ")";
            if (!(norm(plane) > 1e-9 * norm(pb - pa) * norm(mean)))
                throw InvalidInput(where + ": the two anchors lie along the surface normal (or have no normals)");
            const Vec3 unit = normalized(plane);
            // Starting the wrong way round the plane's curve is caught by the length limit; then
            // the other direction is tried.
            if (!c.walk(va, vb, unit, static_cast<int>(s), false, chain) && !c.walk(va, vb, unit, static_cast<int>(s), true, chain) &&
                !c.edge_path(va, vb, static_cast<int>(s), chain))
                throw TopologyError(where + ": the seam cannot be followed on the surface from one anchor to the "
                                            "next (are they on different parts, or too far apart?)");
        }
        if (seam.closed && chain.size() > 1 && chain.back() == chain.front()) chain.pop_back();
    }
    return chains;
}

void tidy_seams(CutMesh& cut, const std::vector<Seam>& seams, std::vector<std::vector<std::uint32_t>>& chains) {
    Cutter& c = cut.arrays();
    // No edge much shorter than the mesh's own (see weld_short_edges), no caps, no cone tip
    // beside a seam.
    std::vector<char> closed(seams.size());
    for (std::size_t s = 0; s < seams.size(); ++s) closed[s] = seams[s].closed;
    c.weld_short_edges(kWeldFraction * c.edge, chains, closed);
    c.relax_short_edges(kWeldFraction * c.edge);
    c.flip_caps(kCapDegrees);
    c.route_through_tips(chains, closed);
}

SeamCut assemble(const CutMesh& cut, const std::vector<std::vector<std::uint32_t>>& chains,
                 const std::vector<std::uint32_t>& face_id) {
    return assemble_arrays(cut.arrays(), chains, face_id);
}

}  // namespace seam_cut_detail

SeamCut cut_along_seams(const Mesh& mesh, const std::vector<Seam>& seams, std::size_t max_sliver_merges) {
    using namespace seam_cut_detail;
    const InputFaces faces = checked_input(mesh, seams);
    CutMesh cut(mesh);
    const auto anchors = anchor_vertices(cut, seams, faces);
    std::vector<std::vector<std::uint32_t>> chains = trace_seams(cut, seams, anchors);
    tidy_seams(cut, seams, chains);
    SeamCut result = assemble(cut, chains, faces.id);
    merge_slivers(cut, result, faces.id, max_sliver_merges);
    return result;
}

}  // namespace easytoy
