// Tests of src/core/curve: B-spline evaluation, interpolation (against SciPy reference data),
// knot insertion/removal, control point moves, JSON. Stroke fitting and the resamplings:
// curve_fit_test.cpp.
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

// Max |a(u) - b(u)| over 1000 uniform parameters plus every knot of both curves.
double max_difference(const BSplineCurve& a, const BSplineCurve& b) {
    std::vector<double> us;
    for (int i = 0; i <= 1000; ++i) us.push_back(i / 1000.0);
    for (double k : a.breakpoints()) us.push_back(k);
    for (double k : b.breakpoints()) us.push_back(k);
    double m = 0;
    for (double u : us) m = std::max(m, dist(a.point(u), b.point(u)));
    return m;
}

std::vector<Vec2> random_points(std::mt19937& rng, int n, bool closed) {
    std::uniform_real_distribution<double> step(2.0, 15.0), ang(-kPi, kPi), jit(-6.0, 6.0);
    std::vector<Vec2> p;
    if (closed) {
        for (int i = 0; i < n; ++i) {
            const double a = 2 * kPi * (i + 0.3 * jit(rng) / 6.0) / n, r = 40 + jit(rng);
            p.push_back({r * std::cos(a), r * std::sin(a)});
        }
    } else {
        p.push_back({0, 0});
        for (int i = 1; i < n; ++i) {
            const double a = ang(rng), s = step(rng);
            p.push_back(p.back() + Vec2{s * std::cos(a), s * std::sin(a)});
        }
    }
    return p;
}

Vec2 vec(const nlohmann::json& j) {
    return {j[0].get<double>(), j[1].get<double>()};
}

}  // namespace

// ---------------------------------------------------------------- solvers and interpolation

TEST(Tridiagonal, MatchesDenseSolve) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> off(-1.0, 1.0), rhs(-50, 50);
    for (int n : {1, 2, 3, 5, 17, 60}) {
        for (bool cyclic : {false, true}) {
            if (cyclic && n < 3) continue;
            std::vector<double> a(n), b(n), c(n);
            std::vector<Vec2> r(n);
            Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
            Eigen::MatrixXd y(n, 2);
            for (int i = 0; i < n; ++i) {
                a[i] = off(rng), c[i] = off(rng), b[i] = 2.5 + off(rng);
                r[i] = {rhs(rng), rhs(rng)};
                y(i, 0) = r[i].x, y(i, 1) = r[i].y;
                m(i, i) = b[i];
                if (i > 0) m(i, i - 1) = a[i];
                if (i + 1 < n) m(i, i + 1) = c[i];
            }
            if (cyclic) m(0, n - 1) = a[0], m(n - 1, 0) = c[n - 1];
            const Eigen::MatrixXd x = m.lu().solve(y);
            if (cyclic)
                solve_cyclic_tridiagonal(a, b, c, r);
            else
                solve_tridiagonal(a, b, c, r);
            for (int i = 0; i < n; ++i) {
                EXPECT_NEAR(r[i].x, x(i, 0), 1e-10) << n << " " << cyclic;
                EXPECT_NEAR(r[i].y, x(i, 1), 1e-10);
            }
        }
    }
}

