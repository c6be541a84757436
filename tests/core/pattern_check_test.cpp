// The check functions of the pattern stages (pattern_check.h): a sphere split at its equator
// passes every stage's check after that stage; each rule, broken on purpose, is reported with the
// piece and where.
#include "core/pattern/pattern_check.h"

#include <gtest/gtest.h>

#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout.h"
#include "core/pattern/piece.h"
#include "core/util/errors.h"
#include "pattern_test_support.h"
#include "seam_test_support.h"

namespace easytoy {
namespace {

using test::R;

struct Stages {
    SeamCut cut;
    std::vector<FlatPatch> flats;
    std::vector<PatternPiece> pieces;
    Layout layout;
};

// Every stage of the pipeline on the 50 mm sphere cut at its equator, each checked right after it.
Stages equator_sphere() {
    Stages s;
    const MeshPicker picker(test::sphere());
    s.cut = cut_along_seams(test::sphere(), {test::equator(picker)});
    const StageCheck cut = check_patches(s.cut.patches);
    EXPECT_TRUE(cut.ok()) << cut.message();
    s.flats = flatten_patches(s.cut.patches);
    const StageCheck flat = check_flats(s.cut.patches, s.flats);
    EXPECT_TRUE(flat.ok()) << flat.message();
    const StageCheck pairs = check_pairs(s.cut.patches, s.flats);
    EXPECT_TRUE(pairs.ok()) << pairs.message();
    s.pieces = build_pieces(s.cut.patches, s.flats);
    s.layout = layout_pieces(s.pieces, LayoutOptions{.include_duplicates = true});
    const StageCheck sheets = check_sheets(s.pieces, s.layout);
    EXPECT_TRUE(sheets.ok()) << sheets.message();
    return s;
}

TEST(PatternCheck, EquatorSphereIsGoodAfterEveryStage) {
    const Stages s = equator_sphere();
    ASSERT_EQ(s.cut.patches.size(), 2u);
    EXPECT_EQ(check_patches(s.cut.patches).message(), "");
}

TEST(PatternCheck, SliverPieceIsNamedWithItsArea) {
    // A 5 × 5 mm square beside the sphere's two halves: 25 mm² < 100 mm².
    Stages s = equator_sphere();
    Patch sliver = test::grid_patch(1, 1, [](int i, int j) { return Vec3{5.0 * j, 5.0 * i, 200}; });
    test::fill_boundary(sliver);
    sliver.index = 2;
    s.cut.patches.push_back(sliver);
    const StageCheck c = check_patches(s.cut.patches);
    ASSERT_EQ(c.problems.size(), 1u) << c.message();
    EXPECT_NE(c.problems[0].find("piece 3"), std::string::npos) << c.problems[0];
    EXPECT_NE(c.problems[0].find("25.0 mm²"), std::string::npos) << c.problems[0];
    EXPECT_EQ(c.stage, "cut");
}

TEST(PatternCheck, ClosedPatchIsNotADisk) {
    // A closed cube surface as one patch: no border, so it cannot be laid flat.
    Patch box;
    box.positions = {{0, 0, 0}, {40, 0, 0}, {40, 40, 0}, {0, 40, 0}, {0, 0, 40}, {40, 0, 40}, {40, 40, 40}, {0, 40, 40}};
    box.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                     {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    test::fill_boundary(box);
    const StageCheck c = check_patches({box});
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.message().find("closed"), std::string::npos) << c.message();
}

TEST(PatternCheck, FlippedAndDegenerateFlatTrianglesAreFound) {
    Stages s = equator_sphere();
    const Patch& p = s.cut.patches[0];
    std::vector<FlatPatch> flats = s.flats;
    // Mirror one interior vertex's flat point through the opposite edge of one of its triangles:
    // the simplest flip there is. Take a vertex away from the border.
    std::vector<char> border(p.positions.size(), 0);
    for (std::uint32_t v : p.boundary_loops[0]) border[v] = 1;
    const auto t = *std::find_if(p.triangles.begin(), p.triangles.end(),
                                 [&](const auto& tri) { return !border[tri[0]] && !border[tri[1]] && !border[tri[2]]; });
    Vec2& a = flats[0].uv[t[0]];
    const Vec2 a0 = a;
    const Vec2 b = flats[0].uv[t[1]], c = flats[0].uv[t[2]];
    const Vec2 d = c - b;
    const double along = dot(a - b, d) / dot(d, d);
    const Vec2 foot = b + along * d;
    a = foot + 1.0 * (foot - a);  // reflected: that triangle turns over
    const StageCheck flipped = check_flats(s.cut.patches, flats);
    ASSERT_FALSE(flipped.ok());
    EXPECT_NE(flipped.message().find("piece 1: "), std::string::npos) << flipped.message();
    EXPECT_NE(flipped.message().find("flipped flat triangle"), std::string::npos) << flipped.message();
    // A millionth of its height off the edge, on its own side (on the edge itself, rounding
    // decides the sign): degenerate, and its edges are far off their 3D lengths.
    a = foot + 1e-6 * (a0 - foot);
    const StageCheck flat = check_flats(s.cut.patches, flats);
    EXPECT_NE(flat.message().find("degenerate flat triangle"), std::string::npos) << flat.message();
}

TEST(PatternCheck, EdgeStrainOverTheLimitIsReportedWithItsPercentage) {
    Stages s = equator_sphere();
    std::vector<FlatPatch> flats = s.flats;
    for (Vec2& q : flats[1].uv) q = 1.6 * q;  // every edge 60 % long (up to the flattening's own strain)
    const StageCheck c = check_flats(s.cut.patches, flats);
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.message().find("piece 2: an edge"), std::string::npos) << c.message();
    EXPECT_NE(c.message().find("(at most 50.0 %)"), std::string::npos) << c.message();
    EXPECT_EQ(c.message().find("piece 1"), std::string::npos) << c.message();
}

TEST(PatternCheck, SidesOfASeamThatDoNotMatchAreNamed) {
    // The two halves sewn along the equator: 2πR ≈ 314 mm each side, equal in the flat. Stretch
    // one half's layout by 2 %: its side is then 2 % longer, 0.02 / 1.01 = 1.98 % of their mean.
    Stages s = equator_sphere();
    std::vector<FlatPatch> flats = s.flats;
    for (Vec2& q : flats[0].uv) q = 1.02 * q;
    const StageCheck c = check_pairs(s.cut.patches, flats);
    ASSERT_EQ(c.problems.size(), 1u) << c.message();
    EXPECT_NE(c.problems[0].find("seam A between piece 1 and piece 2"), std::string::npos) << c.problems[0];
    EXPECT_NE(c.problems[0].find("1.98 % apart"), std::string::npos) << c.problems[0];
}

TEST(PatternCheck, OverlappingPlacementsAndPiecesOffTheFabricAreFound) {
    Stages s = equator_sphere();
    ASSERT_EQ(s.layout.placements.size(), 2u);
    Layout bad = s.layout;
    bad.placements[1].offset = bad.placements[0].offset;  // the same spot
    bad.placements[1].rotation_deg = bad.placements[0].rotation_deg;
    bad.placements[1].sheet = bad.placements[0].sheet;
    const StageCheck over = check_sheets(s.pieces, bad);
    ASSERT_FALSE(over.ok());
    EXPECT_NE(over.message().find("overlap by"), std::string::npos) << over.message();
    Layout narrow = s.layout;
    narrow.width_mm = 50;  // a 100 mm hemisphere piece does not fit 50 mm
    EXPECT_NE(check_sheets(s.pieces, narrow).message().find("outside the 50 mm width"), std::string::npos);
    Layout missing = s.layout;
    // The piece that stands for both halves (the other is its mirrored duplicate) left out.
    std::erase_if(missing.placements, [&](const Placement& pl) { return s.pieces[pl.piece].duplicate_of < 0; });
    EXPECT_NE(check_sheets(s.pieces, missing).message().find("is placed 0 times"), std::string::npos);
}

TEST(PatternCheck, MismatchedArgumentsAreRefused) {
    const Stages s = equator_sphere();
    EXPECT_THROW(check_flats(s.cut.patches, {}), InvalidInput);
}

}  // namespace
}  // namespace easytoy
