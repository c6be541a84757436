// Mesh, validate(), normals, picking and the camera's view-plane mapping.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <set>

#include "core/mesh/faces_under.h"
#include "core/mesh/near_faces.h"
#include "core/mesh/normals.h"
#include "core/mesh/normals_update.h"
#include "core/mesh/pick.h"
#include "core/mesh/symmetry_plane.h"
#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/util/errors.h"
#include "core/view/camera.h"

using namespace easytoy;

namespace {

TriangleSoup tetra(Vec3 o = {}, double s = 1) {
    return {{o, o + Vec3{s, 0, 0}, o + Vec3{0, s, 0}, o + Vec3{0, 0, s}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

TriangleSoup merged(const TriangleSoup& a, const TriangleSoup& b) {
    TriangleSoup s = a;
    const auto off = static_cast<std::uint32_t>(a.vertices.size());
    s.vertices.insert(s.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (auto t : b.triangles) s.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    return s;
}

// A torus as a grid of n × m quads split into triangles: genus 1.
TriangleSoup torus(int n, int m, double R, double r) {
    TriangleSoup s;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double a = 2 * std::numbers::pi * i / n, b = 2 * std::numbers::pi * j / m;
            s.vertices.push_back({(R + r * std::cos(b)) * std::cos(a), r * std::sin(b), (R + r * std::cos(b)) * std::sin(a)});
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % n) * m + (j % m)); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            s.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
            s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
        }
    return s;
}

}  // namespace

TEST(Validate, ClosedTetrahedron) {
    MeshReport r = validate(Mesh::from_soup(tetra()));
    EXPECT_TRUE(r.ok) << r.to_json().dump();
    EXPECT_EQ(r.vertices, 4u);
    EXPECT_EQ(r.faces, 4u);
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.genus, 0);
    EXPECT_NEAR(r.volume, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(r.area, 1.5 + std::sqrt(3.0) / 2, 1e-12);
}

TEST(Validate, FindsEachProblem) {
    TriangleSoup inward = tetra();
    for (auto& t : inward.triangles) std::swap(t[1], t[2]);
    MeshReport r = validate(Mesh::from_soup(inward));
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.closed);
    EXPECT_FALSE(r.outward);
    EXPECT_NEAR(r.volume, -1.0 / 6.0, 1e-15);

    TriangleSoup open = tetra();
    open.triangles.pop_back();
    r = validate(Mesh::from_soup(open));
    EXPECT_FALSE(r.closed);
    EXPECT_EQ(r.border_edges, 3u);
    EXPECT_EQ(r.boundary_loops, 1u);

    r = validate(Mesh::from_soup(merged(tetra(), tetra({5, 0, 0}))));
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.components, 2u);

    // Two overlapping solids are two parts, not one broken solid.
    r = validate(Mesh::from_soup(merged(tetra(), tetra({0.2, 0.2, 0.2}))));
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.self_intersections, 0u);
    EXPECT_GT(r.overlapping_faces, 0u);

    // A torus whose tube is fatter than its ring passes through itself.
    r = validate(Mesh::from_soup(torus(24, 12, 3, 5)));
    EXPECT_FALSE(r.ok);
    EXPECT_GT(r.self_intersections, 0u);

    TriangleSoup flat = tetra();
    flat.vertices[3] = {0.5, 0, 0};  // on the edge 0–1: faces using it are degenerate
    r = validate(Mesh::from_soup(flat));
    EXPECT_GT(r.degenerate_faces, 0u);
    EXPECT_FALSE(r.ok);

    r = validate(Mesh::from_soup(torus(24, 12, 10, 3)));
    EXPECT_TRUE(r.ok) << r.to_json().dump();
    EXPECT_EQ(r.genus, 1);
    EXPECT_EQ(r.components, 1u);

    EXPECT_FALSE(validate(Mesh{}).ok);
}

