// src/core/pattern/suggest_cut.cpp — see suggest_cut.h.
#include "core/pattern/suggest_cut.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>
#include <string>

#include "core/pattern/strain.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

// The vertices of `walk` that keep it within half a mean edge of the patch (Douglas–Peucker on the
// 3D positions, both ends kept): steepest descent steps from vertex to vertex, so the raw path
// zig-zags across the edges it follows, and a dart sewn along that zig-zag is a jagged seam whose
// flat sides cross (the corpus snowman). The seam cut then runs straight between the kept ones.
// Half an edge, not one: a whole edge straightened darts so far that the bear, the bird and the
// imported bear ended at 3.2-4.3 % instead of under 3 %.
std::vector<std::uint32_t> straightened(const std::vector<std::uint32_t>& walk, const Patch& patch) {
    if (walk.size() < 3) return walk;
    double sum = 0;
    for (const auto& t : patch.triangles)
        for (int k = 0; k < 3; ++k) sum += norm(patch.positions[t[k]] - patch.positions[t[(k + 1) % 3]]);
    const double tolerance = 0.5 * sum / (3.0 * static_cast<double>(std::max<std::size_t>(1, patch.triangles.size())));
    std::vector<char> keep(walk.size(), 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<std::size_t, std::size_t>> spans{{0, walk.size() - 1}};
    while (!spans.empty()) {
        const auto [a, b] = spans.back();
        spans.pop_back();
        const Vec3 p = patch.positions[walk[a]], e = patch.positions[walk[b]] - p;
        std::size_t far = a;
        double far_d = tolerance;
        for (std::size_t i = a + 1; i < b; ++i) {
            const Vec3 q = patch.positions[walk[i]];
            const double t = std::clamp(dot(q - p, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
            if (const double d = norm(p + t * e - q); d > far_d) far_d = d, far = i;
        }
        if (far == a) continue;
        keep[far] = 1;
        spans.push_back({a, far});
        spans.push_back({far, b});
    }
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < walk.size(); ++i)
        if (keep[i]) out.push_back(walk[i]);
    return out;
}

}  // namespace

SuggestedCut suggest_cut(const Patch& patch, const FlatPatch& flat) {
    const std::size_t n = patch.positions.size();
    std::vector<double> energy = vertex_strain_energy(patch, flat);  // checks the sizes
    // Neighbours, and the boundary from the edges used by one triangle only.
    std::vector<std::vector<std::uint32_t>> adj(n);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const auto& t : patch.triangles)
        for (int k = 0; k < 3; ++k) uses[std::minmax(t[k], t[(k + 1) % 3])]++;
    std::vector<char> boundary(n, 0);
    for (const auto& [e, count] : uses) {
        adj[e.first].push_back(e.second);
        adj[e.second].push_back(e.first);
        if (count == 1) boundary[e.first] = boundary[e.second] = 1;
    }
    // Smoothing: the energy of one vertex is noisy (one sliver triangle); the dart should aim
    // at an area.
    for (int pass = 0; pass < 3; ++pass) {
        std::vector<double> next(n);
        for (std::size_t v = 0; v < n; ++v) {
            double s = energy[v];
            for (std::uint32_t w : adj[v]) s += energy[w];
            next[v] = s / static_cast<double>(adj[v].size() + 1);
        }
        energy.swap(next);
    }
    // The tip: the highest interior peak of the energy (a vertex at least as high as all its
    // neighbours). Strain that only rises towards the outline is the outline's own (a dart there
    // would be short and relieve nothing); only without any interior peak does the tip fall back
    // to the highest interior vertex.
    std::int64_t tip = -1, highest = -1;
    for (std::size_t v = 0; v < n; ++v) {
        if (boundary[v] || adj[v].empty()) continue;
        if (highest < 0 || energy[v] > energy[highest]) highest = static_cast<std::int64_t>(v);
        bool peak = true;
        for (std::uint32_t w : adj[v]) peak = peak && energy[w] <= energy[v];
        if (peak && (tip < 0 || energy[v] > energy[tip])) tip = static_cast<std::int64_t>(v);
    }
    if (tip < 0) tip = highest;
    if (tip < 0)
        throw InvalidInput("suggest_cut: patch " + std::to_string(patch.index) + " has no interior vertex to cut into");
    // Distance to the boundary (Dijkstra over edges), for the way out where descent stalls.
    std::vector<double> out(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::uint32_t v = 0; v < n; ++v)
        if (boundary[v]) out[v] = 0, queue.push({0.0, v});
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > out[v]) continue;
        for (std::uint32_t w : adj[v]) {
            const double nd = d + norm(patch.positions[v] - patch.positions[w]);
            if (nd < out[w]) out[w] = nd, queue.push({nd, w});
        }
    }
    std::vector<std::uint32_t> walk{static_cast<std::uint32_t>(tip)};
    std::vector<char> visited(n, 0);
    visited[tip] = 1;
    bool descending = true;
    while (!boundary[walk.back()]) {
        const std::uint32_t v = walk.back();
        std::int64_t best = -1;
        if (descending) {
            double slope = 0;
            for (std::uint32_t w : adj[v]) {
                if (visited[w]) continue;
                const double s = (energy[v] - energy[w]) / norm(patch.positions[v] - patch.positions[w]);
                if (s > slope) slope = s, best = w;
            }
            if (best < 0) descending = false;  // a dip: from here, the shortest way out
        }
        if (!descending) {
            for (std::uint32_t w : adj[v])
                if (best < 0 || out[w] < out[best]) best = w;
            if (best < 0 || !(out[best] < out[v])) break;  // isolated (cannot happen on a disk)
        }
        visited[best] = 1;
        walk.push_back(static_cast<std::uint32_t>(best));
    }
    walk = straightened(walk, patch);
    // One incident triangle per vertex, for the face + barycentric form.
    std::vector<std::uint32_t> face_of(n, 0);
    std::vector<std::array<double, 3>> weight(n);
    for (std::uint32_t f = 0; f < patch.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            face_of[patch.triangles[f][k]] = f;
            weight[patch.triangles[f][k]] = {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
        }
    SuggestedCut cut;
    cut.tip_energy = energy[tip];
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
        const std::uint32_t v = *it;
        cut.path.push_back({patch.positions[v], face_of[v], {weight[v][0], weight[v][1], weight[v][2]}, v});
        if (cut.path.size() > 1) cut.length += norm(cut.path.back().position - cut.path[cut.path.size() - 2].position);
    }
    return cut;
}

}  // namespace easytoy
