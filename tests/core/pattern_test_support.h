// tests/core/pattern_test_support.h — patches built by construction for the flattening tests and
// benchmark (no seam cutter needed): sphere gores, a cylinder side, a planar sheet, a spherical
// cap, an annulus and a closed sphere, plus measurements written independently of
// src/core/pattern (their own edge lists and boundary walks).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy::test {

//! Fills boundary_loops (patch on the left, i.e. along the triangles' orientation) and
//! boundary_seam (all -1) from the triangles.
inline void fill_boundary(Patch& p) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> half;
    for (const auto& t : p.triangles)
        for (int k = 0; k < 3; ++k) half[{t[k], t[(k + 1) % 3]}]++;
    std::map<std::uint32_t, std::uint32_t> next;
    for (const auto& [e, n] : half)
        if (!half.count({e.second, e.first})) next[e.first] = e.second;
    p.boundary_loops.clear();
    p.boundary_seam.clear();
    while (!next.empty()) {
        std::vector<std::uint32_t> loop;
        std::uint32_t v = next.begin()->first;
        while (next.count(v)) {
            loop.push_back(v);
            const std::uint32_t w = next[v];
            next.erase(v);
            v = w;
        }
        p.boundary_seam.push_back(std::vector<int>(loop.size(), -1));
        p.boundary_loops.push_back(std::move(loop));
    }
}

inline void identity_sources(Patch& p) {
    p.source_vertex.resize(p.positions.size());
    for (std::uint32_t i = 0; i < p.source_vertex.size(); ++i) p.source_vertex[i] = i;
    p.source_face.resize(p.triangles.size());
    for (std::uint32_t i = 0; i < p.source_face.size(); ++i) p.source_face[i] = i;
}

//! A grid of (rows+1) x (cols+1) vertices given by `at(i, j)` (i along rows, j along cols), each
//! quad split into two triangles whose normal is along d(at)/dj x d(at)/di (reversed by `flip`).
template <class F>
Patch grid_patch(int rows, int cols, F at, bool flip = false) {
    Patch p;
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= cols; ++j) p.positions.push_back(at(i, j));
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (cols + 1) + j); };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) {
            std::array<std::uint32_t, 3> a{id(i, j), id(i, j + 1), id(i + 1, j + 1)};
            std::array<std::uint32_t, 3> b{id(i, j), id(i + 1, j + 1), id(i + 1, j)};
            if (flip) {
                std::swap(a[1], a[2]);
                std::swap(b[1], b[2]);
            }
            p.triangles.push_back(a);
            p.triangles.push_back(b);
        }
    identity_sources(p);
    fill_boundary(p);
    return p;
}

//! The strip of the sphere of `radius` (centre at the origin, poles on ±z) between the meridians
//! at longitudes lon0 and lon0 + width (radians): `bands` latitude bands of equal angle, `segs`
//! longitude segments, the poles as single vertices. 2·segs·(bands−1) triangles, outward.
//! The two meridian sides are seams `seam_west` (at lon0) and `seam_east` (at lon0 + width).
inline Patch sphere_gore(double radius, double lon0, double width, int bands, int segs, int seam_west = 0,
                         int seam_east = 1) {
    Patch p;
    const double pi = std::numbers::pi;
    auto point = [&](double theta, double phi) {
        return Vec3{radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                    radius * std::cos(theta)};
    };
    p.positions.push_back({0, 0, radius});  // north pole, 0
    for (int i = 1; i < bands; ++i)
        for (int j = 0; j <= segs; ++j) p.positions.push_back(point(pi * i / bands, lon0 + width * j / segs));
    p.positions.push_back({0, 0, -radius});
    const auto south = static_cast<std::uint32_t>(p.positions.size() - 1);
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * (segs + 1) + j); };
    // Outward: seen from outside, counter-clockwise. Going east is +phi, going south is +theta;
    // (east, north) is counter-clockwise seen from outside.
    for (int j = 0; j < segs; ++j) p.triangles.push_back({0, id(1, j), id(1, j + 1)});
    for (int i = 1; i + 1 < bands; ++i)
        for (int j = 0; j < segs; ++j) {
            p.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            p.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    for (int j = 0; j < segs; ++j) p.triangles.push_back({south, id(bands - 1, j + 1), id(bands - 1, j)});
    identity_sources(p);
    fill_boundary(p);
    // Seams: an edge whose both ends are on the west meridian (j = 0, or a pole) is west.
    auto column = [&](std::uint32_t v) -> int {
        if (v == 0 || v == south) return -1;
        return static_cast<int>((v - 1) % (segs + 1));
    };
    for (std::size_t k = 0; k < p.boundary_loops[0].size(); ++k) {
        const auto& loop = p.boundary_loops[0];
        const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
        const int ca = column(a), cb = column(b);
        const int c = ca >= 0 ? ca : cb;
        p.boundary_seam[0][k] = c == 0 ? seam_west : seam_east;
    }
    return p;
}

