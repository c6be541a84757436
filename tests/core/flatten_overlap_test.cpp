// tests/core/flatten_overlap_test.cpp — the overlap penalty of the flattening
// (pattern/flatten_overlap, issue 9: "an overlap penalty so that no piece overlaps itself. No
// flipped triangles.").
//
// The test shape is a spiral ramp: a strip 15 mm wide whose inner radius grows 7 mm a turn while
// it rises 40 mm a turn, for 1.15 turns. In 3D its turns are 40 mm apart; laid flat it is nearly
// isometric to a planar spiral strip of ~410°, whose last 50° lie over the first (the radius grew
// 7 mm, less than the 15 mm width). So plain ARAP must overlap, and a fold-free layout without
// overlap has to bend the strip open, which costs a few % of strain, not tens.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "core/pattern/flatten.h"
#include "core/pattern/flatten_overlap.h"
#include "core/pattern/layout_check.h"
#include "pattern_test_support.h"

using namespace easytoy;

namespace {

constexpr double pi = std::numbers::pi;

Patch spiral_ramp(double turns = 1.15, double growth_per_turn = 7, double rise_per_turn = 40) {
    const int rows = 8, cols = 200;
    return test::grid_patch(rows, cols, [&](int i, int j) {
        const double a = 2 * pi * turns * j / cols;
        const double r = 30 + growth_per_turn * a / (2 * pi) + 15.0 * i / rows;
        return Vec3{r * std::cos(a), r * std::sin(a), rise_per_turn * a / (2 * pi)};
    });
}

std::size_t flips(const Patch& p, const std::vector<Vec2>& uv) {
    std::size_t n = 0;
    for (const auto& t : p.triangles) n += test::flat_area(uv, t) <= 0;
    return n;
}

}  // namespace

TEST(FlattenOverlap, PlainArapOverlapsTheSpiral) {
    // The premise: without the penalty the flat spiral lies over itself.
    const Patch p = spiral_ramp();
    FlattenOptions o;
    o.remove_overlaps = false;
    const FlatPatch f = flatten(p, o);
    EXPECT_TRUE(f.boundary_overlaps);
    EXPECT_TRUE(test::boundary_self_intersects(p, f.uv));
    EXPECT_TRUE(outline_overlaps(p.boundary_loops[0], f.uv));
    EXPECT_EQ(flips(p, f.uv), 0u);
    EXPECT_EQ(f.overlap_iterations, 0);
}

TEST(FlattenOverlap, PenaltyOpensTheSpiralWithoutFlips) {
    const Patch p = spiral_ramp();
    for (bool keep : {false, true}) {
        SCOPED_TRACE(keep);
        FlattenOptions o;
        o.keep_seam_lengths = keep;
        const FlatPatch f = flatten(p, o);
        EXPECT_GT(f.overlap_iterations, 0);
        EXPECT_FALSE(f.boundary_overlaps);
        EXPECT_FALSE(test::boundary_self_intersects(p, f.uv));
        EXPECT_FALSE(outline_overlaps(p.boundary_loops[0], f.uv));
        EXPECT_EQ(check_layout(p, f.uv).flipped_triangles, 0u);
        EXPECT_EQ(flips(p, f.uv), 0u);
        // Bounded strain: opening the turn by ~9 mm over 1.15 turns of a 15 mm strip bends it
        // by ~9/(2π·37) ≈ 4 % in curvature, i.e. edge strains of a few % across the width.
        const double strain = test::mean_edge_strain(p, f.uv);
        EXPECT_LT(strain, 0.05);
        EXPECT_LT(f.max_edge_strain, 0.5);
    }
}

TEST(FlattenOverlap, CleanPiecesAreLeftAlone) {
    // A hemisphere flattens without overlap: the penalty does not run and changes nothing.
    const Patch cap = test::spherical_cap(50, pi / 2, 20, 64);
    FlattenOptions off;
    off.remove_overlaps = false;
    const FlatPatch a = flatten(cap), b = flatten(cap, off);
    EXPECT_EQ(a.overlap_iterations, 0);
    ASSERT_EQ(a.uv.size(), b.uv.size());
    for (std::size_t v = 0; v < a.uv.size(); ++v) EXPECT_EQ(a.uv[v], b.uv[v]);
}

TEST(FlattenOverlap, RefusesBadInput) {
    const Patch p = spiral_ramp();
    std::vector<Vec2> uv(p.positions.size() - 1);
    EXPECT_THROW(remove_overlaps(p, p.boundary_loops[0], uv, {}), InvalidInput);
    std::vector<Vec2> ok(p.positions.size());
    std::vector<std::uint32_t> bad_loop{0, 1, static_cast<std::uint32_t>(p.positions.size())};
    EXPECT_THROW(remove_overlaps(p, bad_loop, ok, {}), InvalidInput);
    OverlapOptions neg;
    neg.margin_mm = -1;
    EXPECT_THROW(remove_overlaps(p, p.boundary_loops[0], ok, {}, neg), InvalidInput);
}

TEST(FlattenOverlap, StifferContactsPartWhatTheDefaultCannot) {
    // 1.8 turns with the seam sides held at their 3D length (flatten_patches' springs): the
    // springs resist the contacts, and at the default stiffness 400 steps do not part the outline
    // (spot's dart tip in the corpus did the same). flatten tries stiffer contacts then.
    const Patch p = spiral_ramp(1.8, 7);
    FlattenOptions o;
    o.keep_seam_lengths = true;
    o.remove_overlaps = false;
    const FlatPatch plain = flatten(p, o);
    ASSERT_TRUE(plain.boundary_overlaps);
    const auto& loop = p.boundary_loops[0];
    std::vector<std::array<std::uint32_t, 2>> edges;
    std::vector<double> length;
    for (std::size_t k = 0; k < loop.size(); ++k) {
        edges.push_back({loop[k], loop[(k + 1) % loop.size()]});
        length.push_back(norm(p.positions[edges.back()[1]] - p.positions[edges.back()[0]]));
    }
    std::vector<Vec2> uv = plain.uv;
    const OverlapResult by_default = remove_overlaps(p, loop, uv, {edges, length, o.seam_weight * 0.29});
    EXPECT_FALSE(by_default.resolved) << "the premise: the default stiffness does not part it";

    FlattenOptions on;
    on.keep_seam_lengths = true;
    const FlatPatch f = flatten(p, on);
    EXPECT_GT(f.overlap_iterations, OverlapOptions{}.max_iterations);  // the default ran out first
    EXPECT_FALSE(f.boundary_overlaps);
    EXPECT_FALSE(test::boundary_self_intersects(p, f.uv));
    EXPECT_EQ(flips(p, f.uv), 0u);
    // Opening 1.8 turns bends the strip more than the 1.15 turns above: still a few %.
    EXPECT_LT(test::mean_edge_strain(p, f.uv), 0.05);
    EXPECT_LT(f.max_edge_strain, 0.5);
}
