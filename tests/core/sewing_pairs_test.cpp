// Tests of pattern/sewing_pairs: which sides get sewn together, and the stretches too short to
// sew (under kMinSewnStretchMm) folded into their seam's longest stretch.
#include <gtest/gtest.h>

#include <vector>

#include "core/pattern/sewing_pairs.h"

namespace easytoy {
namespace {

// Seam 0 runs along y = 0 through the cut-mesh vertices 0 (x = 0), 1 (x = 10), 2 (x = 20) and
// 3 (x = 20 + tail). Piece A lies below it along the whole seam; above it piece B covers x = 0–20
// and piece C the last `tail` mm (three pieces meeting at vertex 2, as where a seam crosses
// another just off one point). The flat sides: A's as on the model, B's 20.05 mm (10.025 a
// half), C's `c_side` mm. Only the boundary loops, their seams and the lengths matter here.
struct Strip {
    std::vector<Patch> patches;
    std::vector<FlatPatch> flats;
};

Patch make_patch(int index, std::vector<std::uint32_t> source, std::vector<int> seams) {
    Patch p;
    p.index = index;
    p.source_vertex = std::move(source);
    std::vector<std::uint32_t> loop(p.source_vertex.size());
    for (std::size_t i = 0; i < loop.size(); ++i) loop[i] = static_cast<std::uint32_t>(i);
    p.boundary_loops = {loop};
    p.boundary_seam = {std::move(seams)};
    return p;
}

// Points along x (every other point below or above the line, off the seam), both flat and in 3D.
void lay(Patch& p, FlatPatch& f, const std::vector<Vec2>& uv) {
    f.uv = uv;
    for (Vec2 q : uv) p.positions.push_back({q.x, q.y, 0});
}

Strip strip(double tail, double c_side, bool with_b = true) {
    Strip s;
    // A: loop 0 → 1 → 2 → 3 (the seam, left to right) → 11 → 10 (below) → back to 0.
    Patch a = with_b ? make_patch(0, {0, 1, 2, 3, 11, 10}, {0, 0, 0, -1, -1, -1})
                     : make_patch(0, {0, 1, 2, 3, 11, 10}, {-1, -1, 0, -1, -1, -1});
    FlatPatch fa;
    lay(a, fa, {{0, 0}, {10, 0}, {20, 0}, {20 + tail, 0}, {20 + tail, -10}, {0, -10}});
    s.patches.push_back(a);
    s.flats.push_back(fa);
    if (with_b) {
        // B: loop 2 → 1 → 0 (the seam, right to left) → 20 → 21 (above) → back to 2.
        Patch b = make_patch(1, {2, 1, 0, 20, 21}, {0, 0, -1, -1, -1});
        FlatPatch fb;
        lay(b, fb, {{20.05, 0}, {10.025, 0}, {0, 0}, {0, 10}, {20.05, 10}});
        s.patches.push_back(b);
        s.flats.push_back(fb);
    }
    // C: loop 3 → 2 (the seam) → 30 (above) → back to 3.
    Patch c = make_patch(with_b ? 2 : 1, {3, 2, 30}, {0, -1, -1});
    FlatPatch fc;
    lay(c, fc, {{c_side, 0}, {0, 0}, {0, 10}});
    s.patches.push_back(c);
    s.flats.push_back(fc);
    return s;
}

TEST(SewingPairs, StretchUnderOneMillimetreIsFoldedIntoTheSeamsLongest) {
    // The 0.3 mm stretch A–C has sides 0.3 and 0.305 mm: 1.65 % apart, a 5 µm mismatch.
    const Strip s = strip(0.3, 0.305);
    const std::vector<SewingPair> pairs = sewing_pairs(s.patches, s.flats);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0].seam, 0);
    EXPECT_EQ(pairs[0].patch_a, 0);
    EXPECT_EQ(pairs[0].patch_b, 1);
    EXPECT_NEAR(pairs[0].flat_a_mm, 20.0 + 0.3, 1e-9);
    EXPECT_NEAR(pairs[0].flat_b_mm, 20.05 + 0.305, 1e-9);
    EXPECT_NEAR(pairs[0].space_mm, 20.3, 1e-9);
    // |20.3 − 20.355| over their mean 20.3275.
    EXPECT_NEAR(pairs[0].difference_pct(), 100.0 * 0.055 / 20.3275, 1e-9);
}

TEST(SewingPairs, StretchOfOneAndAHalfMillimetresStaysApart) {
    const Strip s = strip(1.5, 1.52);
    const std::vector<SewingPair> pairs = sewing_pairs(s.patches, s.flats);
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[0].patch_b, 1);
    EXPECT_NEAR(pairs[0].flat_a_mm, 20.0, 1e-9);
    EXPECT_NEAR(pairs[0].flat_b_mm, 20.05, 1e-9);
    EXPECT_EQ(pairs[1].patch_b, 2);
    EXPECT_NEAR(pairs[1].flat_a_mm, 1.5, 1e-9);
    EXPECT_NEAR(pairs[1].flat_b_mm, 1.52, 1e-9);
}

TEST(SewingPairs, SeamWithOnlyAShortStretchKeepsIt) {
    // Seam 0 is only the 0.3 mm between A and C: nothing to fold it into, so it stays listed.
    const Strip s = strip(0.3, 0.305, false);
    const std::vector<SewingPair> pairs = sewing_pairs(s.patches, s.flats);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0].patch_b, 1);
    EXPECT_NEAR(pairs[0].flat_a_mm, 0.3, 1e-9);
    EXPECT_NEAR(pairs[0].flat_b_mm, 0.305, 1e-9);
}

}  // namespace
}  // namespace easytoy