TEST(Mesh, FromSoupRefusesNonManifoldTriangles) {
    TriangleSoup s = tetra();
    s.triangles.push_back({0, 1, 2});  // an edge used three times
    EXPECT_THROW(Mesh::from_soup(s), TopologyError);
    TriangleSoup bad = tetra();
    bad.triangles[0] = {0, 1, 9};
    EXPECT_THROW(Mesh::from_soup(bad), TopologyError);
}

TEST(Mesh, SoupRoundTripAndTransform) {
    const TriangleSoup s = torus(16, 8, 10, 3);
    Mesh m = Mesh::from_soup(s);
    const TriangleSoup back = m.to_soup();
    EXPECT_EQ(back.vertices, s.vertices);
    EXPECT_EQ(back.triangles, s.triangles);
    m.transform(Affine::scaling({-2, 1, 1}));  // a mirror stays outward
    MeshReport r = validate(m);
    EXPECT_TRUE(r.ok);
    EXPECT_NEAR(r.volume, 2 * validate(Mesh::from_soup(s)).volume, 1e-9);
}

TEST(Normals, SphereNormalsAreRadial) {
    Mesh m = make_primitive(PrimitiveShape::Sphere, {}, {20, 20, 20}, {.edge_mm = 1.5});
    auto n = vertex_normals(m);
    for (VertexId v : m.surface().vertices()) EXPECT_GT(dot(n[v.idx()], normalized(m.position(v))), 0.995);
    for (FaceId f : m.surface().faces()) EXPECT_GT(dot(face_normal(m, f), normalized(m.position(m.corners(f)[0]))), 0.95);
}

// The window's live previews upload only what a drag changed (issue 25): the normals brought up
// to date after a few vertices moved must be the whole mesh's again, to the bit, and only the
// moved vertices with their neighbours (the corners of their faces) are recomputed.
TEST(Normals, UpdateAfterAMoveGivesTheWholeMeshsNormalsBitForBit) {
    Mesh m = make_primitive(PrimitiveShape::Sphere, {}, {60, 60, 60}, {.edge_mm = 4});
    std::vector<Vec3> normals = vertex_normals(m);
    const SurfaceMesh& sm = m.surface();
    std::vector<VertexId> moved;
    for (VertexId v : sm.vertices()) {
        const Vec3 p = m.position(v);
        if (p.z > 20) {
            moved.push_back(v);
            m.set_position(v, p + Vec3{0.3 * p.y, 0, 0.05 * (p.z - 20) * (p.z - 20)});
        }
    }
    ASSERT_GT(moved.size(), 10u);
    moved.push_back(moved.front());  // a repeat changes nothing
    std::vector<std::uint32_t> changed, faces;
    update_vertex_normals(m, moved, normals, changed, &faces);
    const std::vector<Vec3> whole = vertex_normals(m);
    for (VertexId v : sm.vertices()) {
        const Vec3 a = normals[v.idx()], b = whole[v.idx()];
        ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << "vertex " << v.idx();
    }
    // Changed: the moved vertices and every neighbour of one; faces: those with a changed corner.
    std::set<std::uint32_t> expect_v, expect_f;
    for (VertexId v : moved) {
        expect_v.insert(std::uint32_t(v.idx()));
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm)) expect_v.insert(std::uint32_t(w.idx()));
    }
    for (std::uint32_t v : expect_v) {
        for (FaceId f : CGAL::faces_around_target(sm.halfedge(VertexId(v)), sm)) expect_f.insert(std::uint32_t(f.idx()));
    }
    EXPECT_EQ(changed, std::vector<std::uint32_t>(expect_v.begin(), expect_v.end()));
    EXPECT_EQ(faces, std::vector<std::uint32_t>(expect_f.begin(), expect_f.end()));
    EXPECT_LT(changed.size(), sm.num_vertices() / 2);
}

