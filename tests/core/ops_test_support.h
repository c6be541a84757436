// tests/core/ops_test_support.h — meshes and measurements for the smoothness operation tests.
// The generators here are written independently of src/core/ops (their own subdivision), so the
// tests do not check refine() against itself.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "core/mesh/io.h"
#include "core/mesh/mesh.h"
#include "core/mesh/pick.h"

namespace easytoy::test {

inline TriangleSoup icosahedron_soup(double radius) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    TriangleSoup s;
    s.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                  {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3& p : s.vertices) p = radius * normalized(p);
    s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    return s;
}

//! Midpoint subdivision of a soup, new points pushed onto the sphere of `radius` if > 0.
inline TriangleSoup subdivide(const TriangleSoup& in, double radius) {
    TriangleSoup out;
    out.vertices = in.vertices;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto m = [&](std::uint32_t a, std::uint32_t b) {
        auto key = std::minmax(a, b);
        auto it = mid.find(key);
        if (it != mid.end()) return it->second;
        Vec3 p = 0.5 * (in.vertices[a] + in.vertices[b]);
        if (radius > 0) p = radius * normalized(p);
        out.vertices.push_back(p);
        return mid[key] = static_cast<std::uint32_t>(out.vertices.size() - 1);
    };
    for (const auto& t : in.triangles) {
        const std::uint32_t a = m(t[0], t[1]), b = m(t[1], t[2]), c = m(t[2], t[0]);
        out.triangles.push_back({t[0], a, c});
        out.triangles.push_back({a, t[1], b});
        out.triangles.push_back({c, b, t[2]});
        out.triangles.push_back({a, b, c});
    }
    return out;
}

//! 20·4^level faces on the sphere of `radius` about the origin.
inline Mesh icosphere(int level, double radius) {
    TriangleSoup s = icosahedron_soup(radius);
    for (int i = 0; i < level; ++i) s = subdivide(s, radius);
    return Mesh::from_soup(s);
}

inline Mesh spot() { return read_mesh(std::filesystem::path(EASYTOY_TESTDATA) / "spot.obj").mesh; }

inline double diagonal(const Mesh& m) {
    auto [lo, hi] = m.bounds();
    return norm(hi - lo);
}

//! Every vertex moved along its own radial direction (from `centre`) by uniform(−a, a).
inline void radial_noise(Mesh& m, double amplitude, unsigned seed, Vec3 centre = {}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        m.set_position(v, p + u(rng) * normalized(p - centre));
    }
}

struct Distance {
    double max = 0, mean = 0;
};

//! One-sided sampled distance from surface `a` to surface `b`: vertices, centroids and
//! `per_face` random points of every face of a.
inline Distance one_sided(const Mesh& a, const MeshPicker& b, int per_face, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    Distance d;
    std::size_t n = 0;
    auto probe = [&](Vec3 p) {
        const double x = b.closest_point(p).distance;
        d.max = std::max(d.max, x);
        d.mean += x;
        ++n;
    };
    for (VertexId v : a.surface().vertices()) probe(a.position(v));
    for (FaceId f : a.surface().faces()) {
        auto c = a.corners(f);
        const Vec3 p0 = a.position(c[0]), p1 = a.position(c[1]), p2 = a.position(c[2]);
        probe((1.0 / 3) * (p0 + p1 + p2));
        for (int k = 0; k < per_face; ++k) {
            double s = u(rng), t = u(rng);
            if (s + t > 1) s = 1 - s, t = 1 - t;
            probe(p0 + s * (p1 - p0) + t * (p2 - p0));
        }
    }
    d.mean /= static_cast<double>(std::max<std::size_t>(n, 1));
    return d;
}

//! Sampled two-sided (symmetric Hausdorff) distance between two surfaces.
inline Distance two_sided(const Mesh& a, const Mesh& b, int per_face = 2) {
    const MeshPicker pa(a), pb(b);
    const Distance ab = one_sided(a, pb, per_face, 1), ba = one_sided(b, pa, per_face, 2);
    return {std::max(ab.max, ba.max), std::max(ab.mean, ba.mean)};
}

//! A face by its corner positions, rotated so that the smallest corner comes first (the same
//! triangle with the same orientation always gives the same key).
using FaceKey = std::array<double, 9>;
inline FaceKey face_key(const Mesh& m, FaceId f) {
    auto c = m.corners(f);
    std::array<Vec3, 3> p{m.position(c[0]), m.position(c[1]), m.position(c[2])};
    auto less = [](Vec3 a, Vec3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
    int first = 0;
    for (int i = 1; i < 3; ++i)
        if (less(p[i], p[first])) first = i;
    FaceKey k;
    for (int i = 0; i < 3; ++i) {
        const Vec3 q = p[(first + i) % 3];
        k[3 * i] = q.x, k[3 * i + 1] = q.y, k[3 * i + 2] = q.z;
    }
    return k;
}
inline std::set<FaceKey> face_keys(const Mesh& m) {
    std::set<FaceKey> s;
    for (FaceId f : m.surface().faces()) s.insert(face_key(m, f));
    return s;
}

inline std::vector<Vec2> circle_stroke(Vec2 c, double r, int n = 64) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return p;
}

}  // namespace easytoy::test
