#include "core/curve/bspline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/curve/basis.h"
#include "core/util/errors.h"
#include "core/util/finite.h"

namespace easytoy {

namespace {

constexpr int kP = BSplineCurve::kDegree;

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

void check_points(const std::vector<Vec2>& pts, const char* what) {
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (!finite(pts[i]))
            throw InvalidInput(std::string(what) + ": control point " + std::to_string(i) + " is not finite");
}

// 5-point Gauss–Legendre on [-1, 1].
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};

}  // namespace

double periodic_knot(std::span<const double> breakpoints, int i) {
    const int k = static_cast<int>(breakpoints.size()) - 1;
    const int j = i - kP;
    int q = j / k;
    int r = j - q * k;
    if (r < 0) {
        r += k;
        --q;
    }
    return breakpoints[static_cast<std::size_t>(r)] + q;
}

BSplineCurve BSplineCurve::open(std::vector<Vec2> control_points, std::vector<double> knots) {
    const std::size_t n = control_points.size();
    if (n < 4)
        throw InvalidInput("an open cubic B-spline needs at least 4 control points (got " + std::to_string(n) + ")");
    if (knots.size() != n + 4)
        throw InvalidInput("an open cubic B-spline with " + std::to_string(n) + " control points needs " +
                           std::to_string(n + 4) + " knots (got " + std::to_string(knots.size()) + ")");
    check_points(control_points, "open B-spline");
    for (int i = 0; i < 4; ++i)
        if (knots[static_cast<std::size_t>(i)] != 0.0 || knots[n + static_cast<std::size_t>(i)] != 1.0)
            throw InvalidInput("an open B-spline's knot vector must start with four 0 and end with four 1");
    for (std::size_t i = 4; i < n; ++i) {
        if (!std::isfinite(knots[i]) || !(knots[i] > knots[i - 1]) || !(knots[i] < 1.0))
            throw InvalidInput("open B-spline: interior knot " + std::to_string(i) + " (" + num(knots[i]) +
                               ") must be finite, simple and strictly between its neighbours in (0, 1)");
    }
    BSplineCurve c;
    c.closed_ = false;
    c.knots_ = std::move(knots);
    c.points_ = std::move(control_points);
    return c;
}

BSplineCurve BSplineCurve::closed(std::vector<Vec2> control_points, std::vector<double> breakpoints) {
    const std::size_t k = control_points.size();
    if (k < 3)
        throw InvalidInput("a closed cubic B-spline needs at least 3 control points (got " + std::to_string(k) + ")");
    if (breakpoints.size() != k + 1)
        throw InvalidInput("a closed cubic B-spline with " + std::to_string(k) + " control points needs " +
                           std::to_string(k + 1) + " breakpoints (got " + std::to_string(breakpoints.size()) + ")");
    check_points(control_points, "closed B-spline");
    if (breakpoints.front() != 0.0 || breakpoints.back() != 1.0)
        throw InvalidInput("a closed B-spline's breakpoints must start at 0 and end at 1");
    for (std::size_t i = 1; i <= k; ++i)
        if (!std::isfinite(breakpoints[i]) || !(breakpoints[i] > breakpoints[i - 1]))
            throw InvalidInput("closed B-spline: breakpoint " + std::to_string(i) + " (" + num(breakpoints[i]) +
                               ") must be finite and larger than the one before");
    BSplineCurve c;
    c.closed_ = true;
    c.knots_.resize(k + 7);
    for (std::size_t i = 0; i < k + 7; ++i) c.knots_[i] = periodic_knot(breakpoints, static_cast<int>(i));
    c.points_ = std::move(control_points);
    for (std::size_t i = 0; i < kP; ++i) c.points_.push_back(c.points_[i % k]);
    return c;
}

int BSplineCurve::control_point_count() const {
    return static_cast<int>(points_.size()) - (closed_ ? kP : 0);
}

std::vector<Vec2> BSplineCurve::control_points() const {
    return {points_.begin(), points_.begin() + control_point_count()};
}

std::vector<double> BSplineCurve::breakpoints() const {
    if (empty()) return {};
    return {knots_.begin() + kP, knots_.end() - kP};
}

void BSplineCurve::move_control_point(int i, Vec2 p) {
    const int count = control_point_count();
    if (i < 0 || i >= count)
        throw InvalidInput("control point " + std::to_string(i) + " does not exist (the curve has " +
                           std::to_string(count) + ")");
    if (!finite(p)) throw InvalidInput("control point " + std::to_string(i) + " cannot move to a non-finite position");
    points_[static_cast<std::size_t>(i)] = p;
    if (closed_ && i < kP) points_[static_cast<std::size_t>(i) + static_cast<std::size_t>(count)] = p;
}

