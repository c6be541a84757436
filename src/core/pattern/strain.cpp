// src/core/pattern/strain.cpp — see strain.h.
#include "core/pattern/strain.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {

namespace {

// Below these a range is not worth a thread (some 20–60 µs to start, util/parallel.h); a face
// costs ~10 ns in phase 1, a vertex ~15 ns in phase 3.
constexpr std::size_t kMinFaces = 4096, kMinVertices = 2048;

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
    const std::size_t F = patch.triangles.size(), V = patch.positions.size();
    flat.face_strain.assign(F, 0.0);
    // Phase 1, faces split over the cores: the strain of each face's three edges (corner k: edge
    // k -> k+1) and the face's mean. Each range writes only its faces' slots.
    std::vector<double> corner_strain(3 * F);
    parallel_ranges(F, kMinFaces, [&](std::size_t begin, std::size_t end) {
        for (std::size_t f = begin; f < end; ++f) {
            const auto& t = patch.triangles[f];
            double fs = 0;
            for (std::size_t k = 0; k < 3; ++k) {
                const double s = edge_strain(patch, flat, t[k], t[(k + 1) % 3]);
                corner_strain[3 * f + k] = s;
                fs += s;
            }
            flat.face_strain[f] = fs / 3;
        }
    });
    // Phase 2: every edge once, in the order of (lower vertex, higher vertex). Each interior edge
    // is in two triangles with the same strain (|a − b| = |b − a| exactly): the corners are put
    // in buckets by their lower vertex (CSR, in corner order), each bucket sorted by the higher
    // one (split over the cores: a range of vertices owns its buckets), and the first of equal
    // keys kept. The same order as sorting all (key, strain) pairs, without the O(E log E) sort.
    std::vector<std::uint32_t> start(V + 1, 0);
    for (const auto& t : patch.triangles)
        for (std::size_t k = 0; k < 3; ++k) ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
    for (std::size_t v = 0; v < V; ++v) start[v + 1] += start[v];
    struct Slot {
        std::uint32_t other;
        double strain;
    };
    std::vector<Slot> slots(3 * F);
    {
        std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
        for (std::size_t f = 0; f < F; ++f)
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t a = patch.triangles[f][k], b = patch.triangles[f][(k + 1) % 3];
                slots[next[std::min(a, b)]++] = {std::max(a, b), corner_strain[3 * f + k]};
            }
    }
    // Phase 3, vertices split over the cores: per kept edge, l3D · strain and l3D (0, 0 for a
    // repeat), so that phase 4 only adds.
    std::vector<double> weighted(3 * F), length(3 * F);
    parallel_ranges(V, kMinVertices, [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            Slot* b = slots.data() + start[v];
            Slot* e = slots.data() + start[v + 1];
            // A few slots a bucket: insertion sort, stable (the first of equal keys stays first).
            for (Slot* i = b + 1; i < e; ++i)
                for (Slot* j = i; j > b && (j - 1)->other > j->other; --j) std::swap(*(j - 1), *j);
            for (Slot* i = b; i < e; ++i) {
                const std::size_t at = static_cast<std::size_t>(i - slots.data());
                if (i > b && (i - 1)->other == i->other) {
                    weighted[at] = length[at] = -1;  // a repeat
                    continue;
                }
                const double l3 = norm(patch.positions[v] - patch.positions[i->other]);
                weighted[at] = l3 * i->strain;
                length[at] = l3;
            }
        }
    });
    // Phase 4, in that order on one thread (the same sums whatever the thread count). The mean
    // is weighted by the edges' 3D lengths (Σ|l2D − l3D| / Σ l3D): it measures how much the
    // fabric stretches. A plain mean over edges let the sliver triangles a seam cut leaves along
    // its path (edges of a few µm, whose relative strain is huge and means nothing to the
    // fabric) decide the figure: the teddy's body read 80 % where its fabric strains by 9 %.
    double sum = 0, weight = 0, mx = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < slots.size(); ++i) {
        if (length[i] < 0) continue;
        sum += weighted[i];
        weight += length[i];
        mx = std::max(mx, slots[i].strain);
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
