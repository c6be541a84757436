// Tests of pattern/label_fit: a piece's name goes where it fits inside the piece, clear of the
// other marks, as large as it can. The shapes are rectangles, so where a box fits is known.
#include <gtest/gtest.h>

#include "core/pattern/label_fit.h"

namespace easytoy {
namespace {

std::vector<Vec2> rectangle(double w, double h) { return {{0, 0}, {w, 0}, {w, h}, {0, h}}; }

bool inside(const LabelFit& f, double w, double h, double bw, double bh) {
    const double hw = 0.5 * (f.vertical ? bh : bw) * f.scale, hh = 0.5 * (f.vertical ? bw : bh) * f.scale;
    return f.center.x - hw >= 0 && f.center.x + hw <= w && f.center.y - hh >= 0 && f.center.y + hh <= h;
}

TEST(LabelFit, WideRoomTakesTheLabelAtFullSizeAcross) {
    const LabelFit f = fit_label(rectangle(100, 30), {}, {}, 40, 10, 0.3);
    EXPECT_TRUE(f.fits);
    EXPECT_DOUBLE_EQ(f.scale, 1.0);
    EXPECT_FALSE(f.vertical);
    EXPECT_TRUE(inside(f, 100, 30, 40, 10));
}

TEST(LabelFit, TallNarrowPieceWritesUpThePage) {
    // 40 mm of text does not fit across 20 mm, but fits along 100 mm.
    const LabelFit f = fit_label(rectangle(20, 100), {}, {}, 40, 10, 0.3);
    EXPECT_TRUE(f.fits);
    EXPECT_DOUBLE_EQ(f.scale, 1.0);
    EXPECT_TRUE(f.vertical);
    EXPECT_TRUE(inside(f, 20, 100, 40, 10));
}

TEST(LabelFit, SmallPieceShrinksTheLabel) {
    // 30 × 8 mm of room for a 40 × 10 label: it must shrink below 30/40 = 0.75.
    const LabelFit f = fit_label(rectangle(30, 8), {}, {}, 40, 10, 0.3);
    EXPECT_TRUE(f.fits);
    EXPECT_LT(f.scale, 0.75);
    EXPECT_GE(f.scale, 0.3);
    EXPECT_TRUE(inside(f, 30, 8, 40, 10));
}

TEST(LabelFit, KeepsClearOfOtherMarksAndLines) {
    // A seam label in the middle and a grain line across: the name goes beside both.
    const LabelBox mark{{45, 10}, {55, 20}};
    const std::vector<std::pair<Vec2, Vec2>> grain{{{0, 25}, {100, 25}}};
    const LabelFit f = fit_label(rectangle(100, 30), {mark}, grain, 30, 8, 0.3);
    ASSERT_TRUE(f.fits);
    const double hw = 0.5 * 30 * f.scale, hh = 0.5 * 8 * f.scale;
    const bool over_mark = f.center.x - hw < 55 && f.center.x + hw > 45 && f.center.y - hh < 20 && f.center.y + hh > 10;
    EXPECT_FALSE(over_mark) << f.center.x << ", " << f.center.y;
    EXPECT_LT(f.center.y + hh, 25.0);  // below the line
}

TEST(LabelFit, NoRoomSaysSoAndStaysInside) {
    const LabelFit f = fit_label(rectangle(4, 4), {}, {}, 40, 10, 0.3);
    EXPECT_FALSE(f.fits);
    EXPECT_DOUBLE_EQ(f.scale, 0.3);
    EXPECT_GT(f.center.x, 0);
    EXPECT_LT(f.center.x, 4);
    // A degenerate outline or size: no fit, no crash.
    EXPECT_FALSE(fit_label({}, {}, {}, 40, 10, 0.3).fits);
    EXPECT_FALSE(fit_label(rectangle(100, 30), {}, {}, 0, 10, 0.3).fits);
}

TEST(LabelFit, SegmentInBoxIsTheClippedPart) {
    const LabelBox b{{2, -1}, {4, 1}};
    const auto [t0, t1] = segment_in_box({0, 0}, {10, 0}, b);
    EXPECT_DOUBLE_EQ(t0, 0.2);
    EXPECT_DOUBLE_EQ(t1, 0.4);
    const auto [m0, m1] = segment_in_box({0, 5}, {10, 5}, b);
    EXPECT_GT(m0, m1);  // misses
}

}  // namespace
}  // namespace easytoy
