// tests/core/squashed_parts_test.cpp — pattern/squashed_parts.h on a layout built by hand: a flat
// 10 × 10 grid of 1 mm squares (200 triangles of 0.5 mm² each) laid out as it is, except for the
// vertices moved below. Shrinking the 3 × 3 squares of one corner to 1e-4 of their size leaves
// those 18 triangles at 1e-8 of their area: one part of at least 9 mm² (with the triangles round
// it that lost area too). A block of 2 × 2 squares squashed onto a line elsewhere is a second part
// of at least 4 mm², listed after the first.
#include <gtest/gtest.h>

#include "core/pattern/squashed_parts.h"
#include "core/util/errors.h"

namespace easytoy {
namespace {

constexpr int kN = 10;

std::uint32_t at(int i, int j) { return static_cast<std::uint32_t>(j * (kN + 1) + i); }

Patch grid() {
    Patch p;
    for (int j = 0; j <= kN; ++j)
        for (int i = 0; i <= kN; ++i) p.positions.push_back({double(i), double(j), 0});
    for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
            p.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            p.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return p;
}

std::vector<Vec2> as_laid(const Patch& p) {
    std::vector<Vec2> uv;
    for (const Vec3& q : p.positions) uv.push_back({q.x, q.y});
    return uv;
}

TEST(SquashedParts, AWellLaidLayoutHasNone) {
    const Patch p = grid();
    EXPECT_TRUE(squashed_parts(p, as_laid(p)).empty());
}

TEST(SquashedParts, SquashedBlocksArePartsLargestFirst) {
    const Patch p = grid();
    std::vector<Vec2> uv = as_laid(p);
    // The 3 × 3 squares at the corner: their 4 × 4 vertices scaled by 1e-4 about (0, 0).
    for (int j = 0; j <= 3; ++j)
        for (int i = 0; i <= 3; ++i) uv[at(i, j)] = {1e-4 * i, 1e-4 * j};
    // The squares 6..7 × 6..7: their vertices flattened onto the line y = 6 (x kept).
    for (int j = 6; j <= 8; ++j)
        for (int i = 6; i <= 8; ++i) uv[at(i, j)] = {double(i), 6 + 1e-4 * (j - 6)};
    const std::vector<SquashedPart> parts = squashed_parts(p, uv);
    // The corner block: its 18 triangles, and also the triangles of the ring round it that have
    // two corners in the block (they lost most of their area); the second block likewise.
    ASSERT_GE(parts.size(), 2u);
    EXPECT_GE(parts[0].area_mm2, 9 - 1e-9);
    EXPECT_GE(parts[1].area_mm2, 4 - 1e-9);
    EXPECT_GT(parts[0].area_mm2, parts[1].area_mm2);
    // Each triangle of the inner blocks is in its part.
    auto has = [](const SquashedPart& part, std::uint32_t t) {
        return std::binary_search(part.triangles.begin(), part.triangles.end(), t);
    };
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const auto t = static_cast<std::uint32_t>(2 * (j * kN + i));
            EXPECT_TRUE(has(parts[0], t) && has(parts[0], t + 1)) << i << ", " << j;
        }
    for (int j = 6; j < 8; ++j)
        for (int i = 6; i < 8; ++i) {
            const auto t = static_cast<std::uint32_t>(2 * (j * kN + i));
            EXPECT_TRUE(has(parts[1], t) && has(parts[1], t + 1)) << i << ", " << j;
        }
    // Nothing else: at most the blocks and the rings round them (5 × 5 and 4 × 4 squares).
    EXPECT_LE(parts[0].area_mm2, 25 + 1e-9);
    EXPECT_LE(parts[1].area_mm2, 16 + 1e-9);
}

TEST(SquashedParts, FlippedTrianglesAreSquashedToo) {
    const Patch p = grid();
    std::vector<Vec2> uv = as_laid(p);
    uv[at(5, 5)] = {7.5, 7.5};  // the centre vertex pulled across its neighbours: its fan turns over
    const std::vector<SquashedPart> parts = squashed_parts(p, uv);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_GT(parts[0].area_mm2, 0);
}

TEST(SquashedParts, BadInputIsRefused) {
    const Patch p = grid();
    EXPECT_THROW(squashed_parts(p, {}), InvalidInput);
    EXPECT_THROW(squashed_parts(p, as_laid(p), 0), InvalidInput);
    EXPECT_THROW(squashed_parts(p, as_laid(p), 1.5), InvalidInput);
}

}  // namespace
}  // namespace easytoy