double BSplineCurve::wrap(double u) const {
    if (!closed_) return std::clamp(u, 0.0, 1.0);
    if (u >= 0.0 && u <= 1.0) return u;
    return u - std::floor(u);
}

std::array<Vec2, 4> BSplineCurve::derivatives_in_span(int span, double u, int order) const {
    const auto n = basis_derivatives(knots_.data(), span, u, order);
    std::array<Vec2, 4> d{};
    for (int k = 0; k <= order; ++k)
        for (int j = 0; j <= kP; ++j)
            d[k] = d[k] + n[k][j] * points_[static_cast<std::size_t>(span) - kP + static_cast<std::size_t>(j)];
    return d;
}

Vec2 BSplineCurve::point(double u) const {
    u = wrap(u);
    const int s = find_span(knots_, last_index(), u);
    const auto n = basis_functions(knots_.data(), s, u);
    Vec2 c;
    for (int j = 0; j <= kP; ++j)
        c = c + n[j] * points_[static_cast<std::size_t>(s) - kP + static_cast<std::size_t>(j)];
    return c;
}

std::array<Vec2, 4> BSplineCurve::derivatives(double u, int order) const {
    u = wrap(u);
    return derivatives_in_span(find_span(knots_, last_index(), u), u, std::clamp(order, 0, kP));
}

double BSplineCurve::curvature(double u) const {
    const auto d = derivatives(u, 2);
    const double speed = norm(d[1]);
    if (!(speed > 0)) return 0.0;
    return cross(d[1], d[2]) / (speed * speed * speed);
}

std::vector<Vec2> BSplineCurve::sample(int n) const {
    n = std::max(n, 2);
    std::vector<Vec2> out(static_cast<std::size_t>(n));
    const double denom = closed_ ? n : n - 1;
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = point(i / denom);
    return out;
}

std::vector<Vec2> BSplineCurve::polyline(double tolerance_mm, std::vector<double>* params) const {
    std::vector<Vec2> out;
    std::vector<double> us;
    const double tol2 = tolerance_mm * tolerance_mm;
    const auto dist2_to_chord = [](Vec2 p, Vec2 a, Vec2 b) {
        const Vec2 ab = b - a;
        const double l2 = dot(ab, ab);
        const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
        const Vec2 d = p - (a + t * ab);
        return dot(d, d);
    };
    // Iterative bisection with an explicit stack keeps the output in parameter order.
    struct Piece {
        double a, b;
        Vec2 pa, pb;
        int depth;
    };
    std::vector<Piece> stack;
    for (int s = kP; s <= last_index(); ++s) {
        const double a = knots_[static_cast<std::size_t>(s)], b = knots_[static_cast<std::size_t>(s) + 1];
        if (!(b > a)) continue;
        const auto at = [&](double u) { return derivatives_in_span(s, u, 0)[0]; };
        for (int q = 4; q-- > 0;) {
            const double qa = a + (b - a) * q / 4.0, qb = q == 3 ? b : a + (b - a) * (q + 1) / 4.0;
            stack.push_back({qa, qb, at(qa), at(qb), 0});
        }
        while (!stack.empty()) {
            const Piece pc = stack.back();
            stack.pop_back();
            const double m = 0.5 * (pc.a + pc.b);
            const Vec2 pm = at(m);
            if (pc.depth < 10 && dist2_to_chord(pm, pc.pa, pc.pb) > tol2) {
                stack.push_back({m, pc.b, pm, pc.pb, pc.depth + 1});
                stack.push_back({pc.a, m, pc.pa, pm, pc.depth + 1});
            } else {
                out.push_back(pc.pa);
                us.push_back(pc.a);
            }
        }
    }
    if (!closed_) {
        out.push_back(points_.back());
        us.push_back(1.0);
    }
    if (params) *params = std::move(us);
    return out;
}

