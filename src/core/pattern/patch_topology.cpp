// src/core/pattern/patch_topology.cpp — see patch_topology.h.
#include "core/pattern/patch_topology.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/util/errors.h"

namespace easytoy {

namespace {

std::string at(Vec3 p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.1f, %.1f, %.1f) mm", p.x, p.y, p.z);
    return buf;
}

std::string patch_name(const Patch& p) { return "patch " + std::to_string(p.index); }

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

}  // namespace

PatchTopology disk_topology(const Patch& p, const std::string& op) {
    const std::size_t n = p.positions.size();
    if (p.triangles.empty()) throw InvalidInput(op + ": " + patch_name(p) + " has no triangles");
    std::vector<char> used(n, 0);
    std::vector<std::uint64_t> half;
    half.reserve(p.triangles.size() * 3);
    for (std::size_t f = 0; f < p.triangles.size(); ++f) {
        const auto& t = p.triangles[f];
        for (int k = 0; k < 3; ++k) {
            if (t[k] >= n)
                throw InvalidInput("flatten: triangle " + std::to_string(f) + " of " + patch_name(p) +
                                   " refers to vertex " + std::to_string(t[k]) + " of " + std::to_string(n));
            used[t[k]] = 1;
        }
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
            throw InvalidInput("flatten: triangle " + std::to_string(f) + " of " + patch_name(p) +
                               " repeats a vertex");
        for (int k = 0; k < 3; ++k) half.push_back(key(t[k], t[(k + 1) % 3]));
    }
    for (std::size_t v = 0; v < n; ++v)
        if (!used[v])
            throw InvalidInput("flatten: vertex " + std::to_string(v) + " of " + patch_name(p) + " is in no triangle");
    std::sort(half.begin(), half.end());
    for (std::size_t i = 1; i < half.size(); ++i)
        if (half[i] == half[i - 1])
            throw TopologyError(op + ": " + patch_name(p) + " is non-manifold or inconsistently oriented at " +
                                at(p.positions[half[i] >> 32]));
    auto has = [&](std::uint32_t a, std::uint32_t b) { return std::binary_search(half.begin(), half.end(), key(a, b)); };
    PatchTopology topo;
    topo.on_boundary.assign(n, 0);
    std::vector<std::int64_t> next(n, -1);
    for (std::uint64_t h : half) {
        const auto a = static_cast<std::uint32_t>(h >> 32), b = static_cast<std::uint32_t>(h & 0xffffffffu);
        if (a < b || !has(b, a)) topo.edges.push_back({std::min(a, b), std::max(a, b)});
        if (has(b, a)) continue;
        if (next[a] >= 0)
            throw TopologyError(op + ": " + patch_name(p) + " touches itself at the vertex " + at(p.positions[a]) +
                                " (two boundary loops meet there): it needs a cut through that point");
        next[a] = b;
        topo.on_boundary[a] = 1;
    }
    std::sort(topo.edges.begin(), topo.edges.end());
    std::vector<char> seen(n, 0);
    for (std::uint32_t v = 0; v < n; ++v) {
        if (next[v] < 0 || seen[v]) continue;
        std::vector<std::uint32_t> loop;
        for (std::uint32_t w = v; !seen[w]; w = static_cast<std::uint32_t>(next[w])) {
            seen[w] = 1;
            loop.push_back(w);
        }
        topo.loops.push_back(std::move(loop));
    }
    const long long chi = static_cast<long long>(n) - static_cast<long long>(topo.edges.size()) +
                          static_cast<long long>(p.triangles.size());
    if (topo.loops.empty())
        throw TopologyError(op + ": " + patch_name(p) + " is closed (no boundary): it needs a seam to open it, " +
                            "e.g. a cut through " + at(p.positions[p.triangles[0][0]]));
    if (topo.loops.size() > 1) {
        // The closest points of the first loop and any other: where a joining seam is shortest.
        double best = std::numeric_limits<double>::infinity();
        std::uint32_t ba = 0, bb = 0;
        const std::size_t step0 = std::max<std::size_t>(1, topo.loops[0].size() / 400);
        for (std::size_t l = 1; l < topo.loops.size(); ++l) {
            const std::size_t step = std::max<std::size_t>(1, topo.loops[l].size() / 400);
            for (std::size_t i = 0; i < topo.loops[0].size(); i += step0)
                for (std::size_t j = 0; j < topo.loops[l].size(); j += step) {
                    const double d = norm(p.positions[topo.loops[0][i]] - p.positions[topo.loops[l][j]]);
                    if (d < best) best = d, ba = topo.loops[0][i], bb = topo.loops[l][j];
                }
        }
        throw TopologyError(op + ": " + patch_name(p) + " has " + std::to_string(topo.loops.size()) +
                            " boundary loops, not one: it needs a seam joining them, e.g. from " + at(p.positions[ba]) +
                            " to " + at(p.positions[bb]));
    }
    if (chi != 1)
        throw TopologyError(op + ": " + patch_name(p) + " has " + std::to_string((1 - chi) / 2) +
                            " handle(s) (Euler characteristic " + std::to_string(chi) +
                            "): it needs a seam around each handle, from its boundary at " +
                            at(p.positions[topo.loops[0][0]]));
    return topo;
}

}  // namespace easytoy
