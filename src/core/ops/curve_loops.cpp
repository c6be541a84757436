#include "core/ops/curve_loops.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace easytoy {

std::vector<std::vector<std::uint32_t>> curve_loops(const SurfaceMesh& sm, const SurfaceMesh::Property_map<EdgeId, bool>& marked) {
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> next;
    for (EdgeId e : sm.edges()) {
        if (!marked[e]) continue;
        const std::uint32_t v0 = sm.vertex(e, 0).idx(), v1 = sm.vertex(e, 1).idx();
        next[v0].push_back(v1);
        next[v1].push_back(v0);
    }
    std::vector<std::uint32_t> starts;
    for (const auto& [v, n] : next) starts.push_back(v);
    std::sort(starts.begin(), starts.end());
    std::unordered_set<std::uint32_t> done;
    std::vector<std::vector<std::uint32_t>> loops;
    for (std::uint32_t start : starts) {
        if (done.count(start)) continue;
        std::vector<std::uint32_t> loop{start};
        done.insert(start);
        bool ok = next.at(start).size() == 2;
        std::uint32_t prev = start, at = ok ? next.at(start)[0] : start;
        while (ok && at != start) {
            const std::vector<std::uint32_t>& n = next.at(at);
            if (n.size() != 2 || done.count(at)) {
                ok = false;
                break;
            }
            loop.push_back(at);
            done.insert(at);
            const std::uint32_t to = n[0] == prev ? n[1] : n[0];
            prev = at;
            at = to;
        }
        if (ok && loop.size() >= 3) loops.push_back(std::move(loop));
    }
    canonical_loops(loops);
    return loops;
}

void canonical_loops(std::vector<std::vector<std::uint32_t>>& loops) {
    for (std::vector<std::uint32_t>& loop : loops) {
        std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
        if (loop.back() < loop[1]) std::reverse(loop.begin() + 1, loop.end());
    }
    std::sort(loops.begin(), loops.end());
}

}  // namespace easytoy
