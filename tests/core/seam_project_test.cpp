// Seams on the surface: strokes projected onto the visible surface (ends snapped to existing
// seams, anchors in the object's own frame) and the silhouette seam. Expected values come from
// the analytic shapes: a sphere of radius R has great circles of length 2πR and a spherical cap
// of angular radius α has area 2πR²(1 − cos α); a closed genus-0 surface is cut into two disks by
// any simple closed curve; a plane cuts a sphere in a circle.
#include <gtest/gtest.h>

#include <filesystem>

#include "seam_test_support.h"
#include "core/mesh/io.h"
#include "core/ops/cut.h"
#include "core/pattern/seam_project.h"
#include "core/util/errors.h"

using namespace easytoy;
using namespace easytoy::test;

TEST(SeamProject, StrokeAcrossTheFrontLandsOnTheVisibleSurface) {
    const Camera front;
    const std::vector<Vec2> stroke{{-80, 10}, {80, 10}};
    const auto path = project_seam(sphere(), {}, front, stroke, false, 2.0);
    // The line v = 10 meets the sphere's outline at |u| = sqrt(R² − 10²) ≈ 48.99 mm.
    ASSERT_GE(path.size(), 45u);
    for (const SurfaceAnchor& a : path) {
        EXPECT_GT(a.point.z, 0);  // the visible (front) side
        EXPECT_NEAR(a.point.y, 10, 1e-6);
        EXPECT_LE(norm(a.point), R + 1e-9);
        EXPECT_GT(norm(a.point), 0.99 * R);
        EXPECT_GT(dot(a.normal, normalized(a.point)), 0.95);
        EXPECT_LT(a.face, sphere().num_faces());
    }
    // Samples every 2 mm on the view plane; near the outline, where the surface turns away,
    // halved until consecutive surface points are at most 3 spacings apart.
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
        const double dx = path[i].point.x - path[i - 1].point.x;
        if (std::abs(path[i].point.x) < 40 && std::abs(path[i - 1].point.x) < 40) {
            EXPECT_NEAR(dx, 2.0, 1e-6);
        }
        EXPECT_GT(dx, 0);
        EXPECT_LE(dx, 2.0 + 1e-6);
        EXPECT_LE(norm(path[i].point - path[i - 1].point), 6.0 + 1e-9);
    }
    EXPECT_THROW(project_seam(sphere(), {}, front, std::vector<Vec2>{{100, 100}, {120, 100}}, false, 2.0), InvalidInput);
    EXPECT_THROW(project_seam(sphere(), {}, front, std::vector<Vec2>{}, false, 2.0), InvalidInput);
    EXPECT_THROW(project_seam(sphere(), {}, front, stroke, false, 0.0), InvalidInput);
    // A closed stroke that leaves the surface is refused.
    std::vector<Vec2> big;
    for (int k = 0; k < 36; ++k) big.push_back({70 * std::cos(2 * kPi * k / 36), 70 * std::sin(2 * kPi * k / 36)});
    EXPECT_THROW(project_seam(sphere(), {}, front, big, true, 2.0), InvalidInput);
}

TEST(SeamProject, ClosedStrokeCutsASphericalCap) {
    // The object is moved to (10, 5, 0) in the world; the circle of radius 20 around its centre
    // on the view plane bounds a cap of angular radius α, sin α = 20/R: area 2πR²(1 − cos α).
    const Affine to_world = Affine::translation({10, 5, 0});
    const Camera front;
    std::vector<Vec2> circle;
    for (int k = 0; k < 64; ++k) circle.push_back({10 + 20 * std::cos(2 * kPi * k / 64), 5 + 20 * std::sin(2 * kPi * k / 64)});
    Seam s;
    s.id = "C";
    s.closed = true;
    s.points = circle;
    s.path = project_seam(sphere(), to_world, front, circle, true, 3.0);
    // Samples lie on the 64-gon's sides: between its inradius and its circumradius.
    for (const SurfaceAnchor& a : s.path) {
        EXPECT_GE(std::hypot(a.point.x, a.point.y), 20 * std::cos(kPi / 64) - 1e-6);
        EXPECT_LE(std::hypot(a.point.x, a.point.y), 20 + 1e-6);
    }
    const SeamCut cut = cut_along_seams(sphere(), {s});
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    const double cap = 2 * kPi * R * R * (1 - std::sqrt(1 - 0.16));
    const double a0 = patch_area(cut.patches[0]), a1 = patch_area(cut.patches[1]);
    EXPECT_NEAR(std::min(a0, a1), cap, 0.02 * cap);
    for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
}

