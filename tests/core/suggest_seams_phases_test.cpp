// Tests of the seam search's phases (pattern/suggest_seams_phases.h), each run on its own on a
// shape whose answer is known: a cylinder's two rims are creases (step 1 cuts it into two caps
// of area πr² and a tube of area 2πrh), a sphere has none and step 2 opens it along one plane
// section through its centre, a great circle, into two halves of 2πR² each.
#include <gtest/gtest.h>

#include <cmath>

#include "core/model/primitive.h"
#include "core/pattern/suggest_seams_phases.h"
#include "seam_test_support.h"

namespace easytoy::test {
namespace {

using namespace suggest_seams_detail;

TEST(SuggestSeamsPhases, CreasesCutTheCylinderIntoTwoCapsAndATube) {
    const double r = 30, h = 100;
    const Mesh cyl = make_primitive(PrimitiveShape::Cylinder, {0, 0, 0}, {2 * r, h, 2 * r}, {.edge_mm = 3});
    SeamSearch search(cyl, {}, {});
    const SeamCut cut = search.creases_in();
    ASSERT_EQ(cut.patches.size(), 3u);
    int caps = 0, tubes = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        const double a = patch_area(cut.patches[i]);
        // The polygonal rim loses a little area against the circle (edge 3 mm on r = 30: < 1 %).
        if (cut.topology[i].is_disk) {
            ++caps;
            EXPECT_NEAR(a, kPi * r * r, 0.02 * kPi * r * r);
        } else {
            ++tubes;
            EXPECT_EQ(cut.topology[i].boundary_loops, 2);
            EXPECT_NEAR(a, 2 * kPi * r * h, 0.02 * 2 * kPi * r * h);
        }
    }
    EXPECT_EQ(caps, 2);
    EXPECT_EQ(tubes, 1);
    EXPECT_GE(search.seams().size(), 2u);  // the rims, kept as proposals
}

TEST(SuggestSeamsPhases, StepTwoOpensTheSphereIntoTwoHalves) {
    SeamSearch search(sphere(), {}, {});
    SeamCut cut = search.creases_in();
    EXPECT_TRUE(search.seams().empty());  // a sphere has no crease
    ASSERT_EQ(cut.patches.size(), 1u);
    EXPECT_FALSE(cut.topology[0].is_disk);
    EXPECT_EQ(cut.topology[0].boundary_loops, 0);
    search.open_to_disks(cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        EXPECT_NEAR(patch_area(cut.patches[i]), 2 * kPi * R * R, 0.02 * 2 * kPi * R * R);
        ASSERT_EQ(cut.patches[i].boundary_loops.size(), 1u);
        EXPECT_NEAR(boundary_length(cut.patches[i]), 2 * kPi * R, 0.02 * 2 * kPi * R);
    }
    ASSERT_FALSE(search.seams().empty());
    EXPECT_TRUE(search.seams()[0].closed);
}

TEST(SuggestSeamsPhases, ProposalsAreNamedAroundTheExistingSeams) {
    std::vector<Seam> seams(5);
    seams[0].id = std::string("A");
    seams[1].id = std::string("C");
    for (std::size_t i = 2; i < 5; ++i) {
        seams[i].id = std::string("tmp");
        seams[i].outline = true;
        seams[i].points = {{1, 2}};
    }
    const std::vector<Seam> named = named_proposals(seams, 2);
    ASSERT_EQ(named.size(), 3u);
    EXPECT_EQ(named[0].id, "B");
    EXPECT_EQ(named[1].id, "D");
    EXPECT_EQ(named[2].id, "E");
    for (const Seam& s : named) {
        EXPECT_FALSE(s.outline);
        EXPECT_TRUE(s.points.empty());
    }
}

}  // namespace
}  // namespace easytoy::test
