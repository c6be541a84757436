// Tests of fitting a B-spline to a stroke (curve/fit.h: smooth circles from jittery strokes,
// more points at corners, the outer loop of a self-crossing stroke, refusals) and of the plane
// resamplings (util/polygon.h). The curve itself, its knots and its JSON: curve_test.cpp.
#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "core/curve/bspline.h"
#include "core/curve/curve_json.h"
#include "core/curve/fit.h"
#include "core/curve/interpolate.h"
#include "core/curve/knots.h"
#include "core/curve/stroke_loops.h"
#include "core/curve/tridiagonal.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"
#include "curve_test_support.h"

using namespace easytoy;
using namespace easytoy::test;

namespace {

// A mouse-like stroke: uneven spacing, seeded Gaussian jitter.
std::vector<Vec2> jittery_circle(double radius, int n, double noise, unsigned seed, double turns = 1.0) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, noise);
    std::uniform_real_distribution<double> speed(0.3, 1.7);
    std::vector<double> t{0.0};
    for (int i = 1; i < n; ++i) t.push_back(t.back() + speed(rng));
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * turns * t[i] / (t.back() + (turns == 1.0 ? 1.0 : 0.0));
        p.push_back({radius * std::cos(a) + gauss(rng), radius * std::sin(a) + gauss(rng)});
    }
    return p;
}

int curvature_sign_changes(const BSplineCurve& c, int n) {
    int changes = 0, last = 0;
    for (int i = 0; i <= n; ++i) {
        const double k = c.curvature(i / double(n));
        const int s = k > 0 ? 1 : (k < 0 ? -1 : 0);
        if (s != 0 && last != 0 && s != last) ++changes;
        if (s != 0) last = s;
    }
    return changes;
}

double polygon_area(const BSplineCurve& c) {
    return signed_area(c.sample(2000));
}

}  // namespace

// ---------------------------------------------------------------- stroke fitting

TEST(Fit, JitteryCircleGivesASmoothCircle) {
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
        const auto stroke = jittery_circle(30, 600, 0.2, seed);
        const BSplineCurve c = fit_stroke(stroke, true);
        ASSERT_TRUE(c.is_closed());
        EXPECT_GE(c.control_point_count(), 8);
        EXPECT_LE(c.control_point_count(), 40);
        double worst = 0;
        for (const Vec2& p : c.sample(1000)) worst = std::max(worst, std::abs(norm(p) - 30));
        EXPECT_LE(worst, 0.3) << "seed " << seed;
        EXPECT_EQ(curvature_sign_changes(c, 2000), 0) << "seed " << seed;
        for (int i = 0; i < 500; ++i) {
            const double k = c.curvature(i / 500.0);
            EXPECT_GT(k, 0.5 / 30);
            EXPECT_LT(k, 1.5 / 30);
        }
        expect_c2_at_join(c);
    }
}

TEST(Fit, OpenStrokesFollowTheSamplesWithFewPointsOnStraightParts) {
    std::mt19937 rng(41);
    std::normal_distribution<double> g(0, 0.15);
    std::vector<Vec2> line, arc;
    for (int i = 0; i <= 500; ++i) line.push_back({0.2 * i + g(rng), 0.05 * i + g(rng)});
    for (int i = 0; i <= 500; ++i) {
        const double a = kPi * i / 500;  // a half circle of radius 40 drawn left to right
        arc.push_back({-40 * std::cos(a) + g(rng), 40 * std::sin(a) + g(rng)});
    }
    const BSplineCurve cl = fit_stroke(line, false), ca = fit_stroke(arc, false);
    EXPECT_LE(cl.control_point_count(), 10);  // 8 points + 2 tangent points
    EXPECT_GT(ca.control_point_count(), cl.control_point_count());
    EXPECT_EQ(curvature_sign_changes(ca, 1000), 0);
    for (const auto* pr : {&line, &arc}) {
        const BSplineCurve& c = pr == &line ? cl : ca;
        EXPECT_LE(dist(c.point(0), pr->front()), 1e-9);
        EXPECT_LE(dist(c.point(1), pr->back()), 1e-9);
        double worst = 0;
        for (const Vec2& p : *pr) worst = std::max(worst, c.closest_point(p).distance);
        EXPECT_LE(worst, 0.8);
    }
    // End tangents follow the stroke: the half circle starts straight up and ends straight down.
    const Vec2 t0 = ca.derivatives(0, 1)[1], t1 = ca.derivatives(1, 1)[1];
    EXPECT_LE(std::abs(std::atan2(t0.x, t0.y)), 5 * kPi / 180);
    EXPECT_LE(std::abs(std::atan2(t1.x, -t1.y)), 5 * kPi / 180);
}

