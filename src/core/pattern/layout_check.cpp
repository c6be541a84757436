// src/core/pattern/layout_check.cpp — see layout_check.h.
#include "core/pattern/layout_check.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "core/util/errors.h"

namespace easytoy {

namespace {

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

}  // namespace

LayoutCheck check_layout(const Patch& patch, const std::vector<Vec2>& uv) {
    if (uv.size() != patch.positions.size())
        throw InvalidInput("check_layout: " + std::to_string(uv.size()) + " points for " +
                           std::to_string(patch.positions.size()) + " vertices of patch " +
                           std::to_string(patch.index));
    LayoutCheck out;
    std::vector<std::uint64_t> half;
    for (const auto& t : patch.triangles) {
        if (!(cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]) > 0)) ++out.flipped_triangles;
        for (int k = 0; k < 3; ++k) half.push_back(key(t[k], t[(k + 1) % 3]));
    }
    std::sort(half.begin(), half.end());
    std::vector<std::array<std::uint32_t, 2>> seg;
    for (std::uint64_t h : half) {
        const auto a = static_cast<std::uint32_t>(h >> 32), b = static_cast<std::uint32_t>(h & 0xffffffffu);
        if (!std::binary_search(half.begin(), half.end(), key(b, a))) seg.push_back({a, b});
    }
    // Sweep along x: only segments whose x ranges overlap are tested.
    auto lo = [&](const auto& s) { return std::min(uv[s[0]].x, uv[s[1]].x); };
    std::sort(seg.begin(), seg.end(), [&](const auto& s, const auto& t) { return lo(s) < lo(t); });
    auto orient = [&](Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); };
    for (std::size_t i = 0; i < seg.size(); ++i) {
        const auto [a, b] = seg[i];
        const double hi = std::max(uv[a].x, uv[b].x);
        for (std::size_t j = i + 1; j < seg.size() && lo(seg[j]) <= hi; ++j) {
            const auto [c, d] = seg[j];
            if (a == c || a == d || b == c || b == d) continue;
            const double o1 = orient(uv[a], uv[b], uv[c]), o2 = orient(uv[a], uv[b], uv[d]);
            const double o3 = orient(uv[c], uv[d], uv[a]), o4 = orient(uv[c], uv[d], uv[b]);
            if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && out.boundary_crossings++ == 0) {
                const auto& x = patch.positions;
                out.first_crossing = 0.25 * (x[a] + x[b] + x[c] + x[d]);
                out.first_crossing_sides[0] = 0.5 * (x[a] + x[b]);
                out.first_crossing_sides[1] = 0.5 * (x[c] + x[d]);
            }
        }
    }
    return out;
}

int crossing_pieces(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats) {
    int n = 0;
    for (std::size_t i = 0; i < patches.size() && i < flats.size(); ++i)
        n += check_layout(patches[i], flats[i].uv).boundary_crossings > 0;
    return n;
}

}  // namespace easytoy
