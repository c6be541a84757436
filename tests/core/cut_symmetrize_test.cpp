// The Teddy-style cut and 3D symmetrization: closed parts whose volumes add up, exact mirror
// symmetry, and refusals that change nothing.
#include <gtest/gtest.h>

#include <random>

#include "boolean_test_support.h"
#include "core/model/primitive.h"
#include "core/ops/boolean.h"
#include "core/ops/cut.h"
#include "core/ops/symmetrize.h"
#include "core/util/errors.h"

using namespace easytoy;
using namespace easytoy::test;
using nlohmann::json;

namespace {

json sphere_step(const std::string& id, Vec3 c, double d, double edge) {
    return {{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"center", {c.x, c.y, c.z}}, {"size", {d, d, d}},
            {"edge_mm", edge}};
}

double world_volume(const Document& doc, const std::string& id) { return validate(doc.object(id).world_mesh()).volume; }

}  // namespace

TEST(Cut, SphereCutByAStraightStrokeMatchesTheCapVolume) {
    const double r = 30, h = 10;  // the plane y = 20 cuts a cap of height 10
    const Mesh s = make_primitive(PrimitiveShape::Sphere, {}, {2 * r, 2 * r, 2 * r}, {.edge_mm = 1.2});
    const CutResult c = cut(s, Affine{}, {{-50, r - h}, {50, r - h}});
    expect_valid(c.left, "left");
    expect_valid(c.right, "right");
    // Walking left to right, the left side is above the stroke: the cap.
    EXPECT_NEAR(c.volume_left, cap_volume(r, h), 0.005 * cap_volume(r, h));
    EXPECT_NEAR(c.volume_left + c.volume_right, mesh_volume(s), 0.005 * mesh_volume(s));
    EXPECT_NEAR(c.volume_left + c.volume_right, sphere_volume(r), 0.005 * sphere_volume(r));
    auto [lo, hi] = c.left.bounds();
    EXPECT_NEAR(lo.y, r - h, 1e-9);
    (void)hi;
}

TEST(Cut, BentStrokeAndStrokeEndingInsideTheOutline) {
    const Mesh s = make_primitive(PrimitiveShape::Cube, {}, {40, 40, 40}, {.edge_mm = 3});
    // A V-shaped stroke whose ends stop inside the outline: the end segments are extended.
    const CutResult c = cut(s, Affine{}, {{-10, 15}, {0, -5}, {10, 15}});
    expect_valid(c.left, "left");
    expect_valid(c.right, "right");
    EXPECT_NEAR(c.volume_left + c.volume_right, 64000, 0.005 * 64000);
    // Walking down the V and up again, the wedge inside the V is on the left.
    EXPECT_LT(c.volume_left, c.volume_right);
}

TEST(CutCommand, KeepsTheChosenSideAndBothAsTwoObjects) {
    for (const std::string keep : {"right", "left", "larger", "both", ""}) {
        Document doc;
        step(doc, sphere_step("body", {0, 0, 0}, 60, 2));
        const double v0 = world_volume(doc, "body");
        json s = {{"op", "cut"}, {"stroke", {{-50, 15}, {50, 15}}}};
        if (!keep.empty()) s["keep"] = keep;
        step(doc, s);
        for (const SceneObject& o : doc.objects()) expect_valid(o.world_mesh(), keep + " " + o.id);
        auto [lo, hi] = doc.object("body").world_mesh().bounds();
        if (keep == "left") {
            EXPECT_NEAR(lo.y, 15, 1e-6);  // the cap above the stroke
        } else {
            EXPECT_NEAR(hi.y, 15, 1e-6) << keep;  // right of the stroke (below), which is also larger
        }
        if (keep == "both") {
            ASSERT_EQ(doc.objects().size(), 2u);
            EXPECT_EQ(doc.objects()[1].id, "body_cut");
            EXPECT_NEAR(world_volume(doc, "body") + world_volume(doc, "body_cut"), v0, 0.005 * v0);
        } else {
            EXPECT_EQ(doc.objects().size(), 1u);
        }
        ASSERT_TRUE(doc.undo());
        EXPECT_NEAR(world_volume(doc, "body"), v0, 1e-9);
    }
}

TEST(CutCommand, FollowsTheViewAndTheObjectsPlacement) {
    // Seen from the right (u = −z), a vertical stroke at u = 5 is the plane z = −5.
    Document doc;
    step(doc, sphere_step("ball", {0, 0, 0}, 40, 2));
    step(doc, {{"op", "transform"}, {"object", "ball"}, {"translate", {0, 0, -10}}, {"rotate_deg", {10, 20, 30}}});
    set_view(doc, ViewPreset::Right);
    step(doc, {{"op", "cut"}, {"stroke", {{5, 40}, {5, -40}}}, {"keep", "both"}, {"id", "slice"}});
    // Walking down the screen, the right is −u = +z.
    auto [lo, hi] = doc.object("ball").world_mesh().bounds();
    EXPECT_NEAR(lo.z, -5, 1e-6);
    auto [lo2, hi2] = doc.object("slice").world_mesh().bounds();
    EXPECT_NEAR(hi2.z, -5, 1e-6);
    (void)hi;
    (void)lo2;
}

