// src/core/pattern/plane_section.cpp — see plane_section.h.
#include "core/pattern/plane_section.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace easytoy {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

// One crossed edge: where the plane meets it, the (at most two) triangles joining it to the next
// crossings, and the vertex it was moved onto (kNone if none).
struct Crossing {
    Vec3 point;
    std::uint32_t vertex = kNone;
    std::array<std::uint32_t, 2> next{kNone, kNone};      // neighbouring crossings
    std::array<std::uint32_t, 2> triangle{kNone, kNone};  // the triangle shared with next[i]
    int loop = -1, seam = -1;                              // a boundary edge: its loop and seam
    int degree = 0;
};

}  // namespace

std::vector<SectionCurve> plane_section(const Patch& patch, Vec3 origin, Vec3 normal) {
    std::vector<SectionCurve> curves;
    const Vec3 n = normalized(normal);
    if (norm(n) == 0 || patch.triangles.empty()) return curves;
    const std::size_t nv = patch.positions.size();
    std::vector<double> d(nv);
    for (std::size_t v = 0; v < nv; ++v) d[v] = dot(patch.positions[v] - origin, n);
    std::vector<char> boundary(nv, 0);
    std::unordered_map<std::uint64_t, std::pair<int, int>> boundary_edge;  // -> loop, seam
    for (std::size_t l = 0; l < patch.boundary_loops.size(); ++l) {
        const auto& loop = patch.boundary_loops[l];
        for (std::size_t k = 0; k < loop.size(); ++k) {
            boundary[loop[k]] = 1;
            const int seam = l < patch.boundary_seam.size() && k < patch.boundary_seam[l].size()
                                 ? patch.boundary_seam[l][k]
                                 : -1;
            boundary_edge[edge_key(loop[k], loop[(k + 1) % loop.size()])] = {static_cast<int>(l), seam};
        }
    }
    std::vector<Crossing> cross;
    std::unordered_map<std::uint64_t, std::uint32_t> crossing_of;
    auto crossing = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = edge_key(a, b);
        if (auto it = crossing_of.find(key); it != crossing_of.end()) return it->second;
        if (a > b) std::swap(a, b);  // the same point from both triangles
        Crossing c;
        const double t = d[a] / (d[a] - d[b]);
        c.point = patch.positions[a] + t * (patch.positions[b] - patch.positions[a]);
        if (auto it = boundary_edge.find(key); it != boundary_edge.end()) {
            c.loop = it->second.first;
            c.seam = it->second.second;
        } else if (t < 0.02 && !boundary[a]) {
            c.vertex = a, c.point = patch.positions[a];
        } else if (t > 0.98 && !boundary[b]) {
            c.vertex = b, c.point = patch.positions[b];
        }
        cross.push_back(c);
        const auto id = static_cast<std::uint32_t>(cross.size() - 1);
        crossing_of.emplace(key, id);
        return id;
    };
    for (std::uint32_t f = 0; f < patch.triangles.size(); ++f) {
        const auto& t = patch.triangles[f];
        std::uint32_t ends[2];
        int m = 0;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if ((d[a] >= 0) != (d[b] >= 0) && m < 2) ends[m++] = crossing(a, b);
        }
        if (m != 2) continue;
        for (int k = 0; k < 2; ++k) {
            Crossing& c = cross[ends[k]];
            if (c.degree < 2) {
                c.next[c.degree] = ends[1 - k];
                c.triangle[c.degree] = f;
                ++c.degree;
            }
        }
    }
    // Chains: arcs from the crossings with one neighbour, then the loops that are left.
    std::vector<char> used(cross.size(), 0);
    auto trace = [&](std::uint32_t start) {
        SectionCurve curve;
        std::uint32_t prev = kNone, at = start;
        std::vector<std::uint32_t> chain;
        while (at != kNone && !used[at]) {
            used[at] = 1;
            chain.push_back(at);
            const Crossing& c = cross[at];
            std::uint32_t next = kNone;
            for (int k = 0; k < c.degree; ++k)
                if (c.next[k] != prev && !used[c.next[k]]) next = c.next[k];
            prev = at;
            at = next;
        }
        const Crossing& first = cross[chain.front()];
        const Crossing& last = cross[chain.back()];
        curve.closed = first.degree == 2 && last.degree == 2;
        for (std::size_t i = 0; i < chain.size(); ++i) {
            const Crossing& c = cross[chain[i]];
            // The triangle towards the next crossing (the last one: towards the previous).
            const std::uint32_t towards = i + 1 < chain.size() ? chain[i + 1] : (i > 0 ? chain[i - 1] : kNone);
            std::uint32_t tri = c.triangle[0];
            for (int k = 0; k < c.degree; ++k)
                if (c.next[k] == towards) tri = c.triangle[k];
            const bool same = !curve.points.empty() &&
                              ((c.vertex != kNone && c.vertex == cross[chain[i - 1]].vertex) ||
                               norm(curve.points.back().position - c.point) < 1e-12);
            if (!same) curve.points.push_back({c.point, tri});
        }
        if (curve.closed && curve.points.size() > 1 && norm(curve.points.front().position - curve.points.back().position) < 1e-12)
            curve.points.pop_back();
        if (!curve.closed) {
            curve.end_loop = {first.loop, last.loop};
            curve.end_seam = {first.seam, last.seam};
        }
        for (std::size_t i = 0; i + 1 < curve.points.size(); ++i)
            curve.length += norm(curve.points[i + 1].position - curve.points[i].position);
        if (curve.closed && curve.points.size() > 2) curve.length += norm(curve.points.front().position - curve.points.back().position);
        return curve;
    };
    for (std::uint32_t i = 0; i < cross.size(); ++i)
        if (!used[i] && cross[i].degree == 1) curves.push_back(trace(i));
    for (std::uint32_t i = 0; i < cross.size(); ++i)
        if (!used[i] && cross[i].degree == 2) curves.push_back(trace(i));
    return curves;
}

}  // namespace easytoy
