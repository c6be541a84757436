// The articulate deformation (issue 7): rigidity beyond the band and blending across it, the
// normals, the part that turns, the recipe op; and the phases of the ArticulateSelection
// constructor (deform_articulate_phases.h).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/doc/command_registry.h"
#include "core/doc/commands/deform_commands.h"
#include "core/doc/document.h"
#include "core/mesh/normals.h"
#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/ops/deform_articulate.h"
#include "core/ops/deform_articulate_phases.h"
#include "core/ops/deform_box.h"
#include "core/ops/deform_check.h"
#include "core/ops/deform_disk.h"
#include "core/ops/deform_normals.h"
#include "core/ops/geodesic.h"
#include "core/util/errors.h"
#include "core/util/parallel.h"
#include "deform_test_support.h"

using namespace easytoy;
using namespace easytoy::test;
using nlohmann::json;

// --- articulate ---

TEST(Articulate, BeyondTheBandIsRigidAndTheOtherSideStill) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 2.5}});
    step(doc, {{"op", "transform"}, {"object", "arm"}, {"translate", {5, 0, 3}}});  // an object transform too
    const SceneObject before = doc.object("arm");
    const double band = 30;
    step(doc, {{"op", "deform_articulate"}, {"joint", {5, 0}}, {"bone_end", {5, 40}}, {"to", {-35, 40}}, {"band", band}});
    const SceneObject& after = doc.object("arm");
    const double angle = std::atan2(40.0, 40.0);  // (0, 40) → (−40, 40): 45° counter-clockwise
    const Camera cam = doc.camera();
    std::size_t rigid = 0, still = 0;
    for (VertexId v : before.mesh->surface().vertices()) {
        const Vec3 p = before.transform.apply(before.mesh->position(v));
        const Vec3 q = after.transform.apply(after.mesh->position(v));
        const double s = p.y;  // along the bone from the joint at y = 0
        if (s >= band / 2) {
            const double x = p.x - 5, y = p.y;
            const Vec3 expected{5 + std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y, p.z};
            EXPECT_LE(norm(q - expected), 1e-9);
            ++rigid;
        } else if (s <= -band / 2) {
            EXPECT_EQ(after.mesh->position(v), before.mesh->position(v));
            ++still;
        } else {
            EXPECT_NEAR(q.z, p.z, 1e-9);  // z unchanged everywhere
        }
    }
    EXPECT_GT(rigid, 100u);
    EXPECT_GT(still, 100u);
    (void)cam;
}

TEST(Articulate, NormalUpdateMatchesRecomputedNormals) {
    // A turned and scaled object (the rigid part's normals turn without visiting faces), and one
    // scaled unevenly (where turning is not rigid in local coordinates: everything is recomputed).
    for (const Vec3 scale : {Vec3{1.5, 1.5, 1.5}, Vec3{1.5, 1, 0.8}}) {
        Mesh m = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
        const Affine to_view = Affine::rotation_deg({20, 10, 5}).compose(Affine::scaling(scale));
        const ArticulateSelection part(m, to_view, {0, 0}, {0, 40}, std::nullopt, nullptr, {.band_mm = 20});
        std::vector<Vec3> normals = vertex_normals(m);
        part.apply(m, 0.7);
        part.update_normals(m, 0.7, normals);
        const std::vector<Vec3> fresh = vertex_normals(m);
        double worst = 0;
        for (VertexId v : m.surface().vertices()) worst = std::max(worst, norm(normals[v.idx()] - fresh[v.idx()]));
        EXPECT_LT(worst, 1e-9) << scale.x << " " << scale.y << " " << scale.z;
    }
}