TEST(SeamProject, StrokeEndsSnapToExistingSeamEnds) {
    const Camera front;
    Seam first;
    first.id = "A";
    first.path = project_seam(sphere(), {}, front, std::vector<Vec2>{{-20, 0}, {20, 0}}, false, 2.0);
    const std::vector<Seam> seams{first};
    std::vector<Vec2> stroke{{20.4, 0.3}, {20, 30}, {-19.2, 0.5}};
    const SeamEndSnap snap = snap_to_seam_ends(stroke, seams, front, {}, 1.0);
    ASSERT_TRUE(snap.start && snap.end);
    EXPECT_EQ(*snap.start, first.path.back());
    EXPECT_EQ(*snap.end, first.path.front());
    EXPECT_EQ(snap.start_seam, 0);
    EXPECT_NEAR(stroke.front().x, first.path.back().point.x, 1e-12);
    EXPECT_NEAR(stroke.front().y, first.path.back().point.y, 1e-12);
    EXPECT_NEAR(stroke.back().x, first.path.front().point.x, 1e-12);
    // A point 5 mm away is not snapped.
    std::vector<Vec2> far{{25, 0}, {25, 30}};
    const SeamEndSnap none = snap_to_seam_ends(far, seams, front, {}, 1.0);
    EXPECT_FALSE(none.start || none.end);
    EXPECT_EQ(far.front(), (Vec2{25, 0}));
    // The snapped loop closes: both seams share their end vertices and cut a disk off.
    Seam second;
    second.id = "B";
    second.path = project_seam(sphere(), {}, front, stroke, false, 2.0);
    attach_snapped_ends(second.path, snap);
    const SeamCut cut = cut_along_seams(sphere(), {first, second});
    expect_valid_cut(sphere(), cut);
    EXPECT_EQ(cut.patches.size(), 2u);
}

TEST(SeamOutline, SphereSeenFromTheFrontSplitsAlongTheGreatCircleZ0) {
    const Camera front;  // looks along −z
    const auto path = outline_seam(sphere(), {}, front);
    ASSERT_GE(path.size(), 60u);
    double length = 0, max_gap = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const Vec3 p = path[i].point, q = path[(i + 1) % path.size()].point;
        // The crossing of the normals' zero set lies near the plane z = 0 (vertex normals are
        // radial up to the tessellation) and on an edge, inside the sphere by at most its sag.
        EXPECT_NEAR(p.z, 0, 0.02 * R);
        EXPECT_LE(norm(p), R + 1e-9);
        EXPECT_GT(norm(p), 0.995 * R);
        length += norm(q - p);
        max_gap = std::max(max_gap, norm(q - p));
    }
    EXPECT_NEAR(length, 2 * kPi * R, 0.03 * 2 * kPi * R);
    EXPECT_LT(max_gap, 0.1 * R);
    // Counter-clockwise seen from the front.
    double area = 0;
    for (std::size_t i = 0; i < path.size(); ++i) area += cross(Vec2{path[i].point.x, path[i].point.y},
                                                               Vec2{path[(i + 1) % path.size()].point.x, path[(i + 1) % path.size()].point.y});
    EXPECT_GT(area, 0);
    const Seam s = outline_along(path);
    const SeamCut cut = cut_along_seams(sphere(), {s});
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        EXPECT_NEAR(patch_area(cut.patches[i]), 2 * kPi * R * R, 0.04 * 2 * kPi * R * R);
    }
    // A rotated object: its silhouette from the front is still the great circle facing the view.
    const Affine turn = Affine::rotation_deg({0, 90, 0});
    const auto turned = outline_seam(sphere(), turn, front);
    for (const SurfaceAnchor& a : turned) EXPECT_NEAR(turn.apply(a.point).z, 0, 0.02 * R);
}

