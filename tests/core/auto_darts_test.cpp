// Tests of pattern/auto_darts, the dart search behind the patterns op's auto_darts, called on
// the core directly: a sphere cut at its equator is two hemispheres, far from flat (plain ARAP
// lays one out at ~10 % mean strain, well over 3 %), so darts must come, from the equator inwards,
// and they must lower the strain. The sphere is symmetric about its equator's plane, which maps
// one half onto the other: the second half gets the first one's darts mirrored, not its own.
#include <gtest/gtest.h>

#include "core/mesh/pick.h"
#include "core/pattern/auto_darts.h"
#include "core/util/errors.h"
#include "seam_test_support.h"

namespace easytoy {
namespace {

TEST(AutoDarts, HemispheresGetMirroredDartsThatLowerTheirStrain) {
    const Mesh& ball = test::sphere();
    const MeshPicker picker(ball);
    const std::vector<Seam> seams{test::equator(picker)};
    const AutoDartsResult r = auto_darts(ball, seams);
    ASSERT_EQ(r.pieces.size(), 2u);
    ASSERT_GT(r.seams.size(), seams.size()) << "no dart added";
    for (std::size_t k = seams.size(); k < r.seams.size(); ++k) {
        const Seam& d = r.seams[k];
        EXPECT_FALSE(d.closed);
        EXPECT_TRUE(d.id.empty());  // the caller names them
        ASSERT_GE(d.path.size(), 2u);
        // From the equator (y = 0 on the sphere) inwards, towards a pole.
        EXPECT_NEAR(d.path.front().point.y, 0.0, 1.0) << "dart " << k;
        EXPECT_NEAR(norm(d.path.front().point), test::R, 1.0);
        EXPECT_GT(std::abs(d.path.back().point.y), 5.0);
    }
    for (const AutoDartsPiece& p : r.pieces) {
        EXPECT_GT(p.strain_before, 0.03);  // a hemisphere does not lie flat
        EXPECT_LT(p.strain_after, p.strain_before);
    }
    // One half mirrors the other: equal darts, on opposite sides of the equator, at mirrored
    // places (y -> -y), and equal strain within what the sphere's non-mirrored triangulation allows.
    const int mirrored = r.pieces[0].mirrors >= 0 ? 0 : 1;
    EXPECT_EQ(r.pieces[static_cast<std::size_t>(mirrored)].mirrors, 1 - mirrored);
    const AutoDartsPiece& a = r.pieces[static_cast<std::size_t>(1 - mirrored)];
    const AutoDartsPiece& b = r.pieces[static_cast<std::size_t>(mirrored)];
    ASSERT_EQ(a.darts.size(), b.darts.size());
    for (std::size_t k = 0; k < a.darts.size(); ++k) {
        const Vec3 tip = r.seams[a.darts[k]].path.back().point, image = r.seams[b.darts[k]].path.back().point;
        EXPECT_NEAR(tip.x, image.x, 1.0);
        EXPECT_NEAR(tip.y, -image.y, 1.0);
        EXPECT_NEAR(tip.z, image.z, 1.0);
    }
    EXPECT_NEAR(a.strain_after, b.strain_after, 0.1 * a.strain_after);
    // Deterministic: the same darts again.
    const AutoDartsResult again = auto_darts(ball, seams);
    ASSERT_EQ(again.seams.size(), r.seams.size());
    for (std::size_t k = 0; k < r.seams.size(); ++k) EXPECT_EQ(again.seams[k].path, r.seams[k].path);
}

TEST(AutoDarts, ATargetAlreadyMetAddsNothingAndBadOptionsAreRefused) {
    const Mesh& ball = test::sphere();
    const MeshPicker picker(ball);
    const std::vector<Seam> seams{test::equator(picker)};
    AutoDartsOptions loose;
    loose.max_strain = 0.5;  // every piece under 50 %: nothing to do
    const AutoDartsResult r = auto_darts(ball, seams, loose);
    EXPECT_EQ(r.seams.size(), seams.size());
    for (const AutoDartsPiece& p : r.pieces) EXPECT_TRUE(p.darts.empty());
    AutoDartsOptions bad;
    bad.max_strain = 0;
    EXPECT_THROW((void)auto_darts(ball, seams, bad), InvalidInput);
    bad.max_strain = 1.5;
    EXPECT_THROW((void)auto_darts(ball, seams, bad), InvalidInput);
    // A seam layout that leaves a piece that is not a disk is refused as the patterns step does.
    EXPECT_THROW((void)auto_darts(ball, {}), Error);
}

// A dart cut back from its free end (auto_darts does it when the dart's sides cross once laid
// flat): it keeps its anchors up to there, so an anchor it shares with another seam stays
// shared, and it is the fraction asked for of its length, measured along its path; the new end
// lies on the sphere.
TEST(AutoDarts, ADartCutBackKeepsItsAnchorsAndTheFractionOfItsLength) {
    const Mesh& ball = test::sphere();
    const MeshPicker picker(ball);
    const AutoDartsResult r = auto_darts(ball, {test::equator(picker)});
    ASSERT_GE(r.seams.size(), 2u);
    const Seam& dart = r.seams.back();
    auto length = [](const Seam& s) {
        double l = 0;
        for (std::size_t k = 1; k < s.path.size(); ++k) l += norm(s.path[k].point - s.path[k - 1].point);
        return l;
    };
    for (double keep : {0.7, 0.45}) {
        const Seam cut = cut_back_dart(ball, picker, dart, keep);
        EXPECT_NEAR(length(cut), keep * length(dart), 0.01 * length(dart)) << keep;
        ASSERT_GE(cut.path.size(), 2u);
        for (std::size_t k = 0; k + 1 < cut.path.size(); ++k) EXPECT_EQ(cut.path[k], dart.path[k]) << k;
        EXPECT_NEAR(norm(cut.path.back().point), test::R, 0.01 * test::R);
        EXPECT_EQ(cut.closed, false);
    }
    EXPECT_THROW(cut_back_dart(ball, picker, dart, 0.0), InvalidInput);
}

}  // namespace
}  // namespace easytoy