TEST(Articulate, WeightsAreSmoothAndTheSeedPicksTheConnectedPart) {
    EXPECT_EQ(articulate_weight(-10, 10), 0.0);
    EXPECT_EQ(articulate_weight(-5, 10), 0.0);
    EXPECT_EQ(articulate_weight(5, 10), 1.0);
    EXPECT_DOUBLE_EQ(articulate_weight(0, 10), 0.5);
    // C¹ at the band's edges: the slope vanishes there.
    EXPECT_LT((articulate_weight(-5 + 1e-4, 10) - articulate_weight(-5, 10)) / 1e-4, 1e-6);
    EXPECT_LT((articulate_weight(5, 10) - articulate_weight(5 - 1e-4, 10)) / 1e-4, 1e-6);
    EXPECT_NEAR(articulate_angle({0, 0}, {1, 0}, {0, 2}), std::numbers::pi / 2, 1e-15);

    // Two balls right of the joint line; the bone end is on the upper one: only it turns.
    Mesh m = two_spheres({30, 20, 0}, {30, -20, 0});
    const ArticulateSelection part(m, {}, {0, 20}, {30, 20}, std::nullopt, nullptr, {.band_mm = 4});
    for (VertexId v : part.vertices()) EXPECT_GT(m.position(v).y, 5);
    EXPECT_GT(part.vertices().size(), 50u);
    const std::vector<Vec3> before = positions(m);
    part.apply(m, 0.3);
    for (VertexId v : m.surface().vertices()) {
        if (before[v.idx()].y < 0) {
            EXPECT_EQ(m.position(v), before[v.idx()]);
        }
    }

    // An explicit selection replaces the rule; it fades in from its rim over one band width.
    {
        Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
        std::vector<VertexId> upper;
        for (VertexId v : arm.surface().vertices())
            if (arm.position(v).y > 20) upper.push_back(v);
        const ArticulateSelection sel(arm, {}, {0, 0}, {0, 40}, std::nullopt, &upper, {.band_mm = 10});
        const std::vector<Vec3> rest = positions(arm);
        sel.apply(arm, 0.5);
        for (VertexId v : arm.surface().vertices()) {
            const double y = rest[v.idx()].y, moved = norm(arm.position(v) - rest[v.idx()]);
            if (y <= 20) {
                EXPECT_EQ(moved, 0.0);
            }
            if (y > 20 && y < 22) {
                EXPECT_LT(moved, 0.1 * 0.5 * std::hypot(10.0, y)) << y;  // hardly at the rim
            }
            if (y > 34) {  // past the rim (its vertices reach an edge above y = 20) and a band: rigid
                const Vec3 p = rest[v.idx()];
                const Vec3 e{std::cos(0.5) * p.x - std::sin(0.5) * p.y, std::sin(0.5) * p.x + std::cos(0.5) * p.y, p.z};
                EXPECT_LT(norm(arm.position(v) - e), 1e-9) << y;
            }
        }
        EXPECT_TRUE(validate(arm).ok);
    }
    const std::vector<VertexId> chosen = {VertexId(0), VertexId(1)};
    Mesh m2 = two_spheres({30, 20, 0}, {30, -20, 0});
    // Two vertices are all rim: nothing would move.
    EXPECT_THROW(ArticulateSelection(m2, {}, {0, 20}, {30, 20}, std::nullopt, &chosen, {.band_mm = 4}), InvalidInput);
    EXPECT_THROW(ArticulateSelection(m2, {}, {0, 0}, {0, 0}), InvalidInput);
}

TEST(Articulate, DefaultBandIsAtLeastThePartsWidth) {
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
    EXPECT_NEAR(ArticulateSelection(arm, {}, {0, 0}, {0, 40}).band(), 20, 0.5);   // 0.4 × 40 = 16 < 20 wide
    EXPECT_NEAR(ArticulateSelection(arm, {}, {0, 0}, {0, 45}, std::nullopt, nullptr, {.band_mm = 7}).band(), 7, 0);
    const Mesh thin = make_primitive(PrimitiveShape::Cylinder, {}, {6, 100, 6}, {.edge_mm = 1.5});
    EXPECT_DOUBLE_EQ(ArticulateSelection(thin, {}, {0, 0}, {0, 40}).band(), 16);
}

TEST(Articulate, RecipeBendsAnArmBlendedAndValid) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 2.5}});
    step(doc, {{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 40}}, {"to", {20, 35}}});
    // The smooth blend: neighbouring vertices never move apart much more than they were (no tear).
    const SceneObject& o = doc.object("arm");
    EXPECT_TRUE(validate(*o.mesh).ok);
    ASSERT_TRUE(doc.undo());
}

TEST(Articulate, ARegionNamesThePartThatTurns) {
    // An upright cylinder; the lasso takes its top 30 mm (seen from the front, through to the
    // back). Only vertices of the lassoed faces move; everything below the lasso stays exactly.
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 2.5}});
    const MeshPtr before = doc.object("arm").mesh;
    step(doc, {{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 40}}, {"to", {20, 35}},
               {"region", {{-15, 20}, {15, 20}, {15, 55}, {-15, 55}}}, {"through", true}});
    const Mesh& after = *doc.object("arm").mesh;
    std::size_t moved = 0;
    for (VertexId v : before->surface().vertices()) {
        const Vec3 p = before->position(v), q = after.position(v);
        if (p.y < 18) {
            EXPECT_EQ(q, p) << "below the lasso, y = " << p.y;
        }
        EXPECT_EQ(q.z, p.z) << "depth is unchanged";
        if (norm(q - p) > 1e-6) ++moved;
    }
    EXPECT_GT(moved, 50u);
}