TEST(Camera, PresetsMatchTheRecipeConvention) {
    auto frame = [](ViewPreset p) {
        Camera c;
        c.preset = p;
        return std::array<Vec3, 3>{c.u_axis(), c.v_axis(), c.w_axis()};
    };
    using A = std::array<Vec3, 3>;
    EXPECT_EQ(frame(ViewPreset::Front), (A{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}));
    EXPECT_EQ(frame(ViewPreset::Back), (A{Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, -1}}));
    EXPECT_EQ(frame(ViewPreset::Right), (A{Vec3{0, 0, -1}, Vec3{0, 1, 0}, Vec3{1, 0, 0}}));
    EXPECT_EQ(frame(ViewPreset::Left), (A{Vec3{0, 0, 1}, Vec3{0, 1, 0}, Vec3{-1, 0, 0}}));
    EXPECT_EQ(frame(ViewPreset::Top), (A{Vec3{1, 0, 0}, Vec3{0, 0, -1}, Vec3{0, 1, 0}}));
    EXPECT_EQ(frame(ViewPreset::Bottom), (A{Vec3{1, 0, 0}, Vec3{0, 0, 1}, Vec3{0, -1, 0}}));
}

TEST(Camera, YawAndPitchTurnTheFrame) {
    Camera yawed;
    yawed.yaw_deg = 90;  // from the front, turning 90° about y is the right view
    Camera right;
    right.preset = ViewPreset::Right;
    Camera pitched;
    pitched.pitch_deg = 90;  // rising 90° over the front view looks down: the top view
    Camera top;
    top.preset = ViewPreset::Top;
    for (auto [a, b] : {std::pair{yawed, right}, std::pair{pitched, top}}) {
        EXPECT_LT(norm(a.u_axis() - b.u_axis()), 1e-15);
        EXPECT_LT(norm(a.v_axis() - b.v_axis()), 1e-15);
        EXPECT_LT(norm(a.w_axis() - b.w_axis()), 1e-15);
    }
}

TEST(Camera, ViewPlaneMappingIsExactAndInvertible) {
    Camera c;
    c.preset = ViewPreset::Left;
    c.yaw_deg = 23;
    c.pitch_deg = -11;
    c.target = {3, 4, 5};
    const Vec2 uv{12.5, -7.25};
    const Vec3 p = c.to_world(uv, 6.0);
    const Vec2 back = c.to_view(p);
    EXPECT_NEAR(back.x, uv.x, 1e-12);
    EXPECT_NEAR(back.y, uv.y, 1e-12);
    EXPECT_NEAR(c.depth(p), 6.0, 1e-12);
    EXPECT_EQ(Camera::from_json(c.to_json()), c);
    EXPECT_THROW(parse_view_preset("side"), InvalidInput);
}

TEST(Pick, FindsTheNearestVisiblePoint) {
    Mesh sphere = make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, {.edge_mm = 1});
    MeshPicker picker(sphere, Affine::translation({0, 0, 100}));
    Camera front;
    auto hit = picker.first_hit(front.ray({10, 5}));
    ASSERT_TRUE(hit);
    // The front of the sphere, not the back: z = 100 + sqrt(r² − u² − v²) up to the facets.
    EXPECT_NEAR(hit->point.z, 100 + std::sqrt(400.0 - 125.0), 0.05);
    EXPECT_NEAR(hit->point.x, 10, 1e-9);
    EXPECT_NEAR(hit->barycentric.x + hit->barycentric.y + hit->barycentric.z, 1.0, 1e-12);
    Camera back;
    back.preset = ViewPreset::Back;
    auto hit2 = picker.first_hit(back.ray({0, 0}));
    ASSERT_TRUE(hit2);
    EXPECT_NEAR(hit2->point.z, 80, 0.05);
    EXPECT_FALSE(picker.first_hit(front.ray({30, 0})));
    SurfaceHit near = picker.closest_point({0, 0, 200});
    EXPECT_NEAR(near.point.z, 120, 0.05);  // a facet near the pole
    EXPECT_LE(near.point.z, 120 + 1e-9);
}

