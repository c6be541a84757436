#include "core/curve/fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/curve/stroke_loops.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"

namespace easytoy {

namespace {

std::string mm(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// The point at arc length t along the polyline with cumulative lengths s.
Vec2 point_at(const std::vector<Vec2>& p, const std::vector<double>& s, double t) {
    const std::size_t n = p.size();
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
    if (i + 1 >= s.size()) return p[(s.size() - 1) % n];
    const double seg = s[i + 1] - s[i];
    const double f = seg > 0 ? (t - s[i]) / seg : 0.0;
    return p[i] + f * (p[(i + 1) % n] - p[i]);
}

// `count` equal arc-length steps: open polylines give count+1 points (both ends), closed ones
// give count points (the start is not repeated). The fit's own rounding (total·k/count, the end
// pinned), not util/polygon.h's resample_equal_arc, which differs in the last bit: the strokes a
// user draws feed inflate, seams and the pattern, and with the shared one the first-toy test's
// bear nested on 3 A4 pages instead of 2 (gui.first_toy).
std::vector<Vec2> resample_stroke(const std::vector<Vec2>& p, bool closed, int count) {
    const std::vector<double> s = arc_lengths(p, closed);
    const double total = s.back();
    const std::size_t n = p.size();
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(count) + 1);
    std::size_t i = 0;
    const int m = closed ? count : count + 1;
    for (int k = 0; k < m; ++k) {
        const double t = total * k / count;
        while (i + 2 < s.size() && s[i + 1] <= t) ++i;
        const double seg = s[i + 1] - s[i];
        const double f = seg > 0 ? std::clamp((t - s[i]) / seg, 0.0, 1.0) : 0.0;
        out.push_back(p[i] + f * (p[(i + 1) % n] - p[i]));
    }
    if (!closed) out.back() = p.back();
    return out;
}

int resample_count(double length, const FitOptions& o) {
    const double steps = std::ceil(length / std::max(o.resample_spacing_mm, 1e-6));
    return static_cast<int>(std::clamp(steps, 64.0, 4096.0));
}

// Binomial (1 2 1)/4 passes: each adds h^2/2 to the variance of a Gaussian filter. Open polylines
// keep their end points.
void smooth(std::vector<Vec2>& p, bool closed, int passes) {
    const std::size_t n = p.size();
    if (n < 3) return;
    std::vector<Vec2> q(n);
    const auto filter = [](Vec2 a, Vec2 m, Vec2 b) { return 0.25 * (a + b) + 0.5 * m; };
    for (int it = 0; it < passes; ++it) {
        for (std::size_t i = 1; i + 1 < n; ++i) q[i] = filter(p[i - 1], p[i], p[i + 1]);
        q[0] = closed ? filter(p[n - 1], p[0], p[1]) : p[0];
        q[n - 1] = closed ? filter(p[n - 2], p[n - 1], p[0]) : p[n - 1];
        p.swap(q);
    }
}

struct Picked {
    std::vector<Vec2> points;
    std::vector<double> arc;  // arc length of every point along the smoothed polyline
};

// Places interpolation points by equidistributing a density of "length + turning" (see fit.h).
Picked pick_points(const std::vector<Vec2>& p, bool closed, const FitOptions& o) {
    const int n = static_cast<int>(p.size());
    const std::vector<double> s = arc_lengths(p, closed);
    const double total = s.back();
    const int segs = closed ? n : n - 1;
    const double h = total / segs;
    // Turning at vertex i, measured between the chords p(i-c) -> p(i) and p(i) -> p(i+c) of about
    // turn_window_mm / 2 each: the chords average the jitter away, and the turning of a corner is
    // spread over the window with its total kept (the integral of |turning| / (c h) is the angle).
    const double window = std::min(o.turn_window_mm, total / 4);
    const int c = std::clamp(static_cast<int>(std::lround(window / (2 * h))), 1, std::max(1, n / 8));
    const double max_turn = o.max_turn_deg * std::numbers::pi / 180.0;
    const auto at = [&](int i) -> Vec2 {
        if (closed) return p[static_cast<std::size_t>(((i % n) + n) % n)];
        return p[static_cast<std::size_t>(std::clamp(i, 0, n - 1))];
    };
    std::vector<double> rho(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const Vec2 d0 = at(i) - at(i - c), d1 = at(i + c) - at(i);
        const double turn = (norm(d0) > 0 && norm(d1) > 0) ? std::abs(std::atan2(cross(d0, d1), dot(d0, d1))) : 0.0;
        rho[static_cast<std::size_t>(i)] = 1.0 / o.max_span_mm + turn / (c * h) / max_turn;
    }
    // Budget at every vertex (trapezoid rule on each segment).
    std::vector<double> budget(s.size(), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i)
        budget[i] = budget[i - 1] + 0.5 * (rho[i - 1] + rho[i % static_cast<std::size_t>(n)]) * (s[i] - s[i - 1]);
    const double whole = budget.back();
    int spans = static_cast<int>(std::lround(whole));
    if (closed)
        spans = std::clamp(spans, std::max(3, o.min_points), std::max(3, o.max_points));
    else
        spans = std::clamp(spans, std::max(1, o.min_points - 1), std::max(1, o.max_points - 1));
    Picked out;
    const int count = closed ? spans : spans + 1;
    std::size_t i = 0;
    for (int k = 0; k < count; ++k) {
        if (!closed && k == spans) {
            out.points.push_back(p.back());
            out.arc.push_back(total);
            break;
        }
        const double target = whole * k / spans;
        while (i + 2 < budget.size() && budget[i + 1] <= target) ++i;
        const double seg = budget[i + 1] - budget[i];
        const double f = seg > 0 ? std::clamp((target - budget[i]) / seg, 0.0, 1.0) : 0.0;
        const Vec2 a = p[i], b = p[(i + 1) % static_cast<std::size_t>(n)];
        out.points.push_back(a + f * (b - a));
        out.arc.push_back(s[i] + f * (s[i + 1] - s[i]));
    }
    return out;
}

// Unit tangent at one end of the polyline: derivative of the parabola through the end, the
// polyline point half way to the next interpolation point, and that point.
Vec2 end_direction(const std::vector<Vec2>& p, const std::vector<double>& s, Vec2 end, Vec2 next, double arc_end,
                   double arc_next) {
    const Vec2 mid = point_at(p, s, 0.5 * (arc_end + arc_next));
    Vec2 d = (-3.0) * end + 4.0 * mid - next;
    if (!(norm(d) > 1e-12 * (1.0 + norm(next - end)))) d = next - end;
    const double l = norm(d);
    return l > 0 ? (1.0 / l) * d : Vec2{1, 0};
}

void check_extent(const std::vector<Vec2>& p, bool closed, const FitOptions& o) {
    const double length = arc_lengths(p, closed).back();
    if (length < o.min_length_mm)
        throw InvalidInput("the stroke is too short to make a curve (" + mm(length) + " mm; at least " +
                           mm(o.min_length_mm) + " mm)");
    Vec2 lo = p[0], hi = p[0];
    for (const Vec2& q : p) {
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    }
    const double size = std::max(hi.x - lo.x, hi.y - lo.y);
    if (size < o.min_size_mm)
        throw InvalidInput("the stroke is too small to make a curve (it fits in " + mm(size) + " mm; at least " +
                           mm(o.min_size_mm) + " mm)");
}

void check_area(const std::vector<Vec2>& p, const FitOptions& o) {
    const double area = std::abs(signed_area(p));
    if (area < o.min_area_mm2)
        throw InvalidInput("the closed stroke encloses too little area to make a shape (" + mm(area) +
                           " mm²; at least " + mm(o.min_area_mm2) + " mm²)");
}

void check_fitted(const BSplineCurve& c) {
    if (!c.is_closed()) return;
    if (find_crossing(c.sample(8 * c.span_count()), true))
        throw InvalidInput(
            "the fitted closed curve crosses itself where the stroke comes very close to itself; "
            "draw the outline with more room there");
}

// Jitter lengthens a polyline, so the spacing measured along it overstates the true one: smooth
// with the pass count of the measured spacing, re-measure, add the passes still missing, and
// resample by the now trustworthy arc length.
void smooth_and_resample(std::vector<Vec2>& r, bool closed, double sigma, const FitOptions& o) {
    const double segs = static_cast<double>(closed ? r.size() : r.size() - 1);
    int done = 0;
    for (int stage = 0; stage < 3; ++stage) {
        const double h = arc_lengths(r, closed).back() / segs;
        const int want = std::clamp(static_cast<int>(std::lround(2.0 * sigma * sigma / (h * h))), 0, 400);
        if (want <= done) break;
        smooth(r, closed, want - done);
        done = want;
    }
    r = resample_stroke(r, closed, resample_count(arc_lengths(r, closed).back(), o));
}

// A closed stroke usually ends a little short of its start or a little past it. Past it, head
// and tail run side by side and the closing chord would cut back across them. So cut the path
// (open, not yet joined) at the head-tail pair (head: first quarter, tail: last quarter) that
// minimises  gap + 0.25 * (length cut away);  not cutting costs the gap between the path's ends,
// so only a real overshoot is cut. Returns whether it cut.
bool trim_overshoot(std::vector<Vec2>& r) {
    const int n = static_cast<int>(r.size());
    if (n < 16) return false;
    const std::vector<double> s = arc_lengths(r, false);
    const double total = s.back(), tail_end = total;
    const auto cost = [&](int i, int j) {
        return norm(r[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(j)]) +
               0.25 * (s[static_cast<std::size_t>(i)] + tail_end - s[static_cast<std::size_t>(j)]);
    };
    int head = 0, tail = n - 1;
    while (head + 1 < n && s[static_cast<std::size_t>(head) + 1] <= 0.25 * total) ++head;
    while (tail - 1 > head && s[static_cast<std::size_t>(tail) - 1] >= 0.75 * total) --tail;
    // Coarse search on every step-th point, then the neighbourhood of the best pair.
    const int step = std::max(1, (head + 1) / 64);
    int bi = 0, bj = n - 1;
    double best = cost(0, n - 1);
    for (int i = 0; i <= head; i += step)
        for (int j = n - 1; j >= tail; j -= step)
            if (const double c = cost(i, j); c < best) best = c, bi = i, bj = j;
    const int ci = bi, cj = bj;
    for (int i = std::max(0, ci - step); i <= std::min(head, ci + step); ++i)
        for (int j = std::max(tail, cj - step); j <= std::min(n - 1, cj + step); ++j)
            if (const double c = cost(i, j); c < best) best = c, bi = i, bj = j;
    if (bi == 0 && bj == n - 1) return false;
    r = std::vector<Vec2>(r.begin() + bi, r.begin() + bj + 1);
    return true;
}

std::vector<Vec2> clean(const std::vector<Vec2>& samples, bool closed, const FitOptions& o) {
    if (samples.empty()) throw InvalidInput("the stroke is empty");
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (!std::isfinite(samples[i].x) || !std::isfinite(samples[i].y))
            throw InvalidInput("stroke sample " + std::to_string(i) + " is not a finite number (" + mm(samples[i].x) +
                               ", " + mm(samples[i].y) + ")");
    const double merge = std::max(o.merge_distance_mm, 0.0);
    std::vector<Vec2> p;
    p.reserve(samples.size());
    for (const Vec2& q : samples)
        if (p.empty() || norm(q - p.back()) > merge) p.push_back(q);
    if (closed)
        while (p.size() > 1 && norm(p.back() - p.front()) <= merge) p.pop_back();
    const std::size_t need = closed ? 3 : 2;
    if (p.size() < need)
        throw InvalidInput(std::string(closed ? "a closed" : "an open") + " stroke needs at least " +
                           std::to_string(need) + " distinct samples (it has " + std::to_string(p.size()) + ")");
    return p;
}

}  // namespace

BSplineCurve fit_stroke(const std::vector<Vec2>& samples, bool closed, const FitOptions& o) {
    std::vector<Vec2> p = clean(samples, closed, o);
    check_extent(p, closed, o);
    const double length = arc_lengths(p, closed).back();
    const std::size_t segs = closed ? p.size() : p.size() - 1;

    // Sparse input: interpolate the samples themselves (unless two of them are nearly together,
    // which would make the interpolant wiggle).
    double shortest = INFINITY;
    for (std::size_t i = 0; i < segs; ++i) shortest = std::min(shortest, norm(p[(i + 1) % p.size()] - p[i]));
    if (static_cast<int>(p.size()) <= o.max_points && length / static_cast<double>(segs) >= o.direct_spacing_mm &&
        shortest >= 0.1 * o.direct_spacing_mm && !(closed && find_crossing(p, true))) {
        if (closed) check_area(p, o);
        BSplineCurve c = interpolate(p, closed);
        check_fitted(c);
        return c;
    }

    // A closed stroke is first treated as the open path it was drawn as, so that its overshoot
    // (if any) can be cut before the ends are joined.
    const double path_length = arc_lengths(p, false).back();
    std::vector<Vec2> r = resample_stroke(p, false, resample_count(path_length, o));
    const double sigma = std::min(o.smoothing_mm, 0.02 * path_length);
    smooth_and_resample(r, false, sigma, o);
    // Overshoots and crossings are looked for only now: the little loops of jitter are gone, the
    // real ones are still there. The seams they leave are smoothed like the rest.
    if (closed) {
        trim_overshoot(r);
        smooth_and_resample(r, true, sigma, o);
        if (find_crossing(r, true)) {
            if (o.self_intersection == SelfIntersectionPolicy::refuse)
                throw InvalidInput("the closed stroke crosses itself; draw an outline that does not");
            r = outer_loop(std::move(r));
            check_extent(r, true, o);
            r = resample_stroke(r, true, resample_count(arc_lengths(r, true).back(), o));
            smooth_and_resample(r, true, sigma, o);
        }
        check_area(r, o);
    }

    const Picked picked = pick_points(r, closed, o);
    if (closed) {
        BSplineCurve c = interpolate(picked.points, true);
        check_fitted(c);
        return c;
    }
    const std::vector<double> s = arc_lengths(r, false);
    const std::vector<Vec2>& q = picked.points;
    const std::size_t m = q.size() - 1;
    double chord = 0;
    for (std::size_t i = 0; i < m; ++i) chord += norm(q[i + 1] - q[i]);
    const Vec2 t0 = end_direction(r, s, q[0], q[1], picked.arc[0], picked.arc[1]);
    const Vec2 t1 = (-1.0) * end_direction(r, s, q[m], q[m - 1], picked.arc[m], picked.arc[m - 1]);
    return interpolate(q, false, {}, EndDerivatives{chord * t0, chord * t1});
}

}  // namespace easytoy