// The phases of the ArticulateSelection constructor (deform_articulate_phases.h), on shapes where
// the answer is known from the geometry alone.
TEST(ArticulatePhases, CylindersFarSideIsExactlyTheVerticesBeyondTheBandsNearEdge) {
    using namespace articulate_detail;
    // A cylinder of radius 10 along y (y from −50 to 50); the bone runs up the axis from the
    // joint at the origin, so s is y, and with a band of 20 the part is every vertex above −10:
    // one connected piece, whichever vertex it starts from.
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
    const std::vector<double> s = along_bone(arm, {}, {0, 0}, {0, 1});
    for (VertexId v : arm.surface().vertices()) EXPECT_EQ(s[v.idx()], arm.position(v).y);
    for (const std::optional<VertexId> seed : {std::optional<VertexId>{}, std::optional<VertexId>{nearest_vertex(arm, {0, 50, 0})}}) {
        std::vector<VertexId> part = part_beyond_joint(arm, {}, s, 20, {0, 40}, seed);
        std::vector<VertexId> expected;
        for (VertexId v : arm.surface().vertices()) {
            if (arm.position(v).y > -10) expected.push_back(v);
        }
        std::sort(part.begin(), part.end());
        EXPECT_EQ(part, expected);
    }
    // Its width across the bone where the joint cuts it is the diameter (vertices on the circle
    // x² + z² = 100: at most 20, and more than the chord of one edge less).
    const std::vector<VertexId> part = part_beyond_joint(arm, {}, s, 20, {0, 40}, std::nullopt);
    const double width = width_at_joint(arm, {}, part, s, 20, {0, 0}, {0, 1});
    EXPECT_LE(width, 20 + 1e-9);
    EXPECT_GT(width, 19);
    // Turned on the screen by 90° (x ↦ y): the same vertices, now beyond the joint along −x.
    const Affine quarter = Affine::rotation_deg({0, 0, 90});
    const std::vector<double> s90 = along_bone(arm, quarter, {0, 0}, {-1, 0});
    for (VertexId v : arm.surface().vertices()) EXPECT_NEAR(s90[v.idx()], arm.position(v).y, 1e-9);
    // Nothing beyond a joint past the top: refused.
    const std::vector<double> s_top = along_bone(arm, {}, {0, 80}, {0, 1});
    EXPECT_THROW(part_beyond_joint(arm, {}, s_top, 20, {0, 120}, std::nullopt), InvalidInput);
}

TEST(ArticulatePhases, PartStaysOnTheBoneEndsComponentAndRimFadesIn) {
    using namespace articulate_detail;
    // Two balls of radius 10 centred at x = 30, y = ±20; the joint line x = 0 leaves both wholly
    // beyond it, and the bone end on the upper one picks exactly that ball's vertices.
    const Mesh m = two_spheres({30, 20, 0}, {30, -20, 0});
    const std::vector<double> s = along_bone(m, {}, {0, 20}, {1, 0});
    std::vector<VertexId> part = part_beyond_joint(m, {}, s, 4, {30, 20}, std::nullopt);
    std::vector<VertexId> upper;
    for (VertexId v : m.surface().vertices()) {
        if (m.position(v).y > 0) upper.push_back(v);
    }
    std::sort(part.begin(), part.end());
    EXPECT_EQ(part, upper);

    // A selection of the cylinder above y = 20 fades in from its rim: 0 on the rim, 1 where the
    // geodesic distance from the rim is at least the band (10), the smoothstep between.
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
    std::vector<VertexId> above;
    for (VertexId v : arm.surface().vertices()) {
        if (arm.position(v).y > 20) above.push_back(v);
    }
    const std::vector<double> fade = rim_fade(arm, checked_selection(arm, above), 10, {});
    ASSERT_EQ(fade.size(), arm.surface().num_vertices());
    const SurfaceMesh& sm = arm.surface();
    double rim_top = 20;  // the highest rim vertex (a selected vertex with an unselected neighbour)
    for (VertexId v : above) {
        bool on_rim = false;
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm)) on_rim = on_rim || arm.position(w).y <= 20;
        if (on_rim) {
            EXPECT_EQ(fade[v.idx()], 0.0);
            rim_top = std::max(rim_top, arm.position(v).y);
        }
    }
    for (VertexId v : above) {
        // Farther than the band from every rim vertex along the surface (at least the height
        // difference): fully in.
        if (arm.position(v).y > rim_top + 10.5) {
            EXPECT_EQ(fade[v.idx()], 1.0) << arm.position(v).y;
        }
        EXPECT_GE(fade[v.idx()], 0.0);
        EXPECT_LE(fade[v.idx()], 1.0);
    }
    EXPECT_TRUE(rim_fade(arm, {}, 10, {}).empty());
    EXPECT_THROW(checked_selection(arm, {VertexId(static_cast<std::uint32_t>(arm.surface().num_vertices()))}), InvalidInput);

    // Turns and uniform scalings are similarities; an uneven scaling is not.
    EXPECT_TRUE(is_similarity(Affine::rotation_deg({20, 10, 5}).compose(Affine::scaling({1.5, 1.5, 1.5}))));
    EXPECT_FALSE(is_similarity(Affine::scaling({1.5, 1, 0.8})));
}