// The one-ray scan (no tree) finds what the tree finds: the same exact-sphere answers as above,
// and the same face and point for rays through a grid that covers the sphere and misses it.
TEST(Pick, OneRayScanAgreesWithTheTree) {
    const Mesh sphere = make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, {.edge_mm = 1});
    const Affine place = Affine::translation({0, 0, 100});
    const MeshPicker picker(sphere, place);
    Camera front;
    auto hit = first_hit(sphere, place, front.ray({10, 5}));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->point.z, 100 + std::sqrt(400.0 - 125.0), 0.05);
    EXPECT_NEAR(hit->point.x, 10, 1e-9);
    const Vec3 w = hit->barycentric;
    EXPECT_NEAR(w.x + w.y + w.z, 1.0, 1e-12);
    // The barycentric weights give the point back from the face's corners.
    const auto c = sphere.corners(hit->face);
    const Vec3 back_point = place.apply(w.x * sphere.position(c[0]) + w.y * sphere.position(c[1]) +
                                        w.z * sphere.position(c[2]));
    EXPECT_NEAR(norm(back_point - hit->point), 0, 1e-9);
    EXPECT_FALSE(first_hit(sphere, place, front.ray({30, 0})));
    Camera behind;
    behind.preset = ViewPreset::Back;
    auto far = first_hit(sphere, place, behind.ray({0, 0}));
    ASSERT_TRUE(far);
    EXPECT_NEAR(far->point.z, 80, 0.05);
    int hits = 0;
    for (double u = -22; u <= 22; u += 1.37)
        for (double v = -22; v <= 22; v += 1.91) {
            const Ray ray = front.ray({u, v});
            const auto a = first_hit(sphere, place, ray);
            const auto b = picker.first_hit(ray);
            ASSERT_EQ(a.has_value(), b.has_value()) << u << ", " << v;
            if (!a) continue;
            ++hits;
            EXPECT_NEAR(a->distance, b->distance, 1e-9);
            EXPECT_NEAR(norm(a->point - b->point), 0, 1e-9);
        }
    // The grid's points within the silhouette (radius 20): about π·20² / (1.37·1.91) of them.
    EXPECT_NEAR(hits, std::numbers::pi * 400 / (1.37 * 1.91), 25);
}

// The faces near a few points: every face with a corner within the radius, and the face the full
// tree finds closest to each point, are among them; faces far away are not.
TEST(NearFaces, CoversEveryFaceWithinTheRadius) {
    const Mesh sphere = make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, {.edge_mm = 1});
    const std::vector<Vec3> points{{20.3, 0, 0}, {0, -19.5, 0.2}, {0, 0, 20}, {3, 4, 5}};
    const double radius = 1.5;
    const std::vector<FaceId> near = faces_near_points(sphere, points, radius);
    std::set<FaceId> in(near.begin(), near.end());
    const MeshPicker all(sphere);
    for (Vec3 p : points) {
        const SurfaceHit hit = all.closest_point(p);
        if (hit.distance <= radius) {
            EXPECT_TRUE(in.count(hit.face)) << p.x << " " << p.y << " " << p.z;
        }
    }
    std::size_t corner_near = 0, far = 0;
    for (FaceId f : sphere.surface().faces()) {
        double closest_corner = 1e9;
        for (VertexId v : sphere.corners(f))
            for (Vec3 p : points) closest_corner = std::min(closest_corner, norm(sphere.position(v) - p));
        if (closest_corner <= radius) {
            ++corner_near;
            EXPECT_TRUE(in.count(f));
        }
        // Cells of side r, a point's 3×3×3 block, faces of ~1 mm: nothing beyond 2√3·r + 1 mm.
        if (closest_corner > 2 * std::sqrt(3.0) * radius + 1 && in.count(f)) ++far;
    }
    EXPECT_GT(corner_near, 20u);
    EXPECT_EQ(far, 0u);
    EXPECT_LT(near.size(), sphere.num_faces() / 10);
    // (3, 4, 5) is inside the ball, 12.9 mm from the surface: it adds nothing.
    EXPECT_TRUE(faces_near_points(sphere, std::vector<Vec3>{{3, 4, 5}}, radius).empty());
    EXPECT_TRUE(faces_near_points(sphere, points, 0).empty());
    EXPECT_TRUE(faces_near_points(sphere, {}, radius).empty());
}