TEST(Fit, CornersGetMorePoints) {
    std::vector<Vec2> square;  // a 100 mm square, 100 samples a side
    const Vec2 corners[4] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    for (int s = 0; s < 4; ++s)
        for (int i = 0; i < 100; ++i) square.push_back(corners[s] + (i / 100.0) * (corners[(s + 1) % 4] - corners[s]));
    const BSplineCurve c = fit_stroke(square, true);
    int near = 0, far = 0;
    for (double t : c.breakpoints()) {
        if (t == 1.0) continue;
        const Vec2 p = c.point(t);
        double d = INFINITY;
        for (const Vec2& k : corners) d = std::min(d, dist(p, k));
        (d < 10 ? near : far)++;
    }
    // 80 of the 400 mm of outline lie within 10 mm of a corner: at least twice the density there.
    EXPECT_GT(near / 80.0, 2.0 * far / 320.0) << near << " near corners, " << far << " elsewhere";
    EXPECT_LE(c.control_point_count(), 40);
}

TEST(Fit, SparsePointsAreInterpolatedAsGiven) {
    // The body of examples/teddy.json.
    const std::vector<Vec2> pts{{0, -60}, {45, -40}, {50, 10}, {0, 40}, {-50, 10}, {-45, -40}};
    const BSplineCurve c = fit_stroke(pts, true);
    EXPECT_EQ(c.control_point_count(), 6);
    const auto t = c.breakpoints();
    for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_LE(dist(c.point(t[i]), pts[i]), 1e-9);
    expect_c2_at_join(c);
    const BSplineCurve o = fit_stroke({{0, 0}, {20, 10}, {40, 0}}, false);
    EXPECT_LE(dist(o.point(0), {0, 0}), 1e-12);
    EXPECT_LE(dist(o.point(1), {40, 0}), 1e-12);
}

TEST(Fit, SelfIntersectingClosedStrokesKeepTheOuterLoop) {
    // Overshoot: a little more than one turn of a slowly widening circle.
    std::vector<Vec2> over;
    for (int i = 0; i <= 660; ++i) {
        const double a = 2 * kPi * i / 600, r = 30 + 0.5 * a / (2 * kPi);
        over.push_back({r * std::cos(a), r * std::sin(a)});
    }
    ASSERT_TRUE(find_crossing(over, true));
    const BSplineCurve c = fit_stroke(over, true);
    EXPECT_NEAR(std::abs(polygon_area(c)), kPi * 30.25 * 30.25, 0.03 * kPi * 900);
    EXPECT_FALSE(find_crossing(c.sample(2000), true));
    for (int i = 0; i < 2000; ++i) EXPECT_LT(std::abs(c.curvature(i / 2000.0)) * 30, 2.0);  // no hairpin at the seam
    // A jittery overshoot whose tail runs 1.5 mm beside its start (no crossing at all).
    std::vector<Vec2> beside = jittery_circle(40, 1500, 0.25, 8, 1.1);
    for (std::size_t i = 0; i < beside.size(); ++i) {
        const double grow = 1.0 + 1.5 / 40 * i / beside.size() * 1.1;
        beside[i] = grow * beside[i];
    }
    const BSplineCurve bc = fit_stroke(beside, true);
    EXPECT_FALSE(find_crossing(bc.sample(2000), true));
    for (int i = 0; i < 2000; ++i) EXPECT_LT(std::abs(bc.curvature(i / 2000.0)) * 40, 4.0);  // a step, no hairpin
    EXPECT_NEAR(std::abs(polygon_area(bc)), kPi * 40.8 * 40.8, 0.03 * kPi * 1600);
    // A curl: a circle of radius 30 with a small cursive loop (a prolate trochoid) at the top.
    std::vector<Vec2> curl;
    for (int i = 0; i < 600; ++i) {
        const double a = 2 * kPi * i / 600;
        if (a > kPi / 2 && a < kPi / 2 + 0.44) continue;  // replaced by the loop
        curl.push_back({30 * std::cos(a), 30 * std::sin(a)});
        if (i == 150)
            for (int j = 1; j <= 100; ++j) {
                const double t = 2 * kPi * j / 100;
                curl.push_back({-(2 * t + 5 * std::sin(t)), 30 + 5 * (1 - std::cos(t))});
            }
    }
    ASSERT_TRUE(find_crossing(curl, true));
    const BSplineCurve k = fit_stroke(curl, true);
    EXPECT_FALSE(find_crossing(k.sample(2000), true));
    EXPECT_NEAR(std::abs(polygon_area(k)), kPi * 900, 0.03 * kPi * 900);
    FitOptions refuse;
    refuse.self_intersection = SelfIntersectionPolicy::refuse;
    EXPECT_THROW(fit_stroke(curl, true, refuse), InvalidInput);
    // A figure eight keeps its larger lobe.
    std::vector<Vec2> eight;
    for (int i = 0; i < 800; ++i) {
        const double a = 2 * kPi * (i + 0.37) / 800;  // the crossing falls between samples
        const double r = std::sin(a) > 0 ? 30 : 15;
        eight.push_back({r * std::sin(2 * a), r * std::sin(a)});
    }
    const BSplineCurve e = fit_stroke(eight, true);
    const auto b = e.bounds();
    EXPECT_GT(b.min.y, -2.0);  // only the upper lobe (radius 30) is left
    EXPECT_NEAR(b.max.y, 30, 1.0);
}