double BSplineCurve::span_length(int span, double a, double b) const {
    const auto speed = [&](double u) { return norm(derivatives_in_span(span, u, 1)[1]); };
    const auto gauss = [&](double lo, double hi) {
        const double c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
        double s = 0;
        for (int i = 0; i < 5; ++i) s += kGaussW[i] * speed(c + h * kGaussX[i]);
        return s * h;
    };
    // Adaptive: accept a piece when one rule and its two halves agree.
    struct Piece {
        double lo, hi, whole;
        int depth;
    };
    double total = 0;
    Piece stack[64];
    int top = 0;
    stack[top++] = {a, b, gauss(a, b), 0};
    while (top > 0) {
        const Piece pc = stack[--top];
        const double m = 0.5 * (pc.lo + pc.hi);
        const double l = gauss(pc.lo, m), r = gauss(m, pc.hi);
        if (pc.depth >= 20 || top >= 62 || std::abs(l + r - pc.whole) <= 1e-13 * (1.0 + std::abs(pc.whole)))
            total += l + r;
        else {
            stack[top++] = {m, pc.hi, r, pc.depth + 1};
            stack[top++] = {pc.lo, m, l, pc.depth + 1};
        }
    }
    return total;
}

double BSplineCurve::length() const {
    return length(0.0, 1.0);
}

double BSplineCurve::length(double u0, double u1) const {
    u0 = std::clamp(u0, 0.0, 1.0);
    u1 = std::clamp(u1, 0.0, 1.0);
    if (!(u1 > u0)) return 0.0;
    double total = 0;
    for (int s = kP; s <= last_index(); ++s) {
        const double a = std::max(u0, knots_[static_cast<std::size_t>(s)]);
        const double b = std::min(u1, knots_[static_cast<std::size_t>(s) + 1]);
        if (b > a) total += span_length(s, a, b);
    }
    return total;
}

double BSplineCurve::parameter_at_length(double s) const {
    if (!(s > 0)) return 0.0;
    // Find the span, then Newton on length(a, u) = rest with a bisection safeguard.
    double rest = s;
    for (int k = kP; k <= last_index(); ++k) {
        const double a = knots_[static_cast<std::size_t>(k)], b = knots_[static_cast<std::size_t>(k) + 1];
        if (!(b > a)) continue;
        const double len = span_length(k, a, b);
        if (rest > len && k < last_index()) {
            rest -= len;
            continue;
        }
        if (rest >= len) return b;
        double lo = a, hi = b, u = a + (b - a) * rest / len;
        for (int it = 0; it < 50; ++it) {
            const double f = span_length(k, a, u) - rest;
            if (std::abs(f) <= 1e-12 * (1.0 + s)) break;
            if (f > 0)
                hi = u;
            else
                lo = u;
            const double speed = norm(derivatives_in_span(k, u, 1)[1]);
            double next = speed > 0 ? u - f / speed : 0.5 * (lo + hi);
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            u = next;
        }
        return u;
    }
    return 1.0;
}

std::vector<Vec2> BSplineCurve::sample_by_length(int n) const {
    n = std::max(n, 2);
    // Cumulative length over a table of 16 pieces per span, linear inversion, then Newton steps
    // inside the piece (one span, so the speed is smooth there).
    constexpr int kPieces = 16;
    struct Entry {
        double u, cum;
        int span;
    };
    std::vector<Entry> table{{0.0, 0.0, kP}};
    for (int k = kP; k <= last_index(); ++k) {
        const double a = knots_[static_cast<std::size_t>(k)], b = knots_[static_cast<std::size_t>(k) + 1];
        if (!(b > a)) continue;
        for (int q = 1; q <= kPieces; ++q) {
            const double lo = table.back().u, hi = q == kPieces ? b : a + (b - a) * q / kPieces;
            table.push_back({hi, table.back().cum + span_length(k, lo, hi), k});
        }
    }
    const double total = table.back().cum;
    std::vector<Vec2> out(static_cast<std::size_t>(n));
    const double denom = closed_ ? n : n - 1;
    std::size_t j = 1;
    for (int i = 0; i < n; ++i) {
        const double target = total * i / denom;
        while (j + 1 < table.size() && table[j].cum < target) ++j;
        const Entry& lo = table[j - 1];
        const Entry& hi = table[j];
        const double seg = hi.cum - lo.cum;
        double u = lo.u + (seg > 0 ? (target - lo.cum) / seg : 0.0) * (hi.u - lo.u);
        for (int it = 0; it < 3; ++it) {
            const double speed = norm(derivatives_in_span(hi.span, u, 1)[1]);
            if (!(speed > 0)) break;
            const double have = lo.cum + span_length(hi.span, lo.u, u);
            u = std::clamp(u - (have - target) / speed, lo.u, hi.u);
        }
        out[static_cast<std::size_t>(i)] = derivatives_in_span(hi.span, u, 0)[0];
    }
    return out;
}

