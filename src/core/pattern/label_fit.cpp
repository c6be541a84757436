// src/core/pattern/label_fit.cpp — see label_fit.h for the contract.
#include "core/pattern/label_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/ops/region.h"

namespace easytoy {

namespace {

constexpr int kGrid = 24;
constexpr double kStep = 0.85;             // each try is 15 % smaller

bool segment_meets_box(Vec2 p, Vec2 q, const LabelBox& b) {
    const auto [t0, t1] = segment_in_box(p, q, b);
    return t0 <= t1;
}

double distance_to_outline(const std::vector<Vec2>& outline, Vec2 p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const Vec2 a = outline[i], e = outline[(i + 1) % outline.size()] - a;
        const double len2 = dot(e, e);
        const double t = len2 > 0 ? std::clamp(dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, norm(a + t * e - p));
    }
    return best;
}

struct Room {
    const std::vector<Vec2>& outline;
    const std::vector<LabelBox>& avoid;
    const std::vector<std::pair<Vec2, Vec2>>& lines;

    bool clear(const LabelBox& b) const {
        const Vec2 mid = 0.5 * (b.lo + b.hi);
        for (Vec2 v : {b.lo, b.hi, Vec2{b.lo.x, b.hi.y}, Vec2{b.hi.x, b.lo.y}, Vec2{mid.x, b.lo.y},
                       Vec2{mid.x, b.hi.y}, Vec2{b.lo.x, mid.y}, Vec2{b.hi.x, mid.y}})
            if (!polygon_contains(outline, v)) return false;
        for (std::size_t i = 0; i < outline.size(); ++i)
            if (segment_meets_box(outline[i], outline[(i + 1) % outline.size()], b)) return false;
        for (const LabelBox& a : avoid)
            if (overlap(a, b)) return false;
        for (const auto& [p, q] : lines)
            if (segment_meets_box(p, q, b)) return false;
        return true;
    }
};

}  // namespace

bool overlap(const LabelBox& a, const LabelBox& b) {
    return a.lo.x < b.hi.x && b.lo.x < a.hi.x && a.lo.y < b.hi.y && b.lo.y < a.hi.y;
}

std::pair<double, double> segment_in_box(Vec2 p, Vec2 q, const LabelBox& b) {
    // Liang–Barsky: clip the segment against the box's four sides.
    double t0 = 0, t1 = 1;
    const Vec2 d = q - p;
    const double ps[4] = {-d.x, d.x, -d.y, d.y};
    const double qs[4] = {p.x - b.lo.x, b.hi.x - p.x, p.y - b.lo.y, b.hi.y - p.y};
    for (int k = 0; k < 4; ++k) {
        if (ps[k] == 0) {
            if (qs[k] < 0) return {1, 0};
            continue;
        }
        const double t = qs[k] / ps[k];
        if (ps[k] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return {1, 0};
    }
    return {t0, t1};
}

LabelBox text_box(Vec2 at, double angle, double size_mm, std::size_t chars) {
    const double w = kTextAdvancePerCap * size_mm * static_cast<double>(std::max<std::size_t>(chars, 1));
    const Vec2 u{std::cos(angle), std::sin(angle)}, v{-u.y, u.x};
    LabelBox b{{1e300, 1e300}, {-1e300, -1e300}};
    // Baseline from -w/2 to w/2, from a little below it (descenders) to the cap height.
    for (double s : {-0.5 * w, 0.5 * w})
        for (double t : {-0.25 * size_mm, size_mm}) {
            const Vec2 c = at + s * u + t * v;
            b.lo = {std::min(b.lo.x, c.x), std::min(b.lo.y, c.y)};
            b.hi = {std::max(b.hi.x, c.x), std::max(b.hi.y, c.y)};
        }
    return b;
}

LabelBox applique_room(Vec2 lo, Vec2 hi, const std::string& text, bool turns) {
    if (!turns) {
        const LabelBox l = applique_label_box(lo, hi, text);
        return {{std::min(lo.x, l.lo.x), std::min(lo.y, l.lo.y)}, {std::max(hi.x, l.hi.x), std::max(hi.y, l.hi.y)}};
    }
    // Turned a quarter, the piece's extents swap: the larger one, each way, from the middle.
    const Vec2 c = 0.5 * (lo + hi);
    const double r = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y);
    const LabelBox l = applique_label_box({c.x - r, c.y - r}, {c.x + r, c.y + r}, text);
    const double half = std::max({r, c.x - l.lo.x, l.hi.x - c.x, c.y - l.lo.y});
    return {{c.x - half, c.y - half}, {c.x + half, c.y + half}};
}

LabelFit fit_label(const std::vector<Vec2>& outline, const std::vector<LabelBox>& avoid,
                   const std::vector<std::pair<Vec2, Vec2>>& avoid_lines, double width_mm, double height_mm,
                   double min_scale) {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (Vec2 q : outline) lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    LabelFit fit{0.5 * (lo + hi), min_scale, false, false};
    if (outline.size() < 3 || !(width_mm > 0) || !(height_mm > 0)) return fit;
    // The grid's points inside the piece, with their clearance from the outline.
    std::vector<std::pair<Vec2, double>> points;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const Vec2 p{lo.x + (hi.x - lo.x) * (i + 0.5) / kGrid, lo.y + (hi.y - lo.y) * (j + 0.5) / kGrid};
            if (polygon_contains(outline, p)) points.push_back({p, distance_to_outline(outline, p)});
        }
    if (points.empty()) return fit;
    const Vec2 middle = 0.5 * (lo + hi);
    std::sort(points.begin(), points.end(), [middle](const auto& a, const auto& b) {
        if (a.second != b.second) return a.second > b.second;
        return norm(a.first - middle) < norm(b.first - middle);
    });
    fit.center = points.front().first;
    const Room room{outline, avoid, avoid_lines};
    for (double s = 1;; s *= kStep) {
        const double scale = std::max(s, min_scale);
        // Written across first, else up the page (a long narrow piece: along its length).
        for (bool vertical : {false, true}) {
            const Vec2 half = vertical ? Vec2{0.5 * height_mm * scale, 0.5 * width_mm * scale}
                                       : Vec2{0.5 * width_mm * scale, 0.5 * height_mm * scale};
            for (const auto& [p, d] : points) {
                if (d < std::min(half.x, half.y)) break;  // sorted deepest first: none further can fit
                if (room.clear({p - half, p + half})) return {p, scale, true, vertical};
            }
        }
        if (scale <= min_scale) break;
    }
    return fit;
}

Vec2 free_spot(const std::vector<Vec2>& outline, const std::vector<LabelBox>& avoid, const std::vector<Vec2>& spots,
               double angle, double size_mm, std::size_t chars) {
    for (Vec2 at : spots) {
        const LabelBox b = text_box(at, angle, size_mm, chars);
        bool clear = true;
        for (Vec2 v : {b.lo, b.hi, Vec2{b.lo.x, b.hi.y}, Vec2{b.hi.x, b.lo.y}})
            clear = clear && polygon_contains(outline, v);
        for (const LabelBox& a : avoid) clear = clear && !overlap(a, b);
        if (clear) return at;
    }
    return spots.empty() ? Vec2{0, 0} : spots.front();
}

}  // namespace easytoy
