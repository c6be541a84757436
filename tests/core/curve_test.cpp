// Tests of src/core/curve: B-spline evaluation, interpolation (against SciPy reference data),
// stroke fitting, knot insertion/removal, control point moves, JSON.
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

using namespace easytoy;

namespace {

constexpr double kPi = std::numbers::pi;

double dist(Vec2 a, Vec2 b) {
    return norm(a - b);
}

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

// Value and derivatives at the join of a closed curve must agree from both sides.
void expect_c2_at_join(const BSplineCurve& c) {
    ASSERT_TRUE(c.is_closed());
    const auto d0 = c.derivatives(0.0, 2), d1 = c.derivatives(1.0, 2);
    for (int k = 0; k <= 2; ++k) {
        const double scale = 1.0 + norm(d0[k]);
        EXPECT_LE(dist(d0[k], d1[k]), 1e-9 * scale) << "derivative " << k;
    }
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
