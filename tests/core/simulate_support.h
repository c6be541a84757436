// tests/core/simulate_support.h — sewn shells for the stuffed-toy simulation tests and benchmark,
// built here independently of the pattern modules: rest shapes are the triangles laid flat by
// their edge lengths, or the analytic flat pieces (a rectangle, discs).
#pragma once
#include <cmath>
#include <numbers>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/pattern/simulate.h"

namespace easytoy::test {

//! A 3D triangle laid flat with the same edge lengths: a at the origin, b on the x axis.
inline std::array<Vec2, 3> lay_flat(Vec3 a, Vec3 b, Vec3 c) {
    const double ab = norm(b - a), ac = norm(c - a);
    const double x = dot(b - a, c - a) / ab;
    return {Vec2{0, 0}, Vec2{ab, 0}, Vec2{x, std::sqrt(std::max(ac * ac - x * x, 0.0))}};
}

//! The mesh sewn from its own triangles (every rest shape isometric to the design's triangle).
inline SewnShell isometric_shell(const Mesh& mesh) {
    const TriangleSoup s = mesh.to_soup();
    SewnShell shell{s.vertices, s.triangles, {}};
    for (const auto& t : s.triangles) shell.rest.push_back(lay_flat(s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]));
    return shell;
}

//! Triangles between two concentric rings of vertex indices (angles 2πk/m, both starting at
//! angle 0), counter-clockwise seen from +z for the (x, y) plane. An inner ring of one vertex is
//! the centre.
inline void zip_rings(const std::vector<std::uint32_t>& in, const std::vector<std::uint32_t>& out,
                      std::vector<std::array<std::uint32_t, 3>>& tris) {
    const std::size_t ma = in.size(), mb = out.size();
    std::size_t ia = 0, ib = 0;
    auto angle = [](std::size_t k, std::size_t m) { return static_cast<double>(k) / static_cast<double>(m); };
    while (ia < ma || ib < mb) {
        const bool advance_out = ib < mb && (ia == ma || ma == 1 || angle(ib + 1, mb) <= angle(ia + 1, ma));
        if (advance_out) {
            tris.push_back({in[ia % ma], out[ib % mb], out[(ib + 1) % mb]});
            ++ib;
        } else {
            tris.push_back({in[ia % ma], out[ib % mb], in[(ia + 1) % ma]});
            ++ia;
        }
        if (ma == 1 && ib == mb) break;
    }
}

//! A disc of radius a in the (x, y) plane in rings of `rings` steps (ring i has 6i vertices):
//! positions (2D) and rings of indices.
struct Disc {
    std::vector<Vec2> points;
    std::vector<std::vector<std::uint32_t>> rings;
};
inline Disc polar_disc(double a, int rings, int outer_count = 0) {
    Disc d;
    d.points.push_back({0, 0});
    d.rings.push_back({0});
    for (int i = 1; i <= rings; ++i) {
        const int m = outer_count > 0 ? std::max(6, static_cast<int>(std::lround(static_cast<double>(outer_count) * i / rings))) : 6 * i;
        std::vector<std::uint32_t> ring;
        for (int k = 0; k < m; ++k) {
            const double t = 2 * std::numbers::pi * k / m, r = a * i / rings;
            ring.push_back(static_cast<std::uint32_t>(d.points.size()));
            d.points.push_back({r * std::cos(t), r * std::sin(t)});
        }
        d.rings.push_back(ring);
    }
    return d;
}

