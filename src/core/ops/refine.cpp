#include "core/ops/refine.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/util/errors.h"

namespace easytoy {

namespace {
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Opposite halfedges of the global 1:4 split, derived from the old ones: the halves of an old
// halfedge pair with the halves of its opposite, and the middle face pairs with the three
// corner faces (face order and corner order as written in refine()).
std::vector<std::uint32_t> split_opposites(const std::vector<std::uint32_t>& opp) {
    const std::uint32_t nf = static_cast<std::uint32_t>(opp.size() / 3);
    std::vector<std::uint32_t> out(12 * static_cast<std::size_t>(nf));
    auto first = [](std::uint32_t h) {  // a→m of old halfedge h (= 3f + k)
        const std::uint32_t f = h / 3, k = h % 3;
        return k == 0 ? 12 * f + 0 : (k == 1 ? 12 * f + 4 : 12 * f + 8);
    };
    auto second = [](std::uint32_t h) {  // m→b
        const std::uint32_t f = h / 3, k = h % 3;
        return k == 0 ? 12 * f + 3 : (k == 1 ? 12 * f + 7 : 12 * f + 2);
    };
    for (std::uint32_t h = 0; h < opp.size(); ++h) {
        out[first(h)] = second(opp[h]);
        out[second(h)] = first(opp[h]);
    }
    for (std::uint32_t f = 0; f < nf; ++f) {
        const std::uint32_t A = 12 * f, B = A + 3, C = A + 6, D = A + 9;
        out[A + 1] = D + 2, out[D + 2] = A + 1;
        out[B + 2] = D + 0, out[D + 0] = B + 2;
        out[C + 0] = D + 1, out[D + 1] = C + 0;
    }
    return out;
}

}  // namespace

double loop_beta(int n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2 * std::numbers::pi / n);
    return (5.0 / 8.0 - c * c) / n;
}

Vec3 loop_limit_position(Vec3 p, const std::vector<Vec3>& neighbours) {
    const int n = static_cast<int>(neighbours.size());
    const double chi = 1.0 / (3.0 / (8.0 * loop_beta(n)) + n);
    Vec3 sum{};
    for (const Vec3& q : neighbours) sum = sum + q;
    return (1 - n * chi) * p + chi * sum;
}

void refine(Mesh& mesh, const Region& region, const RefineOptions& o) {
    const MeshArrays m = to_arrays(mesh);
    const std::vector<std::uint32_t> opp = opposite_halfedges(m);
    const std::size_t nf = m.tri.size(), nv = m.pos.size(), nh = 3 * nf;
    const bool global = region.empty();

    // Red faces (1:4), with the red–green closure: a face with two or more split edges turns red.
    std::vector<char> red = face_mask(nf, region.faces);
    if (!global) {
        std::vector<std::uint32_t> work(region.faces.begin(), region.faces.end());
        while (!work.empty()) {
            const std::uint32_t f = work.back();
            work.pop_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t g = opp[3 * f + k] / 3;
                if (red[g]) continue;
                int split = 0;
                for (int j = 0; j < 3; ++j) split += red[opp[3 * g + j] / 3] ? 1 : 0;
                if (split >= 2) {
                    red[g] = 1;
                    work.push_back(g);
                }
            }
        }
    }
    if (o.progress && !o.progress(0.1)) throw OperationCancelled();

    // One new vertex per split edge (an edge of a red face), numbered after the old vertices.
    std::vector<std::uint32_t> mid(nh, kNone);
    std::uint32_t next_vertex = static_cast<std::uint32_t>(nv);
    for (std::uint32_t h = 0; h < nh; ++h) {
        if (mid[h] != kNone || !(red[h / 3] || red[opp[h] / 3])) continue;
        mid[h] = mid[opp[h]] = next_vertex++;
    }
    MeshArrays out;
    out.pos.resize(next_vertex);
    std::copy(m.pos.begin(), m.pos.end(), out.pos.begin());
    auto third = [&](std::uint32_t h) { return m.tri[h / 3][(h % 3 + 2) % 3]; };
    auto from = [&](std::uint32_t h) { return m.tri[h / 3][h % 3]; };
    for (std::uint32_t h = 0; h < nh; ++h) {
        if (mid[h] == kNone || opp[h] < h) continue;
        const Vec3 a = m.pos[from(h)], b = m.pos[from(opp[h])];
        if (o.loop_positions && red[h / 3] && red[opp[h] / 3])
            out.pos[mid[h]] = 0.375 * (a + b) + 0.125 * (m.pos[third(h)] + m.pos[third(opp[h])]);
        else
            out.pos[mid[h]] = 0.5 * (a + b);
    }
    if (o.loop_positions) {
        // Old vertices whose faces are all red move by Loop's rule (from the old positions).
        const VertexAdjacency adj = vertex_adjacency(m);
        std::vector<char> all_red(nv, 1);
        for (std::size_t f = 0; f < nf; ++f)
            if (!red[f])
                for (std::uint32_t v : m.tri[f]) all_red[v] = 0;
        for (std::uint32_t v = 0; v < nv; ++v) {
            if (!all_red[v]) continue;
            const std::uint32_t b = adj.offset[v], e = adj.offset[v + 1];
            const int n = static_cast<int>(e - b);
            Vec3 sum{};
            for (std::uint32_t k = b; k < e; ++k) sum = sum + m.pos[adj.neighbour[k]];
            const double beta = loop_beta(n);
            out.pos[v] = (1 - n * beta) * m.pos[v] + beta * sum;
        }
    }
    if (o.progress && !o.progress(0.4)) throw OperationCancelled();

    out.tri.reserve(global ? 4 * nf : nf + 3 * region.faces.size() + 64);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const auto& t = m.tri[f];
        const std::uint32_t h = 3 * f;
        if (red[f]) {
            const std::uint32_t m0 = mid[h], m1 = mid[h + 1], m2 = mid[h + 2];  // edges t0t1, t1t2, t2t0
            out.tri.push_back({t[0], m0, m2});
            out.tri.push_back({m0, t[1], m1});
            out.tri.push_back({m2, m1, t[2]});
            out.tri.push_back({m0, m1, m2});
            continue;
        }
        std::uint32_t split = kNone;
        for (std::uint32_t k = 0; k < 3; ++k)
            if (mid[h + k] != kNone) split = h + k;
        if (split == kNone) {
            out.tri.push_back(t);
            continue;
        }
        // 1:2: the split edge a→b with midpoint c' and the opposite corner c.
        const std::uint32_t a = from(split), b = from(next_halfedge(split)), c = from(prev_halfedge(split)), mm = mid[split];
        out.tri.push_back({a, mm, c});
        out.tri.push_back({mm, b, c});
    }
    if (o.progress && !o.progress(0.6)) throw OperationCancelled();
    Mesh result = global ? to_mesh(out, split_opposites(opp)) : to_mesh(out);
    if (o.progress && !o.progress(1.0)) throw OperationCancelled();
    mesh = std::move(result);
}

}  // namespace easytoy
