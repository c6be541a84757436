// src/core/pattern/crease_seams.cpp — see crease_seams.h.
#include "core/pattern/crease_seams.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/mesh/normals.h"
#include "core/ops/mesh_arrays.h"
#include "core/pattern/seam_anchor.h"

namespace easytoy {

std::vector<Seam> crease_seams(const Mesh& mesh, double min_angle_deg, int min_edges, const CreaseLimits& limits) {
    const MeshArrays m = to_arrays(mesh);
    const std::vector<std::uint32_t> opp = opposite_halfedges(m);  // throws naming an open edge
    const std::size_t nf = m.tri.size(), nv = m.pos.size();
    std::vector<FaceId> face_id;
    face_id.reserve(nf);
    for (FaceId f : mesh.surface().faces()) face_id.push_back(f);
    std::vector<Vec3> fn(nf);
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& t = m.tri[f];
        fn[f] = normalized(cross(m.pos[t[1]] - m.pos[t[0]], m.pos[t[2]] - m.pos[t[0]]));
    }
    const double cos_limit = std::cos(min_angle_deg * std::numbers::pi / 180);
    auto src = [&](std::uint32_t h) { return m.tri[h / 3][h % 3]; };
    auto dst = [&](std::uint32_t h) { return m.tri[next_halfedge(h) / 3][next_halfedge(h) % 3]; };
    // Crease edges as vertex adjacency (each edge once, from its halfedge with the lower index).
    std::vector<std::vector<std::uint32_t>> adj(nv);
    std::vector<std::uint32_t> face_at(nv, 0);
    for (std::uint32_t h = 0; h < 3 * nf; ++h) {
        face_at[src(h)] = h / 3;
        if (opp[h] < h) continue;
        if (dot(fn[h / 3], fn[opp[h] / 3]) <= cos_limit) {
            adj[src(h)].push_back(dst(h));
            adj[dst(h)].push_back(src(h));
        }
    }
    auto unlink = [&](std::uint32_t a, std::uint32_t b) {
        std::erase(adj[a], b);
        std::erase(adj[b], a);
    };
    // Prune dangling chains: a vertex with one crease edge is the end of a slit.
    std::vector<std::uint32_t> stack;
    auto prune_dangling = [&] {
        for (std::uint32_t v = 0; v < nv; ++v)
            if (adj[v].size() == 1) stack.push_back(v);
        while (!stack.empty()) {
            const std::uint32_t v = stack.back();
            stack.pop_back();
            if (adj[v].size() != 1) continue;
            const std::uint32_t w = adj[v][0];
            unlink(v, w);
            if (adj[w].size() == 1) stack.push_back(w);
        }
    };
    prune_dangling();
    // Uncrease the rims of regions too small to be pieces of their own (a claw's tip).
    auto is_crease = [&](std::uint32_t h) {
        const auto& around = adj[src(h)];
        return std::find(around.begin(), around.end(), dst(h)) != around.end();
    };
    std::vector<double> face_area(nf);
    double total_area = 0;
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& t = m.tri[f];
        total_area += face_area[f] = 0.5 * norm(cross(m.pos[t[1]] - m.pos[t[0]], m.pos[t[2]] - m.pos[t[0]]));
    }
    const double min_region = std::min(std::max(limits.min_region_mm2, limits.min_region_fraction * total_area),
                                       0.1 * total_area);
    for (int round = 0; round < 16; ++round) {
        std::vector<int> region(nf, -1);
        std::vector<double> region_area;
        for (std::uint32_t f0 = 0; f0 < nf; ++f0) {
            if (region[f0] >= 0) continue;
            const int id = static_cast<int>(region_area.size());
            double a = 0;
            region[f0] = id;
            stack = {f0};
            while (!stack.empty()) {
                const std::uint32_t f = stack.back();
                stack.pop_back();
                a += face_area[f];
                for (std::uint32_t h = 3 * f; h < 3 * f + 3; ++h)
                    if (const std::uint32_t g = opp[h] / 3; region[g] < 0 && !is_crease(h)) region[g] = id, stack.push_back(g);
            }
            region_area.push_back(a);
        }
        bool changed = false;
        for (std::uint32_t h = 0; h < 3 * nf; ++h) {
            const int r = region[h / 3];
            if (region_area[static_cast<std::size_t>(r)] < min_region && region[opp[h] / 3] != r && is_crease(h)) {
                unlink(src(h), dst(h));
                changed = true;
            }
        }
        if (!changed) break;
        prune_dangling();
    }
    // Drop small connected parts of the network.
    std::vector<int> part(nv, -1);
    std::vector<std::size_t> part_edges;
    for (std::uint32_t v0 = 0; v0 < nv; ++v0) {
        if (adj[v0].empty() || part[v0] >= 0) continue;
        const int id = static_cast<int>(part_edges.size());
        std::size_t degree_sum = 0;
        part[v0] = id;
        stack = {v0};
        while (!stack.empty()) {
            const std::uint32_t v = stack.back();
            stack.pop_back();
            degree_sum += adj[v].size();
            for (std::uint32_t w : adj[v])
                if (part[w] < 0) part[w] = id, stack.push_back(w);
        }
        part_edges.push_back(degree_sum / 2);
    }
    for (std::uint32_t v = 0; v < nv; ++v)
        if (part[v] >= 0 && part_edges[static_cast<std::size_t>(part[v])] < static_cast<std::size_t>(std::max(min_edges, 1)))
            adj[v].clear();
    const std::vector<Vec3> normals = vertex_normals(mesh);
    std::vector<SurfaceAnchor> anchor(nv);
    std::vector<char> anchored(nv, 0);
    auto anchor_of = [&](std::uint32_t v) {
        if (!anchored[v]) {
            anchor[v] = anchor_on_face(mesh, normals, face_id[face_at[v]], m.pos[v]);
            anchored[v] = 1;
        }
        return anchor[v];
    };
    // Split into seams at the junctions; what is left are loops without any.
    std::vector<Seam> seams;
    std::vector<std::size_t> degree(nv);  // before splitting: which vertices are junctions
    auto follow = [&](std::uint32_t start, std::uint32_t first) {
        Seam s;
        s.path.push_back(anchor_of(start));
        std::uint32_t at = first;
        unlink(start, first);
        while (at != start) {
            s.path.push_back(anchor_of(at));
            if (degree[at] != 2 || adj[at].empty()) break;  // a junction
            const std::uint32_t next = adj[at][0];
            unlink(at, next);
            at = next;
        }
        // Back at the start: a loop (through a junction, or without any).
        s.closed = at == start;
        if (s.closed ? s.path.size() >= 3 : s.path.size() >= 2) seams.push_back(std::move(s));
    };
    for (std::uint32_t v = 0; v < nv; ++v) degree[v] = adj[v].size();
    for (std::uint32_t v = 0; v < nv; ++v)
        if (degree[v] > 2)
            while (!adj[v].empty()) follow(v, adj[v][0]);
    for (std::uint32_t v = 0; v < nv; ++v)
        if (!adj[v].empty()) follow(v, adj[v][0]);
    return seams;
}

}  // namespace easytoy
