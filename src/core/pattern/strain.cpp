// src/core/pattern/strain.cpp — see strain.h.
#include "core/pattern/strain.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/errors.h"

namespace easytoy {

namespace {

void require_uv(const Patch& patch, const FlatPatch& flat) {
    if (flat.uv.size() != patch.positions.size())
        throw InvalidInput("strain: the flat layout of patch " + std::to_string(patch.index) + " has " +
                           std::to_string(flat.uv.size()) + " points for " +
                           std::to_string(patch.positions.size()) + " vertices");
}

double edge_strain(const Patch& patch, const FlatPatch& flat, std::uint32_t a, std::uint32_t b) {
    const double l3 = norm(patch.positions[a] - patch.positions[b]);
    const double l2 = norm(flat.uv[a] - flat.uv[b]);
    return l3 > 0 ? std::abs(l2 - l3) / l3 : 0.0;
}

}  // namespace

void measure_strain(const Patch& patch, FlatPatch& flat) {
    require_uv(patch, flat);
    flat.face_strain.assign(patch.triangles.size(), 0.0);
    // Each interior edge is in two triangles: count it once, from the triangle where it runs
    // a -> b with a < b, or from its only triangle if it is on the boundary.
    double sum = 0, mx = 0;
    std::size_t count = 0;
    std::vector<std::pair<std::uint64_t, double>> edges;
    edges.reserve(patch.triangles.size() * 3);
    for (std::size_t f = 0; f < patch.triangles.size(); ++f) {
        const auto& t = patch.triangles[f];
        double fs = 0;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            const double s = edge_strain(patch, flat, a, b);
            fs += s;
            edges.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), s});
        }
        flat.face_strain[f] = fs / 3;
    }
    std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    // The mean is weighted by the edges' 3D lengths (Σ|l2D − l3D| / Σ l3D): it measures how much
    // the fabric stretches. A plain mean over edges let the sliver triangles a seam cut leaves
    // along its path (edges of a few µm, whose relative strain is huge and means nothing to the
    // fabric) decide the figure: the teddy's body read 80 % where its fabric strains by 9 %.
    double weight = 0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
        if (i > 0 && edges[i].first == edges[i - 1].first) continue;
        const double l3 = norm(patch.positions[edges[i].first >> 32] - patch.positions[edges[i].first & 0xffffffffu]);
        sum += l3 * edges[i].second;
        weight += l3;
        mx = std::max(mx, edges[i].second);
        ++count;
    }
    flat.mean_edge_strain = count && weight > 0 ? sum / weight : 0.0;
    flat.max_edge_strain = mx;
}

std::vector<double> vertex_strain_energy(const Patch& patch, const FlatPatch& flat) {
    require_uv(patch, flat);
    std::vector<double> energy(patch.positions.size(), 0.0), area(patch.positions.size(), 0.0);
    for (const auto& t : patch.triangles) {
        double e = 0;
        for (int k = 0; k < 3; ++k) {
            const double s = edge_strain(patch, flat, t[k], t[(k + 1) % 3]);
            e += s * s / 3;
        }
        const Vec3& p0 = patch.positions[t[0]];
        const double a = 0.5 * norm(cross(patch.positions[t[1]] - p0, patch.positions[t[2]] - p0));
        for (std::uint32_t v : t) {
            energy[v] += a * e;
            area[v] += a;
        }
    }
    for (std::size_t v = 0; v < energy.size(); ++v)
        if (area[v] > 0) energy[v] /= area[v];
    return energy;
}

std::array<float, 3> strain_color(double strain, double full_scale) {
    const double s = full_scale > 0 ? std::clamp(strain / full_scale, 0.0, 1.0) : 1.0;
    // Blue → cyan → green → yellow → red in four equal steps.
    static constexpr float stops[5][3] = {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
    const double x = s * 4;
    const int i = std::min(3, static_cast<int>(x));
    const float f = static_cast<float>(x - i);
    std::array<float, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
    return c;
}

std::vector<float> strain_heat(const FlatPatch& flat, double full_scale) {
    std::vector<float> out;
    out.reserve(flat.face_strain.size() * 3);
    for (double s : flat.face_strain) {
        const auto c = strain_color(s, full_scale);
        out.insert(out.end(), c.begin(), c.end());
    }
    return out;
}

}  // namespace easytoy
