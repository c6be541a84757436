// src/core/pattern/squashed_parts.cpp — see squashed_parts.h.
#include "core/pattern/squashed_parts.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "core/util/errors.h"

namespace easytoy {

std::vector<SquashedPart> squashed_parts(const Patch& p, const std::vector<Vec2>& uv, double share) {
    if (uv.size() != p.positions.size())
        throw InvalidInput("squashed_parts: " + std::to_string(uv.size()) + " flat points for " +
                           std::to_string(p.positions.size()) + " vertices");
    if (!(share > 0 && share <= 1)) throw InvalidInput("squashed_parts: share must be in (0, 1]");
    const std::size_t nt = p.triangles.size();
    std::vector<double> area(nt);
    std::vector<char> squashed(nt, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = p.triangles[t];
        area[t] = 0.5 * norm(cross(p.positions[tri[1]] - p.positions[tri[0]], p.positions[tri[2]] - p.positions[tri[0]]));
        const double flat = 0.5 * cross(uv[tri[1]] - uv[tri[0]], uv[tri[2]] - uv[tri[0]]);
        squashed[t] = flat < share * area[t];
    }
    auto edge_key = [](std::uint32_t a, std::uint32_t b) {
        return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    };
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> by_edge;
    for (std::uint32_t t = 0; t < nt; ++t)
        if (squashed[t])
            for (int k = 0; k < 3; ++k) by_edge[edge_key(p.triangles[t][k], p.triangles[t][(k + 1) % 3])].push_back(t);
    std::vector<SquashedPart> parts;
    std::vector<char> seen(nt, 0);
    for (std::uint32_t t0 = 0; t0 < nt; ++t0) {
        if (!squashed[t0] || seen[t0]) continue;
        SquashedPart part;
        std::vector<std::uint32_t> stack{t0};
        seen[t0] = 1;
        while (!stack.empty()) {
            const std::uint32_t t = stack.back();
            stack.pop_back();
            part.triangles.push_back(t);
            part.area_mm2 += area[t];
            for (int k = 0; k < 3; ++k)
                for (std::uint32_t g : by_edge[edge_key(p.triangles[t][k], p.triangles[t][(k + 1) % 3])])
                    if (!seen[g]) seen[g] = 1, stack.push_back(g);
        }
        std::sort(part.triangles.begin(), part.triangles.end());
        parts.push_back(std::move(part));
    }
    std::stable_sort(parts.begin(), parts.end(),
                     [](const SquashedPart& a, const SquashedPart& b) { return a.area_mm2 > b.area_mm2; });
    return parts;
}

}  // namespace easytoy