TEST(SeamOutline, AFlatBaseSeenEdgeOnIsCrossedStraightThroughItsMiddle) {
    // The sphere cut flat at y = −0.6 R (a base of radius 0.8 R), seen from the front: the base's
    // normals are all perpendicular to the view, so the silhouette is not defined there by the
    // normals alone. It must cross the base along its diameter in the plane z = 0 (the object's
    // middle in depth), not zig-zag across it. Its length is then the great circle's arc above
    // the base, 2πR (1 − 2·acos(0.6)/2π), plus the base's diameter 1.6 R.
    const double base_y = -0.6 * R;
    const Mesh s = make_primitive(PrimitiveShape::Sphere, {}, {2 * R, 2 * R, 2 * R}, {.edge_mm = 2.5});
    const Mesh cut_flat = cut(s, Affine{}, {{-2 * R, base_y}, {2 * R, base_y}}).left;  // above the stroke
    ASSERT_NEAR(cut_flat.bounds().first.y, base_y, 1e-9);
    const auto path = outline_seam(cut_flat, {}, Camera{});
    double length = 0, on_base = 0;
    int base_anchors = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const Vec3 p = path[i].point, q = path[(i + 1) % path.size()].point;
        length += norm(q - p);
        if (std::abs(p.y - base_y) < 1e-6) {
            ++base_anchors;
            // Within an edge (2.5 mm) of the rim, the rim's own normals (half the side's) pull
            // the crossing aside by up to that edge; inside, it is the plane z = 0.
            const bool inside = std::hypot(p.x, p.z) < 0.8 * R - 2 * 2.5;
            EXPECT_NEAR(p.z, 0, inside ? 0.1 : 2.5) << "anchor " << i << " on the base at x = " << p.x;
            if (std::abs(q.y - base_y) < 1e-6) on_base += norm(q - p);
        }
    }
    EXPECT_GE(base_anchors, 10);
    EXPECT_NEAR(on_base, 1.6 * R, 0.03 * 1.6 * R);
    const double expected = 2 * kPi * R * (1 - std::acos(0.6) / kPi) + 1.6 * R;
    EXPECT_NEAR(length, expected, 0.02 * expected);
    // Cut along it, the halves are mirror images (the object is symmetric about z = 0).
    const Seam o = outline_along(path);
    const SeamCut halves = cut_along_seams(cut_flat, {o});
    expect_valid_cut(cut_flat, halves);
    ASSERT_EQ(halves.patches.size(), 2u);
    const double a0 = patch_area(halves.patches[0]), a1 = patch_area(halves.patches[1]);
    EXPECT_NEAR(a0, a1, 0.01 * a0);
    for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(halves.topology[i].is_disk) << halves.topology[i].message;
}

TEST(SeamOutline, SpotFromEverySideSplitsIntoTwoDisks) {
    // Spot is a closed surface of genus 0: any simple closed curve on it bounds a disk on each
    // side (Jordan–Schoenflies), so the silhouette loop cuts it into exactly two disks.
    const Mesh spot = read_mesh(std::filesystem::path(EASYTOY_TESTDATA) / "spot.obj").mesh;
    ASSERT_EQ(validate(spot).genus, 0);
    for (ViewPreset preset : {ViewPreset::Front, ViewPreset::Right, ViewPreset::Top}) {
        Camera view;
        view.preset = preset;
        const Seam s = outline_along(outline_seam(spot, {}, view));
        const SeamCut cut = cut_along_seams(spot, {s});
        expect_valid_cut(spot, cut);
        ASSERT_EQ(cut.patches.size(), 2u) << to_string(preset);
        for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
    }
}

