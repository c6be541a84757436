// tests/core/grain_test.cpp — the grain line of a pattern piece: the flat image of the model's
// up (or the piece's main axis when it lies flat to it), and the piece turned so that it points
// up the sheet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/pattern/piece.h"
#include "pieces_test_support.h"

using namespace easytoy;
using namespace easytoy::pieces_test;

TEST(Grain, FollowsTheModelsUpOrTheMainAxis) {
    // Upright piece (in the x-y plane, y up): grain along flat +y even though it is wider than tall.
    Built up = plain(0, rectangle(200, 50));
    // Lying piece (x-z plane): height constant, so the grain follows its 200 mm main axis (x).
    Built flat = fan_patch(1, rectangle(200, 50), {-1, -1, -1, -1}, {0, 1, 2, 3}, [](Vec2 p) { return Vec3{p.x, 0, -p.y}; });
    const auto pieces = build_pieces({up.patch, flat.patch}, {up.flat, flat.flat});
    const Vec2 d0 = pieces[0].grain.to - pieces[0].grain.from, d1 = pieces[1].grain.to - pieces[1].grain.from;
    EXPECT_NEAR(d0.x / norm(d0), 0, 1e-9);
    EXPECT_GT(d0.y, 0);
    EXPECT_NEAR(norm(d0), 0.6 * 50, 1e-9);
    // The lying piece is turned a quarter so that its grain (the 200 mm axis) points up too.
    EXPECT_NEAR(d1.x / norm(d1), 0, 1e-9);
    EXPECT_GT(d1.y, 0);
    EXPECT_NEAR(norm(d1), 0.6 * 200, 1e-9);
    EXPECT_NEAR(std::abs(pieces[1].turn_rad), std::numbers::pi / 2, 1e-9);
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (Vec2 p : pieces[1].outline) {
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    EXPECT_NEAR(hi_x - lo_x, 50, 1e-9);
    EXPECT_NEAR(hi_y - lo_y, 200, 1e-9);
}

// A flattening comes out at any angle (LSCM/ARAP fix no rotation): the piece is turned so that
// the model's up runs up the piece, the lengths stay, and from_flat maps the flat patch onto it.
TEST(Grain, ADiagonalFlatteningIsTurnedUpright) {
    const double angle = 0.6;  // rad, counter-clockwise
    const double c = std::cos(angle), s = std::sin(angle);
    // Upright in 3D (the x-y plane, y up), flattened turned by `angle`, mirrored (clockwise).
    Built b = fan_patch(0, rectangle(120, 40), {-1, -1, -1, -1}, {0, 1, 2, 3},
                        [](Vec2 p) { return Vec3{p.x, p.y, 0}; },
                        [&](Vec2 p) { return Vec2{-(c * p.x - s * p.y), s * p.x + c * p.y}; });
    const auto pieces = build_pieces({b.patch}, {b.flat});
    const PatternPiece& piece = pieces[0];
    EXPECT_TRUE(piece.flipped);
    const Vec2 d = piece.grain.to - piece.grain.from;
    EXPECT_NEAR(d.x / norm(d), 0, 1e-9);
    EXPECT_GT(d.y, 0);
    EXPECT_NEAR(polygon_area(piece.outline), 120 * 40, 1e-6);
    // The piece is the 3D rectangle again, up to a shift: 3D x along piece x, 3D y along piece y.
    for (std::size_t i = 0; i < 4; ++i) {
        const Vec2 from_3d = Vec2{b.patch.positions[i].x, b.patch.positions[i].y} -
                             Vec2{b.patch.positions[0].x, b.patch.positions[0].y};
        EXPECT_NEAR(norm(piece.outline[i] - piece.outline[0] - from_3d), 0, 1e-9) << i;
        EXPECT_NEAR(norm(piece.from_flat(b.flat.uv[i]) - piece.outline[i]), 0, 1e-9) << i;
    }
}
