// src/core/model/round_section.cpp — see round_section.h for the contract.
#include "core/model/round_section.h"
#include "core/util/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace easytoy {

namespace {

Vec2 unit(Vec2 v) {
    const double l = norm(v);
    return l > 0 ? (1.0 / l) * v : Vec2{};
}

Vec2 rotated(Vec2 v, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

constexpr double kFanStep = 10 * std::numbers::pi / 180;  // directions across a reflex vertex's cone

}  // namespace

// The largest t such that the disc of centre p + t·n and radius t holds no boundary vertex other
// than (skip_loop, skip_index): a vertex w in front of p (s = (w − p)·n > 0) limits t to
// |w − p|² / (2 s).
double RoundSection::shrinking_ball(Vec2 p, Vec2 n, std::size_t skip_loop, std::size_t skip_index) const {
    const double tiny = 1e-12 * (extent_ + 1);
    double t = 4 * extent_ + 1;
    for (std::size_t m = 0; m < loops_.size(); ++m)
        for (std::size_t k = 0; k < loops_[m].size(); ++k) {
            if (m == skip_loop && k == skip_index) continue;
            const Vec2 e = loops_[m][k] - p;
            const double s = dot(e, n);
            if (s > tiny) t = std::min(t, dot(e, e) / (2 * s));
        }
    return t;
}

RoundSection::RoundSection(std::vector<std::vector<Vec2>> loops) : loops_(std::move(loops)) {
    for (const auto& loop : loops_)
        for (Vec2 q : loop) extent_ = std::max({extent_, std::abs(q.x), std::abs(q.y)});
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    radius_.resize(loops_.size());
    for (std::size_t l = 0; l < loops_.size(); ++l) {
        const auto& p = loops_[l];
        const std::size_t n = p.size();
        // The outline's inside is on its left when it runs counter-clockwise; a hole's on its right.
        const double side = ((signed_area(p) > 0) == (l == 0)) ? 1.0 : -1.0;
        auto segment_normal = [&](std::size_t i) {  // inward normal of segment i → i+1
            const Vec2 d = unit(p[(i + 1) % n] - p[i]);
            return Vec2{-side * d.y, side * d.x};
        };
        auto add_ball = [&](Vec2 at, Vec2 normal, double R) { balls_.push_back({at + R * normal, R * R}); };
        radius_[l].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            // Phase 1: the ball along the vertex's inward bisector.
            const Vec2 before = segment_normal((i + n - 1) % n), after = segment_normal(i);
            Vec2 bisector = unit(before + after);
            if (norm(bisector) == 0) bisector = after;  // a spike turning back on itself
            radius_[l][i] = shrinking_ball(p[i], bisector, l, i);
            add_ball(p[i], bisector, radius_[l][i]);
            // Phase 2: a reflex vertex (the inside turning away: the incoming direction is on the
            // outer side of the next segment) gets balls across its cone of normals.
            const Vec2 in = p[i] - p[(i + n - 1) % n], out = p[(i + 1) % n] - p[i];
            const double turn = std::atan2(cross(in, out), dot(in, out)) * side;  // > 0: convex
            if (turn < -kFanStep) {
                const double sweep = std::atan2(cross(before, after), dot(before, after));
                const int steps = static_cast<int>(std::abs(sweep) / kFanStep);
                for (int k = 1; k <= steps; ++k) {
                    const Vec2 dir = rotated(before, sweep * k / (steps + 1));
                    add_ball(p[i], dir, shrinking_ball(p[i], dir, l, i));
                }
            }
            // Phase 3: the ball at the segment's midpoint, along its normal.
            const Vec2 mid = 0.5 * (p[i] + p[(i + 1) % n]);
            add_ball(mid, after, shrinking_ball(mid, after, none, none));
        }
    }
}

double RoundSection::height_squared(Vec2 q) const {
    // The nearest boundary point, and R interpolated along its segment: the floor of H.
    double best = std::numeric_limits<double>::infinity(), radius = 0;
    for (std::size_t l = 0; l < loops_.size(); ++l) {
        const auto& p = loops_[l];
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            const Vec2 a = p[i], ab = p[j] - a, aq = q - a;
            const double len2 = dot(ab, ab);
            const double t = len2 > 0 ? std::clamp(dot(aq, ab) / len2, 0.0, 1.0) : 0.0;
            const Vec2 off = aq - t * ab;
            const double d2 = dot(off, off);
            if (d2 < best) {
                best = d2;
                radius = (1 - t) * radius_[l][i] + t * radius_[l][j];
            }
        }
    }
    const double d = std::sqrt(best);
    double h = d * (2 * std::max(radius, d) - d);
    // The union of the medial balls.
    for (const Ball& b : balls_) {
        const Vec2 e = q - b.centre;
        h = std::max(h, b.radius2 - dot(e, e));
    }
    return std::max(h, 0.0);
}

}  // namespace easytoy
