// src/core/pattern/sewing_pairs.cpp — see sewing_pairs.h for the contract.
#include "core/pattern/sewing_pairs.h"

#include <cmath>
#include <map>
#include <string>

#include "core/util/errors.h"

namespace easytoy {

double SewingPair::difference_pct() const {
    const double mean = 0.5 * (flat_a_mm + flat_b_mm);
    return mean > 0 ? 100.0 * std::abs(flat_a_mm - flat_b_mm) / mean : 0.0;
}

namespace {

struct EdgeRef {
    int patch = 0, loop = 0, index = 0;
};
using SourceEdge = std::pair<std::uint32_t, std::uint32_t>;

struct Boundary {
    const std::vector<Patch>& patches;
    const std::vector<FlatPatch>& flats;
    std::map<SourceEdge, EdgeRef> by_source;  // directed source edge -> the boundary edge

    const std::vector<std::uint32_t>& loop(const EdgeRef& e) const {
        return patches[static_cast<std::size_t>(e.patch)].boundary_loops[static_cast<std::size_t>(e.loop)];
    }
    std::pair<std::uint32_t, std::uint32_t> ends(const EdgeRef& e) const {
        const auto& l = loop(e);
        return {l[static_cast<std::size_t>(e.index)], l[(static_cast<std::size_t>(e.index) + 1) % l.size()]};
    }
    SourceEdge source(const EdgeRef& e) const {
        const auto [a, b] = ends(e);
        const auto& sv = patches[static_cast<std::size_t>(e.patch)].source_vertex;
        return {sv[a], sv[b]};
    }
    int seam(const EdgeRef& e) const {
        return patches[static_cast<std::size_t>(e.patch)].boundary_seam[static_cast<std::size_t>(e.loop)][static_cast<std::size_t>(e.index)];
    }
    double flat(const EdgeRef& e) const {
        const auto [a, b] = ends(e);
        const auto& uv = flats[static_cast<std::size_t>(e.patch)].uv;
        return norm(uv[b] - uv[a]);
    }
    double space(const EdgeRef& e) const {
        const auto [a, b] = ends(e);
        const auto& p = patches[static_cast<std::size_t>(e.patch)].positions;
        return norm(p[b] - p[a]);
    }
    //! The edge sewn to `e` (v→u for u→v), or nullptr on an open border.
    const EdgeRef* other_side(const EdgeRef& e) const {
        const auto [u, v] = source(e);
        auto it = by_source.find({v, u});
        return it == by_source.end() ? nullptr : &it->second;
    }
};

// Phase 1: every seam edge of every boundary loop, by its directed source edge.
void index_edges(Boundary& b) {
    for (std::size_t p = 0; p < b.patches.size(); ++p) {
        const Patch& patch = b.patches[p];
        if (b.flats[p].uv.size() != patch.positions.size())
            throw InvalidInput("sewing pairs: flat patch " + std::to_string(p) + " has " + std::to_string(b.flats[p].uv.size()) +
                               " points for " + std::to_string(patch.positions.size()) + " vertices");
        for (std::size_t l = 0; l < patch.boundary_loops.size(); ++l)
            for (std::size_t i = 0; i < patch.boundary_loops[l].size(); ++i) {
                const EdgeRef e{static_cast<int>(p), static_cast<int>(l), static_cast<int>(i)};
                if (b.seam(e) >= 0) b.by_source[b.source(e)] = e;
            }
    }
}

// Phase 2: walk each loop; a stretch ends where the seam or the piece on the other side changes.
std::vector<SewingPair> stretches(const Boundary& b) {
    std::vector<SewingPair> out;
    std::map<SourceEdge, bool> used;  // undirected, as (min, max)
    auto key = [](SourceEdge s) { return s.first < s.second ? s : SourceEdge{s.second, s.first}; };
    for (std::size_t p = 0; p < b.patches.size(); ++p) {
        const Patch& patch = b.patches[p];
        for (std::size_t l = 0; l < patch.boundary_loops.size(); ++l) {
            const int n = static_cast<int>(patch.boundary_loops[l].size());
            auto at = [&](int i) { return EdgeRef{static_cast<int>(p), static_cast<int>(l), ((i % n) + n) % n}; };
            auto label = [&](int i) {  // (seam, patch across), or (-1, -1)
                const EdgeRef e = at(i);
                const EdgeRef* o = b.other_side(e);
                return std::pair<int, int>{b.seam(e), o ? o->patch : -1};
            };
            // Start where the label changes, so that no stretch is split at index 0.
            int start = 0;
            for (int i = 0; i < n; ++i)
                if (label(i) != label(i - 1)) {
                    start = i;
                    break;
                }
            for (int k = 0; k < n;) {
                const auto lab = label(start + k);
                int len = 1;
                while (k + len < n && label(start + k + len) == lab) ++len;
                if (lab.first >= 0 && lab.second >= 0) {
                    SewingPair pair{lab.first, static_cast<int>(p), lab.second, 0, 0, 0};
                    bool fresh = false;
                    for (int j = 0; j < len; ++j) {
                        const EdgeRef e = at(start + k + j);
                        auto& seen = used[key(b.source(e))];
                        if (seen) continue;  // the other side of a stretch already counted
                        seen = true;
                        fresh = true;
                        pair.flat_a_mm += b.flat(e);
                        pair.flat_b_mm += b.flat(*b.other_side(e));
                        pair.space_mm += b.space(e);
                    }
                    if (fresh) out.push_back(pair);
                }
                k += len;
            }
        }
    }
    std::stable_sort(out.begin(), out.end(), [](const SewingPair& x, const SewingPair& y) { return x.seam < y.seam; });
    return out;
}

bool is_short(const SewingPair& p) { return p.flat_a_mm < kMinSewnStretchMm && p.flat_b_mm < kMinSewnStretchMm; }

// Phase 3: every short stretch into the longest stretch of its seam (when that one is not short).
std::vector<SewingPair> fold_short(std::vector<SewingPair> pairs) {
    std::map<int, std::size_t> longest;  // seam -> index of its longest stretch
    auto length = [](const SewingPair& p) { return p.flat_a_mm + p.flat_b_mm; };
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        auto [it, fresh] = longest.emplace(pairs[i].seam, i);
        if (!fresh && length(pairs[i]) > length(pairs[it->second])) it->second = i;
    }
    std::vector<char> folded(pairs.size(), 0);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const std::size_t into = longest.at(pairs[i].seam);
        if (i == into || !is_short(pairs[i]) || is_short(pairs[into])) continue;
        pairs[into].flat_a_mm += pairs[i].flat_a_mm;
        pairs[into].flat_b_mm += pairs[i].flat_b_mm;
        pairs[into].space_mm += pairs[i].space_mm;
        folded[i] = 1;
    }
    std::vector<SewingPair> out;
    for (std::size_t i = 0; i < pairs.size(); ++i)
        if (!folded[i]) out.push_back(pairs[i]);
    return out;
}

}  // namespace

std::vector<SewingPair> sewing_pairs(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats) {
    if (flats.size() != patches.size())
        throw InvalidInput("sewing pairs: " + std::to_string(patches.size()) + " patches and " + std::to_string(flats.size()) +
                           " flat patches must match");
    Boundary b{patches, flats, {}};
    index_edges(b);
    return fold_short(stretches(b));
}

}  // namespace easytoy