ClosestPoint BSplineCurve::closest_point(Vec2 p) const {
    struct Candidate {
        double u, d2;
    };
    std::vector<Candidate> samples;
    const int per_span = 8;
    for (int k = kP; k <= last_index(); ++k) {
        const double a = knots_[static_cast<std::size_t>(k)], b = knots_[static_cast<std::size_t>(k) + 1];
        if (!(b > a)) continue;
        for (int q = 0; q < per_span; ++q) {
            const double u = a + (b - a) * q / per_span;
            const Vec2 d = derivatives_in_span(k, u, 0)[0] - p;
            samples.push_back({u, dot(d, d)});
        }
    }
    {
        const Vec2 d = point(1.0) - p;
        samples.push_back({1.0, dot(d, d)});
    }
    // Local minima of the sampled distance are the Newton starts; keep the best few.
    std::vector<Candidate> starts;
    const std::size_t m = samples.size();
    for (std::size_t i = 0; i < m; ++i) {
        const bool has_prev = closed_ || i > 0, has_next = closed_ || i + 1 < m;
        const double prev = has_prev ? samples[(i + m - 1) % m].d2 : INFINITY;
        const double next = has_next ? samples[(i + 1) % m].d2 : INFINITY;
        if (samples[i].d2 <= prev && samples[i].d2 <= next) starts.push_back(samples[i]);
    }
    std::sort(starts.begin(), starts.end(), [](const Candidate& a, const Candidate& b) { return a.d2 < b.d2; });
    if (starts.size() > 4) starts.resize(4);
    ClosestPoint best;
    best.distance = INFINITY;
    for (const Candidate& c : starts) {
        double u = c.u;
        for (int it = 0; it < 30; ++it) {
            const auto d = derivatives(u, 2);
            const Vec2 diff = d[0] - p;
            const double f = dot(d[1], diff);
            const double fp = dot(d[2], diff) + dot(d[1], d[1]);
            if (!(fp > 0)) break;
            double next = u - f / fp;
            if (closed_)
                next -= std::floor(next);
            else
                next = std::clamp(next, 0.0, 1.0);
            const double step = std::abs(next - u);
            u = next;
            if (step < 1e-15) break;
        }
        const Vec2 q = point(u);
        const double dist = norm(q - p);
        if (dist < best.distance) best = {u, q, dist};
        const double ds = std::sqrt(c.d2);  // the sample itself, in case Newton wandered off
        if (ds < best.distance) best = {c.u, point(c.u), ds};
    }
    return best;
}

CurveBounds BSplineCurve::bounds() const {
    CurveBounds b{points_.empty() ? Vec2{} : point(0.0), points_.empty() ? Vec2{} : point(0.0)};
    const auto include = [&](Vec2 q) {
        b.min = {std::min(b.min.x, q.x), std::min(b.min.y, q.y)};
        b.max = {std::max(b.max.x, q.x), std::max(b.max.y, q.y)};
    };
    for (int k = kP; k <= last_index(); ++k) {
        const double a = knots_[static_cast<std::size_t>(k)], e = knots_[static_cast<std::size_t>(k) + 1];
        if (!(e > a)) continue;
        const auto d = derivatives_in_span(k, a, 3);
        include(derivatives_in_span(k, e, 0)[0]);
        // On the span, C'(a + t) = d1 + d2 t + d3 t^2 / 2 exactly (a cubic has no higher terms).
        for (int axis = 0; axis < 2; ++axis) {
            const double c0 = axis == 0 ? d[1].x : d[1].y, c1 = axis == 0 ? d[2].x : d[2].y,
                         c2 = 0.5 * (axis == 0 ? d[3].x : d[3].y);
            double roots[2];
            int nr = 0;
            if (std::abs(c2) > 1e-300) {
                const double disc = c1 * c1 - 4 * c2 * c0;
                if (disc >= 0) {
                    const double sq = std::sqrt(disc);
                    const double qq = -0.5 * (c1 + (c1 >= 0 ? sq : -sq));
                    roots[nr++] = qq / c2;
                    if (qq != 0) roots[nr++] = c0 / qq;
                }
            } else if (std::abs(c1) > 1e-300) {
                roots[nr++] = -c0 / c1;
            }
            for (int r = 0; r < nr; ++r)
                if (roots[r] > 0 && roots[r] < e - a) include(derivatives_in_span(k, a + roots[r], 0)[0]);
        }
    }
    return b;
}

}  // namespace easytoy