//! One of 6 gores of a sphere of radius 100 mm with about 23k faces (180 bands of 1°, 64 segments
//! of 0.94° — near-square triangles at the equator): 22,912 triangles.
inline Patch sixth_gore(int which = 0) {
    return sphere_gore(100, which * std::numbers::pi / 3, std::numbers::pi / 3, 180, 64, which, (which + 1) % 6);
}

//! The side of a cylinder of `radius` and `height` (axis z), cut along the generator at angle 0:
//! segs x rows quads, outward.
inline Patch cylinder_side(double radius, double height, int segs, int rows) {
    return grid_patch(rows, segs, [&](int i, int j) {
        const double a = 2 * std::numbers::pi * j / segs;
        return Vec3{radius * std::cos(a), radius * std::sin(a), height * i / rows};
    });
}

//! A sheet in the plane z = 0.3x + 0.2y (tilted, so the flattening must find the plane), w x h
//! in its own coordinates, with a jittered grid so triangles are not all alike.
inline Patch planar_sheet(double w, double h, int n) {
    const Vec3 ex = normalized({1, 0, 0.3}), ey0{0, 1, 0.2};
    const Vec3 ey = normalized(ey0 - dot(ey0, ex) * ex);
    return grid_patch(n, n, [&](int i, int j) {
        const double jx = (i > 0 && i < n && j > 0 && j < n) ? 0.3 * std::sin(7.0 * i + 3.0 * j) : 0;
        const double jy = (i > 0 && i < n && j > 0 && j < n) ? 0.3 * std::cos(5.0 * i - 2.0 * j) : 0;
        const double x = w * (j + jx) / n, y = h * (i + jy) / n;
        return x * ex + y * ey + Vec3{5, -3, 2};
    });
}

//! The spherical cap of `radius` from the north pole down to colatitude `theta_max`, `rings`
//! rings of `segs` vertices, the pole a single vertex; outward.
inline Patch spherical_cap(double radius, double theta_max, int rings, int segs) {
    Patch p;
    p.positions.push_back({0, 0, radius});
    for (int i = 1; i <= rings; ++i)
        for (int j = 0; j < segs; ++j) {
            const double t = theta_max * i / rings, a = 2 * std::numbers::pi * j / segs;
            p.positions.push_back({radius * std::sin(t) * std::cos(a), radius * std::sin(t) * std::sin(a),
                                   radius * std::cos(t)});
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * segs + (j % segs)); };
    for (int j = 0; j < segs; ++j) p.triangles.push_back({0, id(1, j), id(1, j + 1)});
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segs; ++j) {
            p.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            p.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    identity_sources(p);
    fill_boundary(p);
    return p;
}

//! spherical_cap with a slit (a dart, both sides in the patch) along the meridian at angle 0
//! from the rim up to ring `tip_ring` (its tip, a single vertex): the vertices of that meridian
//! below the tip are duplicated, the copies used by the triangles west of it.
inline Patch spherical_cap_with_slit(double radius, double theta_max, int rings, int segs, int tip_ring) {
    Patch p = spherical_cap(radius, theta_max, rings, segs);
    std::map<std::uint32_t, std::uint32_t> copy;
    for (int i = tip_ring + 1; i <= rings; ++i) {
        const auto v = static_cast<std::uint32_t>(1 + (i - 1) * segs);
        copy[v] = static_cast<std::uint32_t>(p.positions.size());
        p.positions.push_back(p.positions[v]);
    }
    // The triangles of the last column (between j = segs − 1 and j = segs ≡ 0) use the copies.
    for (auto& t : p.triangles) {
        bool west = false;
        for (std::uint32_t v : t)
            if (v != 0 && (v - 1) % segs == static_cast<std::uint32_t>(segs - 1)) west = true;
        if (!west) continue;
        for (std::uint32_t& v : t)
            if (copy.count(v)) v = copy[v];
    }
    identity_sources(p);
    fill_boundary(p);
    return p;
}