TEST(Interpolate, MatchesScipyReference) {
    std::ifstream in(EASYTOY_SOURCE_DIR "/tests/data/curve_reference.json");
    ASSERT_TRUE(in) << "tests/data/curve_reference.json is missing (run tests/data/gen_curve_reference.py)";
    const nlohmann::json ref = nlohmann::json::parse(in);
    ASSERT_GE(ref["cases"].size(), 8u);
    for (const auto& cs : ref["cases"]) {
        SCOPED_TRACE(cs["name"].get<std::string>());
        const bool closed = cs["closed"].get<bool>();
        std::vector<Vec2> pts;
        for (const auto& p : cs["points"]) pts.push_back(vec(p));
        const auto params = cs["params"].get<std::vector<double>>();
        const auto mine = curve_parameters(pts, closed);
        for (std::size_t i = 0; i < params.size(); ++i) EXPECT_NEAR(mine[i], params[i], 1e-14);
        std::optional<EndDerivatives> ends;
        if (!closed) ends = EndDerivatives{vec(cs["start_derivative"]), vec(cs["end_derivative"])};
        const BSplineCurve c = interpolate(pts, closed, params, ends);
        // Same knots and control points as SciPy's B-spline (closed: the unclamped periodic form).
        const auto knots = cs["knots"].get<std::vector<double>>();
        ASSERT_EQ(c.knots().size(), knots.size());
        for (std::size_t i = 0; i < knots.size(); ++i) EXPECT_NEAR(c.knots()[i], knots[i], 1e-12);
        ASSERT_EQ(c.expanded_points().size(), cs["coefficients"].size());
        for (std::size_t i = 0; i < c.expanded_points().size(); ++i)
            EXPECT_LE(dist(c.expanded_points()[i], vec(cs["coefficients"][i])), 1e-9);
        const auto us = cs["u"].get<std::vector<double>>();
        for (std::size_t i = 0; i < us.size(); ++i) {
            const auto d = c.derivatives(us[i], 2);
            EXPECT_LE(dist(d[0], vec(cs["value"][i])), 1e-9) << "u=" << us[i];
            EXPECT_LE(dist(d[1], vec(cs["d1"][i])), 1e-9 * (1 + norm(d[1]))) << "u=" << us[i];
            EXPECT_LE(dist(d[2], vec(cs["d2"][i])), 1e-9 * (1 + norm(d[2]))) << "u=" << us[i];
        }
        if (closed) expect_c2_at_join(c);
    }
}

TEST(Interpolate, PassesThroughEveryPoint) {
    std::mt19937 rng(11);
    for (bool closed : {false, true})
        for (int n : {2, 3, 4, 5, 8, 13, 40, 200}) {
            if (closed && n < 3) continue;
            const auto pts = random_points(rng, n, closed);
            for (auto kind : {Parameterization::chord_length, Parameterization::centripetal}) {
                const auto u = curve_parameters(pts, closed, kind);
                const BSplineCurve c = interpolate(pts, closed, u);
                EXPECT_EQ(c.is_closed(), closed);
                EXPECT_EQ(c.control_point_count(), closed ? n : n + 2);
                for (int i = 0; i < n; ++i) EXPECT_LE(dist(c.point(u[i]), pts[i]), 1e-9) << n << " " << i;
                if (closed) expect_c2_at_join(c);
            }
            if (!closed) {
                const EndDerivatives e{{100, -20}, {-5, 70}};
                const BSplineCurve c = interpolate(pts, false, {}, e);
                EXPECT_LE(dist(c.derivatives(0.0, 1)[1], e.start), 1e-9);
                EXPECT_LE(dist(c.derivatives(1.0, 1)[1], e.end), 1e-9);
            }
        }
}

TEST(Interpolate, RefusesBadInput) {
    EXPECT_THROW(interpolate({{0, 0}}, false), InvalidInput);
    EXPECT_THROW(interpolate({{0, 0}, {1, 1}}, true), InvalidInput);
    EXPECT_THROW(interpolate({{0, 0}, {0, 0}, {1, 1}}, false), InvalidInput);  // coinciding points
    EXPECT_THROW(interpolate({{0, 0}, {NAN, 1}, {1, 1}}, false), InvalidInput);
    EXPECT_THROW(interpolate({{0, 0}, {1, 0}, {1, 1}}, false, {0, 0.7, 0.5}), InvalidInput);
    EXPECT_THROW(interpolate({{0, 0}, {1, 0}, {1, 1}}, true, {0, 0.5, 1.0}), InvalidInput);
    EXPECT_THROW(interpolate({{0, 0}, {1, 0}, {1, 1}}, true, {}, EndDerivatives{}), InvalidInput);
}

// ---------------------------------------------------------------- evaluation and queries