TEST(CutCommand, RefusalsLeaveTheSceneUnchanged) {
    Document doc;
    step(doc, sphere_step("ball", {0, 0, 0}, 40, 3));
    expect_refused<InvalidInput>(doc, {{"op", "cut"}, {"stroke", {{100, 100}, {120, 100}}}}, "does not cross any object");
    expect_refused<TopologyError>(doc, {{"op", "cut"}, {"object", "ball"}, {"stroke", {{-50, 30}, {50, 30}}}},
                                  "does not cross \"ball\"");
    expect_refused<InvalidInput>(doc, {{"op", "cut"}, {"stroke", {{-30, 0}, {30, 0}, {0, 20}, {0, -20}}}},
                                 "crosses itself");
    expect_refused<InvalidInput>(doc, {{"op", "cut"}, {"stroke", {{-30, 0}, {30, 0}}}, {"keep", "top"}}, "keep must be");
    expect_refused<InvalidInput>(doc, {{"op", "cut"}, {"stroke", {{-30, 0}, {30, 0}}}, {"id", "x"}}, "\"both\"");
}

TEST(Symmetrize, MirrorsExactlyAndSmoothsTheSeam) {
    // A sphere cut off-centre: mirroring about x = 10 gives a crease of 2·asin(1/3) ≈ 39° unless
    // the seam is smoothed.
    const Mesh s = make_primitive(PrimitiveShape::Sphere, {}, {60, 60, 60}, {.edge_mm = 2});
    const MirrorPlane plane{{10, 0, 0}, {-1, 0, 0}};
    for (bool smooth : {false, true}) {
        const SymmetrizeResult r = symmetrize(s, plane, {.smooth_seam = smooth});
        expect_valid(r.mesh, smooth ? "smoothed" : "sharp");
        EXPECT_EQ(r.seam_smoothed, smooth);
        EXPECT_LT(mirror_error(r.mesh, plane.point, {1, 0, 0}), 1e-6);
        for (VertexId v : r.mesh.surface().vertices()) {
            const Vec3 p = r.mesh.position(v), q = r.mesh.position(r.mirror[v.idx()]);
            EXPECT_NEAR(p.x - 10, 10 - q.x, 1e-9);
            EXPECT_NEAR(p.y, q.y, 1e-9);
        }
        // The seam: the sharpest dihedral angle across the plane.
        const SurfaceMesh& sm = r.mesh.surface();
        double worst = 0;
        for (EdgeId e : sm.edges()) {
            const HalfedgeId h = sm.halfedge(e);
            if (std::abs(r.mesh.position(sm.source(h)).x - 10) > 1e-9 || std::abs(r.mesh.position(sm.target(h)).x - 10) > 1e-9)
                continue;
            auto normal = [&](FaceId f) {
                auto c = r.mesh.corners(f);
                return normalized(cross(r.mesh.position(c[1]) - r.mesh.position(c[0]), r.mesh.position(c[2]) - r.mesh.position(c[0])));
            };
            worst = std::max(worst, std::acos(std::clamp(dot(normal(sm.face(h)), normal(sm.face(sm.opposite(h)))), -1.0, 1.0)));
        }
        worst *= 180 / std::numbers::pi;
        if (smooth) EXPECT_LT(worst, 12) << "the seam is still visible";
        else EXPECT_GT(worst, 30);
    }
}

TEST(SymmetrizeCommand, LineAndKeepPointInAYawedView) {
    Document doc;
    step(doc, sphere_step("body", {0, 0, 0}, 60, 2.5));
    step(doc, sphere_step("arm", {35, 10, 0}, 24, 2));
    step(doc, {{"op", "merge"}, {"stroke", {{10, 10}, {35, 10}}}});
    set_view(doc, ViewPreset::Front, 30);
    const Camera cam = doc.camera();
    step(doc, {{"op", "symmetrize"}, {"line", {{-3, -50}, {-3, 50}}}, {"keep", {20, 0}}});
    ASSERT_EQ(doc.objects().size(), 1u);
    const Mesh w = doc.objects()[0].world_mesh();
    expect_valid(w, "symmetrized");
    EXPECT_LT(mirror_error(w, cam.to_world({-3, 0}), cam.u_axis()), 1e-6);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.objects()[0].id, "body");
}