// symmetry_plane.h: the planes a mesh is symmetric about, found from its own vertices.
TEST(SymmetryPlane, FindsThePlanesOfSymmetricShapesAndNotOthers) {
    // A sphere centred at x = 10 is symmetric about x = 10, y = 0 and z = 0.
    const Mesh ball = make_primitive(PrimitiveShape::Sphere, {10, 0, 0}, {40, 40, 40}, {.edge_mm = 2});
    const std::vector<SymmetryPlane> planes = find_symmetry_planes(ball);
    ASSERT_EQ(planes.size(), 3u);
    for (const SymmetryPlane& p : planes) {
        EXPECT_NEAR(p.offset, p.axis == 0 ? 10.0 : 0.0, 0.5) << "axis " << p.axis;
        EXPECT_GE(p.fraction, 0.95);
    }
    // A cone stands along y with its apex up: symmetric about x = 0 and z = 0, never about a
    // plane across y.
    const Mesh cone = make_primitive(PrimitiveShape::Cone, {0, 0, 0}, {40, 60, 40}, {.edge_mm = 2});
    for (const SymmetryPlane& p : find_symmetry_planes(cone)) EXPECT_NE(p.axis, 1) << "offset " << p.offset;
    EXPECT_EQ(find_symmetry_planes(cone).size(), 2u);
    // The mirror image of a point.
    const SymmetryPlane x10{0, 10, 1};
    EXPECT_EQ(x10.mirror({13, 2, 3}), (Vec3{7, 2, 3}));
    EXPECT_FALSE(find_symmetry_plane(Mesh{}).has_value());
}

// A picker over only the faces under a stroke's box (a turned view, a placed mesh) casts every
// ray through the box to the point the one-ray scan of the whole mesh finds, and the box holds
// only faces whose projection comes near it.
TEST(Pick, FacesUnderAStrokeHitWhatTheWholeMeshHits) {
    const Mesh sphere = make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, {.edge_mm = 1});
    const Affine place = Affine::translation({3, -2, 100}).compose(Affine::rotation_deg({10, 30, 0}));
    Camera view;
    view.yaw_deg = 35;
    view.pitch_deg = -20;
    view.target = {3, -2, 100};
    const std::vector<Vec2> stroke{{-6, 2}, {4, 9}, {11, -3}};
    const std::vector<FaceId> under = faces_under_points(sphere, place, view, stroke, 0);
    EXPECT_GT(under.size(), 50u);
    EXPECT_LT(under.size(), sphere.num_faces() / 4);
    for (FaceId f : under) {
        // Some corner projects within the box's reach (a face is at most ~1.5 mm across).
        double nearest = 1e9;
        for (VertexId v : sphere.corners(f)) {
            const Vec2 p = view.to_view(place.apply(sphere.position(v)));
            nearest = std::min(nearest, std::max({-6 - p.x, p.x - 11, -3 - p.y, p.y - 9, 0.0}));
        }
        EXPECT_LT(nearest, 2.0);
    }
    const MeshPicker part(sphere, under, place), whole(sphere, place);
    int hits = 0;
    for (double u = -6; u <= 11; u += 0.53)
        for (double v = -3; v <= 9; v += 0.61) {
            const Ray ray = view.ray({u, v});
            const auto scan = first_hit(sphere, place, ray);
            const auto a = whole.first_hit(ray);
            const auto b = part.first_hit(ray);
            ASSERT_EQ(a.has_value(), b.has_value()) << u << ", " << v;
            ASSERT_EQ(scan.has_value(), b.has_value()) << u << ", " << v;
            if (!a) continue;
            ++hits;
            EXPECT_NEAR(norm(a->point - b->point), 0, 1e-9);
            // The scan solves the ray's equation another way: the same point to rounding at the
            // ray's 1e5 mm start.
            EXPECT_NEAR(norm(scan->point - b->point), 0, 1e-5);
        }
    EXPECT_GT(hits, 500);
    EXPECT_TRUE(faces_under_points(sphere, place, view, {}, 1).empty());
}