TEST(BSpline, FactoriesValidate) {
    EXPECT_THROW(BSplineCurve::open({{0, 0}, {1, 0}, {2, 0}}, {0, 0, 0, 0, 1, 1, 1}), InvalidInput);
    EXPECT_THROW(BSplineCurve::open({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {0, 0, 0, 0, 1, 1, 1}), InvalidInput);
    EXPECT_THROW(BSplineCurve::open({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, {0, 0, 0, 0, 1, 1, 1, 1, 1}),
                 InvalidInput);
    EXPECT_THROW(BSplineCurve::closed({{0, 0}, {1, 0}, {2, 1}}, {0, 0.5, 0.5, 1}), InvalidInput);
    EXPECT_THROW(BSplineCurve::closed({{0, 0}, {1, 0}, {2, 1}}, {0, 0.5, 1}), InvalidInput);
    EXPECT_NO_THROW(BSplineCurve::closed({{0, 0}, {1, 0}, {2, 1}}, {0, 0.2, 0.5, 1}));
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
    std::mt19937 rng(3);
    for (bool closed : {false, true}) {
        const BSplineCurve c = interpolate(random_points(rng, 9, closed), closed);
        for (double u : {0.013, 0.21, 0.5, 0.77, 0.97}) {
            const double h = 1e-5;
            const auto d = c.derivatives(u, 3), dp = c.derivatives(u + h, 3), dm = c.derivatives(u - h, 3);
            EXPECT_LE(dist(d[0], c.point(u)), 1e-12);
            for (int k = 1; k <= 3; ++k) {
                const Vec2 fd = (1.0 / (2 * h)) * (dp[k - 1] - dm[k - 1]);
                EXPECT_LE(dist(d[k], fd), 1e-5 * (1 + norm(d[k]))) << "order " << k << " u " << u;
            }
        }
    }
}

TEST(BSpline, LengthClosestBoundsAndSampling) {
    // An interpolated circle of radius 30: length 2 pi r, bounds +-30.
    std::vector<Vec2> pts;
    for (int i = 0; i < 24; ++i) pts.push_back({30 * std::cos(2 * kPi * i / 24), 30 * std::sin(2 * kPi * i / 24)});
    const BSplineCurve c = interpolate(pts, true);
    EXPECT_NEAR(c.length(), 2 * kPi * 30, 0.01);
    EXPECT_NEAR(c.length(0, 0.3) + c.length(0.3, 1), c.length(), 1e-9);
    const double s = 0.37 * c.length();
    EXPECT_NEAR(c.length(0, c.parameter_at_length(s)), s, 1e-8);
    const auto b = c.bounds();
    EXPECT_NEAR(b.width(), 60, 0.02);
    EXPECT_NEAR(b.size(), 60, 0.02);
    for (const Vec2& p : c.sample(5000)) {
        EXPECT_GE(p.x, b.min.x - 1e-9);
        EXPECT_LE(p.x, b.max.x + 1e-9);
        EXPECT_GE(p.y, b.min.y - 1e-9);
        EXPECT_LE(p.y, b.max.y + 1e-9);
    }
    const auto even = c.sample_by_length(100);
    for (std::size_t i = 0; i < even.size(); ++i)
        EXPECT_NEAR(dist(even[i], even[(i + 1) % even.size()]), c.length() / 100, 0.01);
    // Closest point against brute force.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> q(-50, 50);
    const auto dense = c.sample(20000);
    for (int t = 0; t < 50; ++t) {
        const Vec2 p{q(rng), q(rng)};
        double brute = INFINITY;
        for (const Vec2& d : dense) brute = std::min(brute, dist(d, p));
        const ClosestPoint cp = c.closest_point(p);
        EXPECT_LE(cp.distance, brute + 1e-9);
        EXPECT_NEAR(cp.distance, dist(c.point(cp.u), p), 1e-9);
    }
    // Polyline chords stay within tolerance.
    std::vector<double> us;
    const auto poly = c.polyline(0.01, &us);
    ASSERT_EQ(poly.size(), us.size());
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const double u0 = us[i], u1 = i + 1 < us.size() ? us[i + 1] : 1.0;
        const Vec2 mid = c.point(0.5 * (u0 + u1));
        const Vec2 a = poly[i], e = poly[(i + 1) % poly.size()];
        const double t = std::clamp(dot(mid - a, e - a) / dot(e - a, e - a), 0.0, 1.0);
        EXPECT_LE(dist(mid, a + t * (e - a)), 0.0101);
    }
}

// ---------------------------------------------------------------- knot insertion and removal

TEST(Knots, InsertionIsExact) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> uu(0.0, 1.0);
    for (bool closed : {false, true})
        for (int n : {3, 4, 7, 20}) {
            const BSplineCurve original = interpolate(random_points(rng, n, closed), closed);
            BSplineCurve c = original;
            std::vector<double> at{0.001, 0.999, 0.5};
            for (int k = 0; k < 20; ++k) at.push_back(uu(rng));
            for (double u : at) {
                const int before = c.control_point_count();
                const int idx = insert_knot(c, u);
                EXPECT_EQ(c.control_point_count(), before + 1);
                EXPECT_GE(idx, 0);
                EXPECT_LT(idx, c.control_point_count());
                if (closed) expect_c2_at_join(c);
            }
            EXPECT_LE(max_difference(original, c), 1e-9) << closed << " " << n;
        }
}