TEST(SeamProject, StrokeOverSpotCutsAClosedLoopIntoTwoDisks) {
    const Mesh spot = read_mesh(std::filesystem::path(EASYTOY_TESTDATA) / "spot.obj").mesh;
    const auto [lo, hi] = spot.bounds();
    const Vec3 c = 0.5 * (lo + hi);
    const double r = 0.07 * norm(hi - lo);  // a loop on the flank
    Camera right;
    right.preset = ViewPreset::Right;
    right.target = c;
    std::vector<Vec2> circle;
    for (int k = 0; k < 40; ++k) circle.push_back({r * std::cos(2 * kPi * k / 40), r * std::sin(2 * kPi * k / 40)});
    Seam s;
    s.id = "L";
    s.closed = true;
    s.path = project_seam(spot, {}, right, circle, true, 0.02 * r);
    const SeamCut cut = cut_along_seams(spot, {s});
    expect_valid_cut(spot, cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
}

TEST(SeamOutline, TorusFromTheTopTakesTheOuterOfItsTwoLoops) {
    // Seen along y, dot(n, y) = 0 on the torus's outer equator (radius 60 + 25) and inner one
    // (60 − 25): the longer, outer loop is the outline. Cut along it alone the torus is a tube.
    const Mesh t = torus(90, 40);
    Camera top;
    top.preset = ViewPreset::Top;
    const auto path = outline_seam(t, {}, top);
    double length = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        EXPECT_NEAR(std::hypot(path[i].point.x, path[i].point.z), 85, 0.5);
        EXPECT_NEAR(path[i].point.y, 0, 0.5);
        length += norm(path[(i + 1) % path.size()].point - path[i].point);
    }
    EXPECT_NEAR(length, 2 * kPi * 85, 0.01 * 2 * kPi * 85);
    const Seam s = outline_along(path);
    const SeamCut cut = cut_along_seams(t, {s});
    expect_valid_cut(t, cut);
    ASSERT_EQ(cut.patches.size(), 1u);
    EXPECT_NE(cut.topology[0].message.find("is a tube"), std::string::npos) << cut.topology[0].message;
}

TEST(SeamProject, AnchorsAreObjectLocalForATurnedObject) {
    const Affine turn = Affine::translation({0, 0, -30}).compose(Affine::rotation_deg({0, 90, 0}));
    const Camera front;
    const std::vector<Vec2> stroke{{-30, -20}, {30, -20}};
    const auto path = project_seam(sphere(), turn, front, stroke, false, 5.0);
    ASSERT_GE(path.size(), 12u);
    for (const SurfaceAnchor& a : path) {
        const Vec3 w = turn.apply(a.point);
        EXPECT_NEAR(w.y, -20, 1e-6);
        EXPECT_GT(w.z, -30);  // the half facing the viewer
        EXPECT_LE(norm(a.point), R + 1e-9);
        EXPECT_GT(norm(a.point), 0.99 * R);
        // The local normal, turned, faces the viewer.
        EXPECT_GT(turn.apply_linear(a.normal).z, 0);
    }
}

TEST(SeamProject, StrokeJumpingOntoAPartInFrontIsRefused) {
    // Sphere B (centre (60, 0, 100)) hides the right of sphere A (at the origin) seen from the
    // front; the two do not touch (centres 116.6 mm apart). A line across both jumps from A's
    // surface at z ≈ 50 to B's at z ≈ 140 where B's outline (x = 10) passes over A.
    TriangleSoup a = sphere().to_soup(), b = sphere().to_soup();
    const auto offset = static_cast<std::uint32_t>(a.vertices.size());
    for (const Vec3& p : b.vertices) a.vertices.push_back(p + Vec3{60, 0, 100});
    for (auto t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    const Mesh two = Mesh::from_soup(a);
    const Camera front;
    try {
        project_seam(two, {}, front, std::vector<Vec2>{{-40, 0}, {100, 0}}, false, 2.0);
        FAIL() << "a stroke jumping between surfaces was accepted";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("jumps from one surface to another"), std::string::npos) << e.what();
    }
    // On A alone, left of B's outline, the same stroke is fine.
    EXPECT_NO_THROW(project_seam(two, {}, front, std::vector<Vec2>{{-40, 0}, {0, 0}}, false, 2.0));
}
