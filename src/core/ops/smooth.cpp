#include "core/ops/smooth.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/errors.h"

namespace easytoy {

namespace {

double signed_volume(const MeshArrays& m) {
    double v = 0;
    for (const auto& t : m.tri) v += dot(m.pos[t[0]], cross(m.pos[t[1]], m.pos[t[2]]));
    return v / 6.0;
}

// dV/dp for every vertex: a sixth of the sum of its faces' doubled-area normals.
void volume_gradients(const MeshArrays& m, std::vector<Vec3>& g) {
    std::fill(g.begin(), g.end(), Vec3{});
    for (const auto& t : m.tri) {
        const Vec3 n = (1.0 / 6.0) * cross(m.pos[t[1]] - m.pos[t[0]], m.pos[t[2]] - m.pos[t[0]]);
        for (std::uint32_t i : t) g[i] = g[i] + n;
    }
}

// Weights 0 (fixed) .. 1 (full step) per vertex.
std::vector<double> vertex_weights(const MeshArrays& m, const VertexAdjacency& adj, const Region& region, int rings) {
    const std::size_t nv = m.pos.size();
    if (region.empty()) return std::vector<double>(nv, 1.0);
    const std::vector<char> in = face_mask(m.tri.size(), region.faces);
    std::vector<std::uint8_t> has_in(nv, 0), has_out(nv, 0);
    for (std::size_t f = 0; f < m.tri.size(); ++f)
        for (std::uint32_t v : m.tri[f]) (in[f] ? has_in : has_out)[v] = 1;
    // Ring distance from the border (breadth first over inside vertices).
    constexpr int kFar = 1 << 30;
    std::vector<int> ring(nv, kFar);
    std::vector<std::uint32_t> frontier, next;
    for (std::uint32_t v = 0; v < nv; ++v)
        if (has_in[v] && has_out[v]) {
            ring[v] = 0;
            frontier.push_back(v);
        }
    for (int d = 1; d <= rings && !frontier.empty(); ++d) {
        next.clear();
        for (std::uint32_t v : frontier)
            for (std::uint32_t k = adj.offset[v]; k < adj.offset[v + 1]; ++k) {
                const std::uint32_t w = adj.neighbour[k];
                if (has_in[w] && !has_out[w] && ring[w] == kFar) {
                    ring[w] = d;
                    next.push_back(w);
                }
            }
        frontier.swap(next);
    }
    std::vector<double> weight(nv, 0.0);
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (!has_in[v] || has_out[v]) continue;
        const double s = std::min(1.0, static_cast<double>(ring[v]) / std::max(1, rings));
        weight[v] = s * s * (3 - 2 * s);  // smoothstep: the step size itself rises without a kink
    }
    return weight;
}

}  // namespace

void smooth(Mesh& mesh, const Region& region, const SmoothOptions& o) {
    if (o.iterations < 1 || o.iterations > 10000) throw InvalidInput("smoothing iterations must be from 1 to 10000");
    if (!(o.strength > 0) || o.strength > 1) throw InvalidInput("smoothing strength must be in (0, 1]");
    if (o.fade_rings < 0 || o.fade_rings > 1000) throw InvalidInput("smoothing fade_rings must be from 0 to 1000");
    MeshArrays m = to_arrays(mesh);
    opposite_halfedges(m);  // the precondition: closed and manifold (throws TopologyError naming the edge)
    const VertexAdjacency adj = vertex_adjacency(m);
    const std::vector<double> weight = vertex_weights(m, adj, region, o.fade_rings);
    const std::size_t nv = m.pos.size();

    std::vector<std::uint32_t> moving;
    for (std::uint32_t v = 0; v < nv; ++v)
        if (weight[v] > 0) moving.push_back(v);
    const double volume0 = o.preserve_volume ? signed_volume(m) : 0;
    std::vector<Vec3> next = m.pos, grad(o.tangential || o.preserve_volume ? nv : 0);

    auto restore_volume = [&] {
        // One Newton step along the weighted volume gradient: ΔV ≈ s Σ w |g|².
        volume_gradients(m, grad);
        const double dv = volume0 - signed_volume(m);
        double denom = 0;
        for (std::uint32_t v : moving) denom += weight[v] * dot(grad[v], grad[v]);
        if (!(denom > 0)) return;
        const double s = dv / denom;
        for (std::uint32_t v : moving) m.pos[v] = m.pos[v] + (s * weight[v]) * grad[v];
    };

    for (int it = 0; it < o.iterations; ++it) {
        if (o.progress && !o.progress(static_cast<double>(it) / o.iterations)) throw OperationCancelled();
        if (o.tangential) volume_gradients(m, grad);
        for (std::uint32_t v : moving) {
            const std::uint32_t b = adj.offset[v], e = adj.offset[v + 1];
            Vec3 sum{};
            for (std::uint32_t k = b; k < e; ++k) sum = sum + m.pos[adj.neighbour[k]];
            Vec3 step = (1.0 / static_cast<double>(e - b)) * sum - m.pos[v];
            if (o.tangential) {
                const Vec3 n = normalized(grad[v]);
                step = step - dot(step, n) * n;
            }
            next[v] = m.pos[v] + (o.strength * weight[v]) * step;
        }
        for (std::uint32_t v : moving) m.pos[v] = next[v];
        // Tangential steps hardly change the volume; correcting every few iterations keeps a
        // normal step's shrinkage from building up at a tenth of the cost of every iteration.
        if (o.preserve_volume && (o.tangential || it % 5 == 4 || it + 1 == o.iterations)) restore_volume();
    }
    if (o.preserve_volume) restore_volume();
    if (o.progress && !o.progress(1.0)) throw OperationCancelled();
    for (std::uint32_t v : moving) {
        if (!std::isfinite(m.pos[v].x) || !std::isfinite(m.pos[v].y) || !std::isfinite(m.pos[v].z))
            throw SolverError("smoothing diverged at vertex " + std::to_string(v));
    }
    SurfaceMesh& sm = mesh.surface();
    std::vector<VertexId> ids;
    ids.reserve(nv);
    for (VertexId v : sm.vertices()) ids.push_back(v);
    for (std::uint32_t v : moving) sm.point(ids[v]) = Point3(m.pos[v].x, m.pos[v].y, m.pos[v].z);
}

}  // namespace easytoy