TEST(Knots, InsertionRefusesExistingKnotsAndBadParameters) {
    std::mt19937 rng(2);
    BSplineCurve open = interpolate(random_points(rng, 6, false), false);
    const double k = open.breakpoints()[2];
    EXPECT_THROW(insert_knot(open, k), InvalidInput);
    EXPECT_THROW(insert_knot(open, 0.0), InvalidInput);
    EXPECT_THROW(insert_knot(open, 1.0), InvalidInput);
    EXPECT_THROW(insert_knot(open, NAN), InvalidInput);
    BSplineCurve closed = interpolate(random_points(rng, 6, true), true);
    EXPECT_THROW(insert_knot(closed, 1.0), InvalidInput);  // the knot at 0 = 1
    EXPECT_NO_THROW(insert_knot(closed, 1.25));            // taken modulo 1
}

TEST(Knots, RemovalStaysWithinItsReportedBound) {
    std::mt19937 rng(23);
    for (bool closed : {false, true})
        for (int n : {4, 6, 12, 30}) {
            const BSplineCurve original = interpolate(random_points(rng, n, closed), closed);
            for (int i = closed ? 0 : 1; i < original.control_point_count() - (closed ? 0 : 1); ++i) {
                BSplineCurve c = original;
                const double predicted = removal_deviation(c, i);
                const double reported = remove_control_point(c, i);
                EXPECT_EQ(reported, predicted);
                EXPECT_EQ(c.control_point_count(), original.control_point_count() - 1);
                const double actual = max_difference(original, c);
                EXPECT_LE(actual, reported * (1 + 1e-6) + 1e-9) << closed << " n=" << n << " i=" << i;
                EXPECT_GE(actual, reported * 0.98 - 1e-9) << "the bound should be tight";
                if (closed) expect_c2_at_join(c);
            }
        }
}

TEST(Knots, InsertThenRemoveIsExact) {
    std::mt19937 rng(29);
    for (bool closed : {false, true}) {
        const BSplineCurve original = interpolate(random_points(rng, 10, closed), closed);
        for (double u : {0.03, 0.31, 0.62, 0.97}) {
            BSplineCurve c = original;
            const int idx = insert_knot(c, u);
            const double dev = remove_control_point(c, idx);
            EXPECT_LE(dev, 1e-9);
            EXPECT_LE(max_difference(original, c), 1e-9);
            EXPECT_EQ(c.control_point_count(), original.control_point_count());
        }
    }
}

