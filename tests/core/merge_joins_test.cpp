// Joins: where parts were merged (MergeResult::curves, SceneObject::joins), carried through
// edits and files, and the `seam` op's "joins" that sews there. The curves are checked against
// the analytic intersection of the parts, not against an earlier run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "boolean_test_support.h"
#include "core/doc/pattern_build.h"
#include "core/model/primitive.h"
#include "core/ops/boolean.h"
#include "core/util/errors.h"

using namespace easytoy;
using namespace easytoy::test;
using nlohmann::json;

namespace {

Mesh sphere(double diameter, Vec3 centre, double edge) {
    PrimitiveOptions o;
    o.edge_mm = edge;
    return make_primitive(PrimitiveShape::Sphere, centre, {diameter, diameter, diameter}, o);
}

double loop_length(const std::vector<SurfaceAnchor>& path) {
    double l = 0;
    for (std::size_t i = 0; i < path.size(); ++i) l += norm(path[(i + 1) % path.size()].point - path[i].point);
    return l;
}

// A snowman: a 60 mm body sphere and a 40 mm head 40 mm above its centre. The spheres meet in
// the circle at height h = (d² + r1² − r2²) / 2d = 26.25 mm, of radius √(r1² − h²) = 14.52 mm.
constexpr double kR1 = 30, kR2 = 20, kD = 40;
const double kH = (kD * kD + kR1 * kR1 - kR2 * kR2) / (2 * kD);
const double kRho = std::sqrt(kR1 * kR1 - kH * kH);

void snowman(Document& doc, bool blend = true) {
    step(doc, prim("body", "sphere", {0, 0, 0}, {2 * kR1, 2 * kR1, 2 * kR1}, 2));
    step(doc, prim("head", "sphere", {0, kD, 0}, {2 * kR2, 2 * kR2, 2 * kR2}, 2));
    step(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {0, 50}}}, {"blend", blend}});
}

}  // namespace

TEST(MergeCurves, TwoSpheresMeetInOneCircle) {
    MergeOptions o;
    o.blend = false;
    const MergeResult r = merge(sphere(2 * kR1, {}, 1.0), sphere(2 * kR2, {0, kD, 0}, 1.0), o);
    ASSERT_EQ(r.curves.size(), 1u);
    const std::vector<Vec3>& c = r.curves[0];
    EXPECT_GT(c.size(), 40u);
    double length = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        // On both (tessellated) spheres: the circle, within the facets' sagitta.
        EXPECT_NEAR(c[i].y, kH, 0.15);
        EXPECT_NEAR(std::hypot(c[i].x, c[i].z), kRho, 0.15);
        length += norm(c[(i + 1) % c.size()] - c[i]);
    }
    EXPECT_NEAR(length, 2 * std::numbers::pi * kRho, 0.01 * 2 * std::numbers::pi * kRho);
}

TEST(MergeCurves, ABarThroughABallMeetsItTwice) {
    // A 16 mm bar through a 60 mm ball: two circles of radius 8 at x = ±√(30² − 8²).
    MergeOptions o;
    o.blend = false;
    PrimitiveOptions po;
    po.edge_mm = 1.0;
    Mesh bar = make_primitive(PrimitiveShape::Cylinder, {}, {16, 100, 16}, po);
    bar.transform(Affine::rotation_deg({0, 0, 90}));
    const MergeResult r = merge(sphere(60, {}, 1.0), bar, o);
    ASSERT_EQ(r.curves.size(), 2u);
    const double x = std::sqrt(30.0 * 30.0 - 8.0 * 8.0);
    std::vector<double> sides;
    for (const std::vector<Vec3>& c : r.curves) {
        double mean_x = 0;
        for (const Vec3& p : c) {
            EXPECT_NEAR(std::hypot(p.y, p.z), 8.0, 0.15);
            mean_x += p.x / static_cast<double>(c.size());
        }
        EXPECT_NEAR(std::abs(mean_x), x, 0.2);
        sides.push_back(mean_x);
    }
    EXPECT_LT(sides[0] * sides[1], 0);  // one at each end
}

TEST(MergeCurves, ASecondMergeFindsOnlyItsOwnLoop) {
    // The first union is not blended, so its curve is still a crease; merging a third ball
    // elsewhere (by the whole corefinement, which copies the first union's surface) reports only
    // the new circle, not the first one again.
    MergeOptions o;
    o.blend = false;
    const MergeResult first = merge(sphere(2 * kR1, {}, 1.5), sphere(2 * kR2, {0, kD, 0}, 1.5), o);
    ASSERT_EQ(first.curves.size(), 1u);
    o.whole_corefinement = true;
    const MergeResult second = merge(first.mesh, sphere(20, {0, -30, 0}, 1.5), o);
    ASSERT_EQ(second.curves.size(), 1u);
    for (const Vec3& p : second.curves[0]) EXPECT_LT(p.y, 0);
}

