#include "core/curve/stroke_loops.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/util/errors.h"
#include "core/util/polygon.h"

namespace easytoy {

namespace {

// Proper crossing of segments ab and cd (strictly opposite sides both ways).
std::optional<Vec2> proper_crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    if (!((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0))) return std::nullopt;
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    if (!((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return std::nullopt;
    const double t = d3 / (d3 - d4);
    return a + t * (b - a);
}

}  // namespace

std::optional<SegmentCrossing> find_crossing(const std::vector<Vec2>& pts, bool closed) {
    const int n = static_cast<int>(pts.size());
    const int segs = closed ? n : n - 1;
    if (segs < 3) return std::nullopt;
    Vec2 lo = pts[0], hi = pts[0];
    double total = 0;
    for (int i = 0; i < n; ++i) {
        lo = {std::min(lo.x, pts[i].x), std::min(lo.y, pts[i].y)};
        hi = {std::max(hi.x, pts[i].x), std::max(hi.y, pts[i].y)};
    }
    for (int s = 0; s < segs; ++s) total += norm(pts[(s + 1) % n] - pts[s]);
    // Cells about two mean segment lengths wide, but no more than ~4 segs cells in all.
    double cell = std::max(2.0 * total / segs, 1e-12);
    const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
    cell = std::max(cell, extent / std::max(2.0, std::sqrt(4.0 * segs)));
    const auto key = [](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); };
    // (cell, segment) pairs sorted by cell: the segments sharing a cell are then adjacent.
    std::vector<std::pair<std::int64_t, int>> entries;
    entries.reserve(static_cast<std::size_t>(segs) * 3);
    for (int s = 0; s < segs; ++s) {
        const Vec2 a = pts[s], b = pts[(s + 1) % n];
        const auto x0 = static_cast<std::int64_t>(std::floor((std::min(a.x, b.x) - lo.x) / cell));
        const auto x1 = static_cast<std::int64_t>(std::floor((std::max(a.x, b.x) - lo.x) / cell));
        const auto y0 = static_cast<std::int64_t>(std::floor((std::min(a.y, b.y) - lo.y) / cell));
        const auto y1 = static_cast<std::int64_t>(std::floor((std::max(a.y, b.y) - lo.y) / cell));
        for (auto cx = x0; cx <= x1; ++cx)
            for (auto cy = y0; cy <= y1; ++cy) entries.emplace_back(key(cx, cy), s);
    }
    std::sort(entries.begin(), entries.end());
    std::optional<SegmentCrossing> best;
    for (std::size_t g = 0; g < entries.size();) {
        std::size_t e = g;
        while (e < entries.size() && entries[e].first == entries[g].first) ++e;
        for (std::size_t p = g; p < e; ++p)
            for (std::size_t q = p + 1; q < e; ++q) {
                const int i = entries[p].second, j = entries[q].second;           // i < j: sorted within a cell
                if (j == i + 1 || (closed && i == 0 && j == segs - 1)) continue;  // adjacent segments
                if (best && (i > best->i || (i == best->i && j >= best->j))) continue;
                // Keep the first crossing along the polyline, so the result is deterministic.
                if (const auto x = proper_crossing(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]))
                    best = SegmentCrossing{i, j, *x};
            }
        g = e;
    }
    return best;
}

std::vector<Vec2> outer_loop(std::vector<Vec2> poly) {
    for (int round = 0; round <= 1000; ++round) {
        const auto c = find_crossing(poly, true);
        if (!c) return poly;
        if (round == 1000) break;
        const int n = static_cast<int>(poly.size());
        // Loop A: X, p(i+1) .. p(j). Loop B: X, p(j+1) .. p(n-1), p(0) .. p(i).
        std::vector<Vec2> a{c->point}, b{c->point};
        for (int k = c->i + 1; k <= c->j; ++k) a.push_back(poly[k]);
        for (int k = c->j + 1; k < n; ++k) b.push_back(poly[k]);
        for (int k = 0; k <= c->i; ++k) b.push_back(poly[k]);
        poly = std::abs(signed_area(a)) > std::abs(signed_area(b)) ? std::move(a) : std::move(b);
    }
    throw InvalidInput("the closed stroke crosses itself more than 1000 times; draw a simpler outline");
}

}  // namespace easytoy
