// src/core/pattern/deviation.cpp — how far a simulated toy is from its design (measure_deviation
// of simulate.h): vertex-to-surface distances both ways through AABB trees, the volume ratio, and
// the connected region around the largest deviation.
#include <algorithm>
#include <cmath>
#include <queue>

#include "core/mesh/mesh.h"
#include "core/mesh/pick.h"
#include "core/pattern/simulate.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

double signed_volume(const std::vector<Vec3>& p, const std::vector<std::array<std::uint32_t, 3>>& tris) {
    double v = 0;
    for (const auto& t : tris) v += dot(p[t[0]], cross(p[t[1]], p[t[2]]));
    return v / 6;
}

Mesh as_mesh(const std::vector<Vec3>& p, const std::vector<std::array<std::uint32_t, 3>>& tris) {
    TriangleSoup s;
    s.vertices = p;
    s.triangles = tris;
    return Mesh::from_soup(s);
}

}  // namespace

Deviation measure_deviation(const SewnShell& shell, const std::vector<Vec3>& simulated) {
    const std::size_t n = shell.positions.size();
    if (simulated.size() != n)
        throw InvalidInput("the simulated shape has " + std::to_string(simulated.size()) + " vertices, the design " +
                           std::to_string(n));
    Deviation dev;
    const MeshPicker design(as_mesh(shell.positions, shell.triangles));
    const MeshPicker toy(as_mesh(simulated, shell.triangles));
    dev.vertex_mm.resize(n);
    std::vector<double> side(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const SurfaceHit h = design.closest_point(simulated[i]);
        dev.vertex_mm[i] = norm(simulated[i] - h.point);
        // Outward or inward: against the design triangle's normal (from_soup keeps triangle order).
        const auto& t = shell.triangles[static_cast<std::size_t>(h.face)];
        const Vec3 nrm = cross(shell.positions[t[1]] - shell.positions[t[0]], shell.positions[t[2]] - shell.positions[t[0]]);
        side[i] = dot(simulated[i] - h.point, nrm);
    }
    double back = 0;
    for (std::size_t i = 0; i < n; ++i) back = std::max(back, norm(shell.positions[i] - toy.closest_point(shell.positions[i]).point));
    const auto worst = std::max_element(dev.vertex_mm.begin(), dev.vertex_mm.end());
    dev.hausdorff_mm = std::max(*worst, back);
    const double v0 = signed_volume(shell.positions, shell.triangles);
    dev.volume_ratio = v0 != 0 ? signed_volume(simulated, shell.triangles) / v0 : 0;

    // The region: vertices connected to the worst one through deviations >= half of it.
    dev.worst_vertex = static_cast<std::uint32_t>(worst - dev.vertex_mm.begin());
    dev.worst_bulges_out = side[dev.worst_vertex] >= 0;
    std::vector<std::vector<std::uint32_t>> ring(n);
    for (const auto& t : shell.triangles)
        for (int k = 0; k < 3; ++k) ring[t[k]].push_back(t[(k + 1) % 3]);
    std::vector<char> seen(n, 0);
    std::queue<std::uint32_t> q;
    q.push(dev.worst_vertex);
    seen[dev.worst_vertex] = 1;
    const double threshold = 0.5 * *worst;
    Vec3 centre{};
    while (!q.empty()) {
        const std::uint32_t v = q.front();
        q.pop();
        dev.worst_region.push_back(v);
        centre = centre + shell.positions[v];
        for (std::uint32_t w : ring[v])
            if (!seen[w] && dev.vertex_mm[w] >= threshold && (side[w] >= 0) == dev.worst_bulges_out) {
                seen[w] = 1;
                q.push(w);
            }
    }
    std::sort(dev.worst_region.begin(), dev.worst_region.end());
    dev.worst_region_centre = (1.0 / static_cast<double>(dev.worst_region.size())) * centre;
    return dev;
}

}  // namespace easytoy