TEST(SymmetrizeCommand, LeftToRightAboutTheCentrePlane) {
    Document doc;
    step(doc, sphere_step("body", {0, 0, 0}, 60, 2.5));
    step(doc, sphere_step("arm", {-35, 10, 0}, 24, 2));
    step(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {-35, 10}}}});
    step(doc, {{"op", "transform"}, {"object", "body"}, {"rotate_deg", {0, 0, 5}}});
    set_view(doc, ViewPreset::Top);  // the one-click form ignores the view
    auto [lo, hi] = doc.object("body").world_mesh().bounds();
    const double cx = 0.5 * (lo.x + hi.x);
    step(doc, {{"op", "symmetrize"}, {"object", "body"}, {"keep", "left"}});
    const Mesh w = doc.object("body").world_mesh();
    expect_valid(w, "left to right");
    EXPECT_LT(mirror_error(w, {cx, 0, 0}, {1, 0, 0}), 1e-6);
    // The arm (on the left) now has a twin on the right.
    auto [lo2, hi2] = w.bounds();
    EXPECT_NEAR(hi2.x - cx, cx - lo2.x, 1e-6);
    EXPECT_NEAR(lo2.x, lo.x, 1e-6);
}

TEST(SymmetrizeCommand, RefusalsLeaveTheSceneUnchanged) {
    Document doc;
    step(doc, sphere_step("ball", {0, 0, 0}, 40, 3));
    expect_refused<TopologyError>(doc, {{"op", "symmetrize"}, {"line", {{50, -10}, {50, 10}}}, {"keep", {0, 0}}},
                                  "does not cross");
    expect_refused<TopologyError>(doc, {{"op", "symmetrize"}, {"object", "ball"}, {"line", {{50, -10}, {50, 10}}}, {"keep", {60, 0}}},
                                  "nothing of \"ball\" is on the side to keep");
    expect_refused<InvalidInput>(doc, {{"op", "symmetrize"}, {"line", {{0, 0}, {0, 0}}}, {"keep", {5, 0}}}, "the same");
    expect_refused<InvalidInput>(doc, {{"op", "symmetrize"}, {"line", {{0, -10}, {0, 10}}}, {"keep", {0, 3}}}, "on the mirror line");
    expect_refused<InvalidInput>(doc, {{"op", "symmetrize"}, {"line", {{0, -10}, {0, 10}}}}, "missing field \"keep\"");
    expect_refused<InvalidInput>(doc, {{"op", "symmetrize"}, {"object", "ball"}, {"keep", "up"}}, "left");
}

// Random strokes and planes over primitives of every shape, rotated: every cut gives closed
// parts whose volumes add up to the original within 0.5%, every mirror is exact and valid — or
// the step is refused with a TopologyError / InvalidInput, never a broken mesh.
TEST(CutAndSymmetrizeStress, RandomStrokesAndPlanes) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> unit(0, 1);
    const PrimitiveShape shapes[] = {PrimitiveShape::Sphere, PrimitiveShape::Cube, PrimitiveShape::Cylinder,
                                     PrimitiveShape::Cone};
    int cuts = 0, mirrors = 0, refused = 0;
    for (int trial = 0; trial < 120; ++trial) {
        Mesh m = make_primitive(shapes[trial % 4], {}, {30, 36, 26}, {.edge_mm = 3});
        m.transform(Affine::rotation_deg({360 * unit(rng), 360 * unit(rng), 360 * unit(rng)}));
        const double v0 = mesh_volume(m);
        if (trial % 2 == 0) {
            std::vector<Vec2> stroke;
            const int n = 2 + trial % 5;
            for (int i = 0; i < n; ++i) stroke.push_back({-30 + 60.0 * i / (n - 1), 30 * unit(rng) - 15});
            try {
                const CutResult c = cut(m, Affine{}, stroke);
                expect_valid(c.left, "left " + std::to_string(trial));
                expect_valid(c.right, "right " + std::to_string(trial));
                EXPECT_NEAR(c.volume_left + c.volume_right, v0, 0.005 * v0) << trial;
                ++cuts;
            } catch (const Error& e) {
                ++refused;
                std::printf("cut %d refused: %s\n", trial, e.what());
            }
        } else {
            const Vec3 n = normalized({unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5});
            const MirrorPlane plane{{8 * unit(rng) - 4, 8 * unit(rng) - 4, 8 * unit(rng) - 4}, n};
            try {
                const SymmetrizeResult r = symmetrize(m, plane);
                expect_valid(r.mesh, "mirror " + std::to_string(trial));
                EXPECT_LT(mirror_error(r.mesh, plane.point, n), 1e-6) << trial;
                ++mirrors;
            } catch (const Error& e) {
                ++refused;
                std::printf("mirror %d refused: %s\n", trial, e.what());
            }
        }
    }
    std::printf("%d cuts, %d mirrors, %d refused\n", cuts, mirrors, refused);
    EXPECT_GE(cuts, 55);
    EXPECT_GE(mirrors, 55);
}