TEST(Fit, BadStrokesAreRefused) {
    const auto expect_refused = [](const std::vector<Vec2>& s, bool closed, const std::string& words) {
        try {
            fit_stroke(s, closed);
            ADD_FAILURE() << "accepted a stroke that should be refused (" << words << ")";
        } catch (const InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    expect_refused({}, false, "empty");
    expect_refused({{1, 1}}, false, "at least 2");
    expect_refused({{1, 1}, {1, 1}, {1, 1.01}}, false, "at least 2");
    expect_refused({{0, 0}, {10, 0}}, true, "at least 3");
    expect_refused({{0, 0}, {NAN, 0}, {10, 0}}, false, "not a finite");
    expect_refused({{0, 0}, {INFINITY, 0}, {10, 0}}, false, "not a finite");
    expect_refused({{0, 0}, {1.5, 0}, {3, 0}}, false, "too short");
    std::vector<Vec2> scribble;  // 40 mm of ink inside a 1 mm box
    for (int i = 0; i < 400; ++i) scribble.push_back({0.5 + 0.5 * std::cos(i * 0.7), 0.5 + 0.5 * std::sin(i * 1.3)});
    expect_refused(scribble, false, "too small");
    std::vector<Vec2> line;  // back and forth along a line: no area
    for (int i = 0; i <= 100; ++i) line.push_back({double(i), 0});
    for (int i = 99; i > 0; --i) line.push_back({double(i), 0.01});
    expect_refused(line, true, "too little area");
}

// Timing is measured in bench/curve_bench.cpp.
TEST(Fit, TwoThousandSampleStrokes) {
    const auto stroke = jittery_circle(50, 2000, 0.25, 99);
    const BSplineCurve c = fit_stroke(stroke, true);
    EXPECT_GE(c.control_point_count(), 8);
    EXPECT_LE(c.control_point_count(), 40);
    const BSplineCurve o = fit_stroke(std::vector<Vec2>(stroke.begin(), stroke.begin() + 1500), false);
    EXPECT_GE(o.control_point_count(), 10);
    EXPECT_LE(o.control_point_count(), 42);
}

// util/polygon.h's three resamplings, on shapes whose samples can be written down by hand.
TEST(Resample, EqualArcStepsOnASquareAndALine) {
    // A 10 mm square, 8 equal steps of 5 mm round it: its corners and the midpoints of its sides.
    const std::vector<Vec2> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const std::vector<Vec2> expected = {{0, 0}, {5, 0}, {10, 0}, {10, 5}, {10, 10}, {5, 10}, {0, 10}, {0, 5}};
    const std::vector<Vec2> got = resample_equal_arc(square, true, 8);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_LT(norm(got[i] - expected[i]), 1e-12) << i;
    // Open, unevenly sampled line of length 9: 3 steps of 3, both ends included, the end exact.
    const std::vector<Vec2> line = {{0, 0}, {1, 0}, {7, 0}, {9, 0}};
    const std::vector<Vec2> open = resample_equal_arc(line, false, 3);
    ASSERT_EQ(open.size(), 4u);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(open[static_cast<std::size_t>(k)].x, 3.0 * k, 1e-12);
    EXPECT_EQ(open.back(), line.back());
    EXPECT_EQ(arc_lengths(line, false), (std::vector<double>{0, 1, 7, 9}));
    EXPECT_EQ(arc_lengths(square, true).back(), 40.0);
}

TEST(Resample, EveryStepFromTheStartAndSubdividedSegmentsKeepCorners) {
    // Every 3 mm along an L of legs 4 and 4 (length 8): 0, 3, then 2 mm up the second leg, the
    // end added after a 2 mm step.
    const std::vector<Vec2> ell = {{0, 0}, {4, 0}, {4, 4}};
    const std::vector<Vec2> every = resample_every(ell, false, 3);
    const std::vector<Vec2> every_expected = {{0, 0}, {3, 0}, {4, 2}, {4, 4}};
    ASSERT_EQ(every.size(), every_expected.size());
    for (std::size_t i = 0; i < every.size(); ++i) EXPECT_LT(norm(every[i] - every_expected[i]), 1e-12) << i;
    // Closed 10 mm square every 5 mm: the corners and midpoints, the start not repeated.
    const std::vector<Vec2> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    EXPECT_EQ(resample_every(square, true, 5).size(), 8u);
    // Subdivided at 3 mm: each leg of 4 in two parts of 2, the corner (4, 0) kept.
    const std::vector<Vec2> sub = subdivide_segments(ell, false, 3);
    const std::vector<Vec2> sub_expected = {{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}};
    ASSERT_EQ(sub.size(), sub_expected.size());
    for (std::size_t i = 0; i < sub.size(); ++i) EXPECT_LT(norm(sub[i] - sub_expected[i]), 1e-12) << i;
    // Closed: back to, not repeating, the start; each side of 10 in four parts of 2.5.
    EXPECT_EQ(subdivide_segments(square, true, 3).size(), 16u);
}