//! Two flat discs of radius a sewn at their rims, starting as a lens whose meridians keep their
//! length (circular arcs of half-angle `theta0`), so only the hoops start compressed.
inline SewnShell mylar_balloon(double a, int rings, double theta0 = 0.7) {
    const Disc d = polar_disc(a, rings);
    SewnShell s;
    const std::size_t rim = d.rings.back().size(), per = d.points.size();
    const double rc = a / theta0;
    auto lens = [&](Vec2 p, double sign) {
        const double r = norm(p), rho = rc * std::sin(r / rc);
        const double z = sign * rc * (std::cos(r / rc) - std::cos(theta0));
        return r > 0 ? Vec3{p.x * rho / r, p.y * rho / r, z} : Vec3{0, 0, z};
    };
    for (const Vec2& p : d.points) s.positions.push_back(lens(p, 1));
    // The bottom disc's own vertices: all but the rim (the last ring), which it shares.
    std::vector<std::uint32_t> bottom(per);
    for (std::size_t i = 0; i < per - rim; ++i) {
        bottom[i] = static_cast<std::uint32_t>(s.positions.size());
        s.positions.push_back(lens(d.points[i], -1));
    }
    for (std::size_t i = per - rim; i < per; ++i) bottom[i] = static_cast<std::uint32_t>(i);
    std::vector<std::array<std::uint32_t, 3>> disc;
    for (std::size_t i = 1; i < d.rings.size(); ++i) zip_rings(d.rings[i - 1], d.rings[i], disc);
    for (const auto& t : disc) {
        s.triangles.push_back(t);
        s.rest.push_back({d.points[t[0]], d.points[t[1]], d.points[t[2]]});
        s.triangles.push_back({bottom[t[0]], bottom[t[2]], bottom[t[1]]});
        s.rest.push_back({d.points[t[0]], d.points[t[2]], d.points[t[1]]});
    }
    return s;
}

//! A closed cylinder of radius r and height h along y, sewn from a rectangle (2πr × h, in
//! `around` × `along` cells) and two discs: every rest shape is its analytic flat piece.
inline SewnShell capped_cylinder(double r, double h, int around, int along, int cap_rings) {
    SewnShell s;
    const double du = 2 * std::numbers::pi * r / around, dy = h / along;
    auto side = [&](int i, int j) { return static_cast<std::uint32_t>(i * around + (j % around)); };
    for (int i = 0; i <= along; ++i)
        for (int j = 0; j < around; ++j) {
            const double t = 2 * std::numbers::pi * j / around;
            s.positions.push_back({r * std::cos(t), -h / 2 + i * dy, r * std::sin(t)});
        }
    for (int i = 0; i < along; ++i)
        for (int j = 0; j < around; ++j) {
            const Vec2 a{j * du, i * dy}, b{j * du, (i + 1) * dy}, c{(j + 1) * du, i * dy}, e{(j + 1) * du, (i + 1) * dy};
            s.triangles.push_back({side(i, j), side(i + 1, j), side(i, j + 1)});
            s.rest.push_back({a, b, c});
            s.triangles.push_back({side(i + 1, j), side(i + 1, j + 1), side(i, j + 1)});
            s.rest.push_back({b, e, c});
        }
    // Caps: disc point (u, v) ↦ (u, ±h/2, v); the outer ring is the side's end ring.
    const Disc d = polar_disc(r, cap_rings, around);
    for (int end = 0; end < 2; ++end) {
        const double y = end == 0 ? -h / 2 : h / 2;
        std::vector<std::uint32_t> id(d.points.size());
        const std::size_t own = d.points.size() - static_cast<std::size_t>(around);
        for (std::size_t i = 0; i < own; ++i) {
            id[i] = static_cast<std::uint32_t>(s.positions.size());
            s.positions.push_back({d.points[i].x, y, d.points[i].y});
        }
        for (int k = 0; k < around; ++k) id[own + static_cast<std::size_t>(k)] = side(end == 0 ? 0 : along, k);
        std::vector<std::array<std::uint32_t, 3>> disc;
        for (std::size_t i = 1; i < d.rings.size(); ++i) zip_rings(d.rings[i - 1], d.rings[i], disc);
        // Counter-clockwise in (x, z) faces −y: right for the bottom cap, reversed for the top.
        for (const auto& t : disc) {
            if (end == 0) {
                s.triangles.push_back({id[t[0]], id[t[1]], id[t[2]]});
                s.rest.push_back({d.points[t[0]], d.points[t[1]], d.points[t[2]]});
            } else {
                s.triangles.push_back({id[t[0]], id[t[2]], id[t[1]]});
                s.rest.push_back({d.points[t[0]], d.points[t[2]], d.points[t[1]]});
            }
        }
    }
    return s;
}

}  // namespace easytoy::test