//! A flat annulus (two boundary loops) between radii r0 < r1, in the plane z = 0, facing +z.
inline Patch annulus(double r0, double r1, int rings, int segs) {
    Patch p;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segs; ++j) {
            const double r = r0 + (r1 - r0) * i / rings, a = 2 * std::numbers::pi * j / segs;
            p.positions.push_back({r * std::cos(a), r * std::sin(a), 0});
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * segs + (j % segs)); };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segs; ++j) {
            p.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            p.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        }
    identity_sources(p);
    fill_boundary(p);
    return p;
}

//! A closed octahedron-like sphere: the cap over the whole sphere closed by a south pole.
inline Patch closed_sphere(double radius, int rings, int segs) {
    Patch p = spherical_cap(radius, std::numbers::pi * rings / (rings + 1), rings, segs);
    p.positions.push_back({0, 0, -radius});
    const auto s = static_cast<std::uint32_t>(p.positions.size() - 1);
    auto id = [&](int j) { return static_cast<std::uint32_t>(1 + (rings - 1) * segs + (j % segs)); };
    for (int j = 0; j < segs; ++j) p.triangles.push_back({s, id(j + 1), id(j)});
    identity_sources(p);
    fill_boundary(p);
    return p;
}

// ---- measurements -------------------------------------------------------------------------

//! Signed area of triangle t in the flat layout.
inline double flat_area(const std::vector<Vec2>& uv, const std::array<std::uint32_t, 3>& t) {
    return 0.5 * cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
}

//! Length of the boundary edges on seam `seam`, in 3D and in the flat layout.
inline std::pair<double, double> seam_lengths(const Patch& p, const std::vector<Vec2>& uv, int seam) {
    double l3 = 0, l2 = 0;
    for (std::size_t l = 0; l < p.boundary_loops.size(); ++l)
        for (std::size_t k = 0; k < p.boundary_loops[l].size(); ++k) {
            if (p.boundary_seam[l][k] != seam) continue;
            const auto a = p.boundary_loops[l][k], b = p.boundary_loops[l][(k + 1) % p.boundary_loops[l].size()];
            l3 += norm(p.positions[a] - p.positions[b]);
            l2 += norm(uv[a] - uv[b]);
        }
    return {l3, l2};
}

//! Over the distinct edges, weighted by their 3D lengths: Σ|l2D − l3D| / Σ l3D.
inline double mean_edge_strain(const Patch& p, const std::vector<Vec2>& uv) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, bool> edges;
    for (const auto& t : p.triangles)
        for (int k = 0; k < 3; ++k) edges[std::minmax(t[k], t[(k + 1) % 3])] = true;
    // Length-weighted (as pattern/strain.h defines it): Σ|l2D − l3D| / Σ l3D.
    double s = 0, w = 0;
    for (const auto& [e, unused] : edges) {
        const double l3 = norm(p.positions[e.first] - p.positions[e.second]);
        s += std::abs(norm(uv[e.first] - uv[e.second]) - l3);
        w += l3;
    }
    return s / w;
}

//! Whether two boundary segments (not sharing a vertex) of the layout cross: O(n²), for tests.
inline bool boundary_self_intersects(const Patch& p, const std::vector<Vec2>& uv) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> seg;
    for (const auto& loop : p.boundary_loops)
        for (std::size_t k = 0; k < loop.size(); ++k) seg.push_back({loop[k], loop[(k + 1) % loop.size()]});
    auto orient = [&](Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); };
    for (std::size_t i = 0; i < seg.size(); ++i)
        for (std::size_t j = i + 1; j < seg.size(); ++j) {
            const auto [a, b] = seg[i];
            const auto [c, d] = seg[j];
            if (a == c || a == d || b == c || b == d) continue;
            const double o1 = orient(uv[a], uv[b], uv[c]), o2 = orient(uv[a], uv[b], uv[d]);
            const double o3 = orient(uv[c], uv[d], uv[a]), o4 = orient(uv[c], uv[d], uv[b]);
            if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0))) return true;
        }
    return false;
}

}  // namespace easytoy::test