TEST(MergeCurves, TheSameLoopsInEveryRun) {
    const auto run = [] { return merge(sphere(60, {}, 2.0), sphere(40, {0, 40, 0}, 2.0)).curves; };
    const auto a = run(), b = run();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].size(), b[i].size());
        for (std::size_t k = 0; k < a[i].size(); ++k) EXPECT_TRUE(a[i][k] == b[i][k]);
    }
}

TEST(Joins, AMergeRemembersWhereThePartsMet) {
    Document doc;
    snowman(doc);
    ASSERT_EQ(doc.objects().size(), 1u);
    const SceneObject& o = doc.objects()[0];
    ASSERT_EQ(o.joins.size(), 1u);
    const Seam& j = o.joins[0];
    EXPECT_EQ(j.id, "join 1");
    EXPECT_TRUE(j.closed);
    EXPECT_TRUE(o.seams.empty()) << "a join is not sewn until asked";
    // Every millimetre or so round the circle, on the blended surface near it: the fillet
    // (radius 3 × 2 mm) fills the concave crease in, so the loop lies a little outside the
    // sharp circle, by under the fillet's radius, and is itself a smooth circle (its length
    // 2π times its own radius: no zigzag).
    EXPECT_GT(j.path.size(), 80u);
    double rho = 0;
    for (const SurfaceAnchor& a : j.path) {
        EXPECT_NEAR(a.point.y, kH, 3.0);
        rho += std::hypot(a.point.x, a.point.z) / static_cast<double>(j.path.size());
    }
    EXPECT_GT(rho, kRho);
    EXPECT_LT(rho, kRho + 6.0);
    for (const SurfaceAnchor& a : j.path) EXPECT_NEAR(std::hypot(a.point.x, a.point.z), rho, 1.0);
    EXPECT_NEAR(loop_length(j.path), 2 * std::numbers::pi * rho, 0.03 * 2 * std::numbers::pi * rho);
    // Undo takes it away with the merge.
    ASSERT_TRUE(doc.undo());
    for (const SceneObject& p : doc.objects()) EXPECT_TRUE(p.joins.empty());
}

TEST(Joins, SurviveSavingAndOpeningBesidePaintAndSeams) {
    Document doc;
    snowman(doc);
    set_view(doc, ViewPreset::Front);
    step(doc, {{"op", "paint_stroke"}, {"object", "body"}, {"points", {{-10, 0}, {10, 0}}}, {"color", "#000000"}, {"width", 3}});
    step(doc, {{"op", "seam"}, {"outline", "body"}});
    const auto bytes = project_to_bytes(doc);
    Document back;
    load_project_from_bytes(back, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "snowman.etoy");
    ASSERT_EQ(back.objects().size(), 1u);
    const SceneObject &o = doc.objects()[0], &b = back.objects()[0];
    ASSERT_EQ(b.joins.size(), 1u);
    EXPECT_EQ(b.joins[0].path, o.joins[0].path);
    EXPECT_EQ(b.joins[0].id, "join 1");
    ASSERT_EQ(b.paint.size(), 1u);
    EXPECT_EQ(b.paint[0].path, o.paint[0].path);
    ASSERT_EQ(b.seams.size(), 1u);
    EXPECT_EQ(b.seams[0].path, o.seams[0].path);
    EXPECT_EQ(project_to_bytes(back), bytes);
}

TEST(Joins, GoWithACopyAndThroughARefine) {
    Document doc;
    snowman(doc);
    step(doc, {{"op", "copy"}, {"object", "body"}, {"id", "twin"}, {"translate", {200, 0, 0}}});
    ASSERT_EQ(doc.object("twin").joins.size(), 1u);
    EXPECT_EQ(doc.object("twin").joins[0].path, doc.object("body").joins[0].path);
    // Refined (new faces), the join is re-anchored, and a seam made of it before still counts
    // as that join: a second "joins" is refused instead of sewing the same loop twice.
    step(doc, {{"op", "seam"}, {"joins", "body"}});
    step(doc, {{"op", "refine"}, {"object", "body"}});
    ASSERT_EQ(doc.object("body").joins.size(), 1u);
    EXPECT_NEAR(loop_length(doc.object("body").joins[0].path), loop_length(doc.object("twin").joins[0].path), 0.5);
    expect_refused<InvalidInput>(doc, {{"op", "seam"}, {"joins", "body"}}, "is a seam already");
}