TEST(Knots, RemovalRefusals) {
    std::mt19937 rng(31);
    BSplineCurve open = interpolate(random_points(rng, 4, false), false);  // 6 control points
    EXPECT_THROW(remove_control_point(open, 0), InvalidInput);
    EXPECT_THROW(remove_control_point(open, 5), InvalidInput);
    EXPECT_THROW(remove_control_point(open, 6), InvalidInput);
    EXPECT_THROW(remove_control_point(open, -1), InvalidInput);
    remove_control_point(open, 2);
    remove_control_point(open, 1);
    EXPECT_EQ(open.control_point_count(), 4);
    EXPECT_THROW(remove_control_point(open, 1), InvalidInput);  // a cubic needs 4
    BSplineCurve closed = interpolate(random_points(rng, 5, true), true);
    remove_control_point(closed, 0);
    remove_control_point(closed, 0);
    EXPECT_EQ(closed.control_point_count(), 3);
    EXPECT_THROW(remove_control_point(closed, 1), InvalidInput);
    expect_c2_at_join(closed);
}

TEST(Knots, MovingAControlPointIsLocalAndKeepsTheJoinC2) {
    std::mt19937 rng(37);
    for (bool closed : {false, true}) {
        const BSplineCurve original = interpolate(random_points(rng, 12, closed), closed);
        for (int i : {0, 1, 2, 7}) {
            BSplineCurve c = original;
            c.move_control_point(i, c.control_point(i) + Vec2{5, -3});
            EXPECT_LE(dist(c.control_point(i), original.control_point(i) + Vec2{5, -3}), 1e-12);
            if (closed) expect_c2_at_join(c);
            // Outside the support [knot i, knot i+4] the curve does not move.
            const auto k = c.knots();
            for (int t = 0; t <= 200; ++t) {
                const double u = t / 200.0;
                const auto in = [&](double v) { return v >= k[i] && v <= k[i + 4]; };
                const bool inside = in(u) || (closed && (in(u + 1) || in(u - 1)));
                if (!inside) {
                    EXPECT_LE(dist(c.point(u), original.point(u)), 1e-12) << closed << i << " " << u;
                }
            }
        }
        BSplineCurve c = original;
        EXPECT_THROW(c.move_control_point(-1, {0, 0}), InvalidInput);
        EXPECT_THROW(c.move_control_point(c.control_point_count(), {0, 0}), InvalidInput);
        EXPECT_THROW(c.move_control_point(0, {INFINITY, 0}), InvalidInput);
    }
}

// ---------------------------------------------------------------- JSON

TEST(CurveJson, RoundTripIsBitExact) {
    std::mt19937 rng(43);
    for (bool closed : {false, true}) {
        BSplineCurve c = interpolate(random_points(rng, 11, closed), closed);
        insert_knot(c, 0.1234567890123);
        const std::string text = nlohmann::json(c).dump();
        const BSplineCurve back = nlohmann::json::parse(text).get<BSplineCurve>();
        ASSERT_EQ(back.is_closed(), closed);
        ASSERT_EQ(back.knots().size(), c.knots().size());
        for (std::size_t i = 0; i < c.knots().size(); ++i) EXPECT_EQ(back.knots()[i], c.knots()[i]);
        ASSERT_EQ(back.expanded_points().size(), c.expanded_points().size());
        for (std::size_t i = 0; i < c.expanded_points().size(); ++i)
            EXPECT_TRUE(back.expanded_points()[i] == c.expanded_points()[i]);
    }
}

TEST(CurveJson, MalformedJsonIsRefused) {
    using nlohmann::json;
    const auto bad = [](const json& j) { EXPECT_THROW(j.get<BSplineCurve>(), InvalidInput) << j.dump(); };
    bad(json::array());
    bad(json{{"closed", true}});
    bad(json{{"closed", "yes"}, {"knots", json::array()}, {"control_points", json::array()}});
    bad(json{
        {"degree", 2}, {"closed", false}, {"knots", {0, 0, 0, 1, 1, 1}}, {"control_points", {{0, 0}, {1, 1}, {2, 0}}}});
    bad(json{{"closed", true}, {"knots", {0, 0.5, 1}}, {"control_points", {{0, 0}, {1, 1}, {2, 0}}}});
    bad(json{{"closed", true}, {"knots", {0, 0.3, 0.6, 1}}, {"control_points", {{0, 0}, {1}, {2, 0}}}});
}
