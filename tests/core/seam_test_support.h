// tests/core/seam_test_support.h — shapes, anchors and measurements for the seam tests: anchors
// are made by casting rays through the analytic shapes' centres (so they lie exactly on known
// planes), areas and lengths are summed directly from the triangles.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/mesh/normals.h"
#include "core/mesh/pick.h"
#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/pattern/seam_cut.h"

namespace easytoy::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double R = 50;  // sphere radius, mm

inline const Mesh& sphere() {
    static const Mesh m = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {2 * R, 2 * R, 2 * R});
    return m;
}

inline double mesh_area(const Mesh& m) {
    double a = 0;
    for (FaceId f : m.surface().faces()) a += face_area(m, f);
    return a;
}

using easytoy::patch_area;  // pattern/seam_cut.h

inline double loop_length(const Patch& p, const std::vector<std::uint32_t>& loop) {
    double l = 0;
    for (std::size_t i = 0; i < loop.size(); ++i)
        l += norm(p.positions[loop[(i + 1) % loop.size()]] - p.positions[loop[i]]);
    return l;
}

inline double boundary_length(const Patch& p) {
    double l = 0;
    for (const auto& loop : p.boundary_loops) l += loop_length(p, loop);
    return l;
}

// The outline seam along `path` (outline_seam's silhouette loop).
inline Seam outline_along(std::vector<SurfaceAnchor> path, const std::string& id = "O") {
    Seam s;
    s.id = id;
    s.closed = true;
    s.outline = true;
    s.path = std::move(path);
    return s;
}

// The anchor where the ray from `origin` along `dir` first meets the mesh, with the given normal
// (the analytic surface's). On a ray through the sphere's centre, the point lies exactly on every
// plane through the centre that contains the ray.
inline SurfaceAnchor ray_anchor(const MeshPicker& picker, Vec3 origin, Vec3 dir, Vec3 normal) {
    const auto hit = picker.first_hit(Ray{origin, normalized(dir)});
    EXPECT_TRUE(hit.has_value());
    SurfaceAnchor a;
    a.face = static_cast<std::uint32_t>(hit->face.idx());
    a.barycentric = hit->barycentric;
    a.point = hit->point;
    a.normal = normalized(normal);
    return a;
}

// A point of the sphere at latitude `lat` and longitude `lon` (degrees; y up), cast from outside.
inline Vec3 direction(double lat_deg, double lon_deg) {
    const double la = lat_deg * kPi / 180, lo = lon_deg * kPi / 180;
    return {std::cos(la) * std::cos(lo), std::sin(la), std::cos(la) * std::sin(lo)};
}
inline SurfaceAnchor sphere_anchor(const MeshPicker& picker, double lat_deg, double lon_deg) {
    const Vec3 d = direction(lat_deg, lon_deg);
    return ray_anchor(picker, 2 * R * d, -d, d);
}

// A closed ring of `n` anchors at latitude `lat_deg`, starting at longitude 7.3° (off the
// sphere's own meridians).
inline Seam ring(const MeshPicker& picker, double lat_deg, const std::string& id, int n = 24) {
    Seam s;
    s.id = id;
    s.closed = true;
    for (int k = 0; k < n; ++k) s.path.push_back(sphere_anchor(picker, lat_deg, 360.0 * k / n + 7.3));
    return s;
}

inline Seam equator(const MeshPicker& picker, int n = 12) {
    Seam s;
    s.id = std::string("E");
    s.closed = true;
    for (int k = 0; k < n; ++k) s.path.push_back(sphere_anchor(picker, 0, 360.0 * k / n));
    return s;
}

inline Seam meridian(const MeshPicker& picker, double lon_deg, const std::string& id) {
    Seam s;
    s.id = id;
    s.path.push_back(sphere_anchor(picker, 90, 0));
    for (double lat : {60.0, 30.0, 0.0, -30.0, -60.0}) s.path.push_back(sphere_anchor(picker, lat, lon_deg));
    s.path.push_back(sphere_anchor(picker, -90, 0));
    return s;
}