TEST(Joins, ALaterMergeOverAJoinDropsIt) {
    Document doc;
    snowman(doc);
    // A scarf ball sitting on the neck swallows part of the body–head circle.
    step(doc, prim("scarf", "sphere", {kRho, kH, 0}, {16, 16, 16}, 1.5));
    step(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {kRho + 6, kH}}}});
    ASSERT_EQ(doc.objects().size(), 1u);
    const SceneObject& o = doc.objects()[0];
    // The old circle is broken; the scarf's own join (its own loop round the ball) is there.
    ASSERT_FALSE(o.joins.empty());
    for (const Seam& j : o.joins) EXPECT_LT(loop_length(j.path), 0.9 * 2 * std::numbers::pi * kRho);
}

TEST(Joins, SymmetrizeMirrorsALimbsJoinAndClosesOneAcrossThePlane) {
    Document doc;
    step(doc, prim("body", "sphere", {0, 0, 0}, {60, 60, 60}, 2));
    step(doc, prim("head", "sphere", {0, 40, 0}, {40, 40, 40}, 2));   // across the mirror plane
    step(doc, prim("arm", "sphere", {30, 5, 0}, {20, 20, 20}, 1.5));  // on the kept side
    step(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {0, 50}}}});
    step(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {36, 5}}}});
    ASSERT_EQ(doc.objects()[0].joins.size(), 2u);
    set_view(doc, ViewPreset::Front);
    step(doc, {{"op", "symmetrize"}, {"line", {{0, -100}, {0, 100}}}, {"keep", {20, 0}}});
    const SceneObject& o = doc.objects()[0];
    ASSERT_EQ(o.joins.size(), 3u);  // the neck, the arm and the arm's mirror image
    int neck = 0, left = 0, right = 0;
    for (const Seam& j : o.joins) {
        ASSERT_TRUE(j.closed);
        Vec3 c{};
        for (const SurfaceAnchor& a : j.path) c = c + (1.0 / static_cast<double>(j.path.size())) * a.point;
        if (std::abs(c.x) < 1.0) {
            ++neck;
            // Closed again by its mirror half: the whole circle (a little outside the sharp one,
            // on the fillet), with no gap wider than a few mm.
            EXPECT_GT(loop_length(j.path), 2 * std::numbers::pi * kRho);
            EXPECT_LT(loop_length(j.path), 2 * std::numbers::pi * (kRho + 6.0));
            for (std::size_t i = 0; i < j.path.size(); ++i)
                EXPECT_LT(norm(j.path[(i + 1) % j.path.size()].point - j.path[i].point), 4.0);
        } else {
            ++(c.x > 0 ? right : left);
        }
    }
    EXPECT_EQ(neck, 1);
    EXPECT_EQ(left, 1);
    EXPECT_EQ(right, 1);
}

TEST(JoinSeams, SewTheHeadOnAsItsOwnPiece) {
    Document doc;
    snowman(doc);
    const std::size_t undo = doc.history().undo_count();
    step(doc, {{"op", "seam"}, {"joins", "body"}});
    const SceneObject& o = doc.objects()[0];
    ASSERT_EQ(o.seams.size(), 1u);
    EXPECT_TRUE(o.seams[0].closed);
    EXPECT_EQ(o.seams[0].path, o.joins[0].path);
    EXPECT_EQ(doc.history().undo_count(), undo + 1);
    // With an outline seam too: front and back of the body and of the head, four disks.
    set_view(doc, ViewPreset::Front);
    step(doc, {{"op", "seam"}, {"outline", "body"}});
    const PatternSet set = build_patterns(doc);
    EXPECT_EQ(set.pieces.size(), 4u);
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.objects()[0].seams.empty());
}

TEST(JoinSeams, RefusedWithWhatIsWrong) {
    Document doc;
    step(doc, prim("ball", "sphere", {0, 0, 0}, {40, 40, 40}, 3));
    expect_refused<InvalidInput>(doc, {{"op", "seam"}, {"joins", "ball"}}, "has no joins");
    expect_refused<InvalidInput>(doc, {{"op", "seam"}, {"joins", "nobody"}}, "nobody");
    expect_refused<InvalidInput>(doc, {{"op", "seam"}, {"joins", "ball"}, {"points", {{0, 0}, {1, 1}}}}, "unknown field");
    Document twice;
    snowman(twice);
    step(twice, {{"op", "seam"}, {"joins", "body"}});
    expect_refused<InvalidInput>(twice, {{"op", "seam"}, {"joins", "body"}}, "is a seam already");
}
