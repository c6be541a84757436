// tests/core/curve_test_support.h — what the curve tests share (curve_test.cpp,
// curve_fit_test.cpp): π, the distance of two points, and the check that a closed curve is C² at
// its join.
#pragma once
#include <gtest/gtest.h>

#include <numbers>

#include "core/curve/bspline.h"
#include "core/util/geometry.h"

namespace easytoy::test {

inline constexpr double kPi = std::numbers::pi;

inline double dist(Vec2 a, Vec2 b) {
    return norm(a - b);
}

// Value and derivatives at the join of a closed curve must agree from both sides.
inline void expect_c2_at_join(const BSplineCurve& c) {
    ASSERT_TRUE(c.is_closed());
    const auto d0 = c.derivatives(0.0, 2), d1 = c.derivatives(1.0, 2);
    for (int k = 0; k <= 2; ++k) {
        const double scale = 1.0 + norm(d0[k]);
        EXPECT_LE(dist(d0[k], d1[k]), 1e-9 * scale) << "derivative " << k;
    }
}

}  // namespace easytoy::test