inline void expect_valid_cut(const Mesh& input, const SeamCut& cut) {
    const MeshReport r = validate(cut.mesh);
    EXPECT_TRUE(r.ok) << (r.problems.empty() ? "" : r.problems.front());
    // Splitting faces keeps the area exactly; only vertices moved onto a seam or an anchor (by at
    // most 5 % of an edge, along an edge or within their face's plane, so that no sliver is left
    // on a seam) and edges under 20 % of the mean welded on the seams change it: each by less
    // than its star's area times the move's share of an edge times the bend between its faces,
    // under 1e-3 of the whole on these meshes (spot, 5,856 coarse faces: 2e-4).
    EXPECT_NEAR(mesh_area(cut.mesh), mesh_area(input), 1e-3 * mesh_area(input));
    double patches = 0;
    for (const Patch& p : cut.patches) patches += patch_area(p);
    EXPECT_NEAR(patches, mesh_area(cut.mesh), 1e-9 * mesh_area(input));
    // No slivers: every triangle's smallest height is above 1e-5 of the mean edge length.
    double edge_sum = 0;
    std::size_t edges = 0;
    for (EdgeId e : input.surface().edges()) {
        edge_sum += norm(input.position(input.surface().vertex(e, 0)) - input.position(input.surface().vertex(e, 1)));
        ++edges;
    }
    const double mean_edge = edge_sum / static_cast<double>(edges);
    double min_height = std::numeric_limits<double>::infinity();
    for (FaceId f : cut.mesh.surface().faces()) {
        const auto c = cut.mesh.corners(f);
        const Vec3 p[3] = {cut.mesh.position(c[0]), cut.mesh.position(c[1]), cut.mesh.position(c[2])};
        const double area2 = norm(cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k) min_height = std::min(min_height, area2 / norm(p[(k + 1) % 3] - p[k]));
    }
    EXPECT_GT(min_height, 1e-5 * mean_edge);
    EXPECT_EQ(cut.patch_of_face.size(), cut.mesh.num_faces());
    EXPECT_EQ(cut.original_face.size(), cut.mesh.num_faces());
    EXPECT_EQ(cut.edge_seam.size(), cut.mesh.num_edges());
    for (const Patch& p : cut.patches) {
        EXPECT_EQ(p.source_vertex.size(), p.positions.size());
        EXPECT_EQ(p.source_face.size(), p.triangles.size());
        ASSERT_EQ(p.boundary_seam.size(), p.boundary_loops.size());
        for (std::size_t l = 0; l < p.boundary_loops.size(); ++l)
            EXPECT_EQ(p.boundary_seam[l].size(), p.boundary_loops[l].size());
    }
}

// A torus of nu × nv vertices, radii 60 (ring) and 25 (tube), ring in the xz plane.
inline Mesh torus(int nu, int nv) {
    TriangleSoup s;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double a = 2 * kPi * i / nu, b = 2 * kPi * j / nv;
            s.vertices.push_back({(60 + 25 * std::cos(b)) * std::cos(a), 25 * std::sin(b), (60 + 25 * std::cos(b)) * std::sin(a)});
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            s.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
            s.triangles.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
        }
    return Mesh::from_soup(s);
}

// The anchor at a vertex: a face around it, weight 1 on its corner.
inline SurfaceAnchor vertex_anchor(const Mesh& m, VertexId v, Vec3 normal) {
    const SurfaceMesh& sm = m.surface();
    const FaceId f = sm.face(sm.halfedge(v));
    const auto c = m.corners(f);
    SurfaceAnchor a;
    a.face = static_cast<std::uint32_t>(f.idx());
    a.barycentric = {c[0] == v ? 1.0 : 0.0, c[1] == v ? 1.0 : 0.0, c[2] == v ? 1.0 : 0.0};
    a.point = m.position(v);
    a.normal = normalized(normal);
    return a;
}

}  // namespace easytoy::test
