#include "core/util/polygon.h"

#include <algorithm>
#include <cmath>

namespace easytoy {

double signed_area(const std::vector<Vec2>& polygon) {
    double a = 0;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) a += cross(polygon[i], polygon[(i + 1) % n]);
    return 0.5 * a;
}

bool polygon_contains(const std::vector<Vec2>& polygon, Vec2 p) {
    bool inside = false;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = polygon[i], b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y)) {
            const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < x) inside = !inside;
        }
    }
    return inside;
}

std::vector<double> arc_lengths(std::span<const Vec2> p, bool closed) {
    const std::size_t n = p.size();
    if (n == 0) return {};
    std::vector<double> s(closed ? n + 1 : n, 0.0);
    for (std::size_t i = 1; i < n; ++i) s[i] = s[i - 1] + norm(p[i] - p[i - 1]);
    if (closed) s[n] = s[n - 1] + norm(p[0] - p[n - 1]);
    return s;
}

std::vector<Vec2> resample_equal_arc(std::span<const Vec2> p, bool closed, int count) {
    const std::size_t n = p.size();
    const std::size_t segments = closed ? n : n - 1;
    double total = 0;
    for (std::size_t i = 0; i < segments; ++i) total += norm(p[(i + 1) % n] - p[i]);
    const std::size_t m = static_cast<std::size_t>(count) + (closed ? 0 : 1);
    std::vector<Vec2> out;
    out.reserve(m);
    const double step = total / static_cast<double>(count);
    std::size_t seg = 0;
    double seg_start = 0;  // arc length at p[seg]
    for (std::size_t k = 0; k < m; ++k) {
        const double s = step * static_cast<double>(k);
        while (true) {
            const double len = norm(p[(seg + 1) % n] - p[seg]);
            if (s <= seg_start + len || seg + 1 >= segments) {
                const double t = len > 0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
                out.push_back(p[seg] + t * (p[(seg + 1) % n] - p[seg]));
                break;
            }
            seg_start += len;
            ++seg;
        }
    }
    if (!closed) out.back() = p.back();
    return out;
}

std::vector<Vec2> resample_every(std::span<const Vec2> points, bool closed, double spacing) {
    std::vector<Vec2> out{points[0]};
    const std::size_t n = points.size();
    const std::size_t segments = closed ? n : n - 1;
    double carry = 0;  // arc length since the last sample
    for (std::size_t i = 0; i < segments; ++i) {
        const Vec2 a = points[i], b = points[(i + 1) % n];
        const double len = norm(b - a);
        double s = spacing - carry;
        while (s < len) {
            out.push_back(a + (s / len) * (b - a));
            s += spacing;
        }
        carry = len - (s - spacing);
    }
    if (!closed && n > 1 && !(out.back() == points[n - 1])) out.push_back(points[n - 1]);
    // A closed loop's last sample may be a hair from its first: drop it.
    if (closed && out.size() > 1 && norm(out.back() - out.front()) < 1e-3 * spacing) out.pop_back();
    return out;
}

std::vector<Vec2> subdivide_segments(std::span<const Vec2> pts, bool closed, double spacing) {
    std::vector<Vec2> out;
    const std::size_t n = pts.size();
    const std::size_t segs = closed ? n : n - 1;
    out.push_back(pts[0]);
    for (std::size_t i = 0; i < segs; ++i) {
        const Vec2 a = pts[i], b = pts[(i + 1) % n];
        const double len = norm(b - a);
        if (!(len > 0)) continue;
        const int k = std::max(1, static_cast<int>(std::ceil(len / spacing)));
        for (int j = 1; j <= k; ++j) out.push_back(a + (static_cast<double>(j) / k) * (b - a));
    }
    if (closed && out.size() > 1) out.pop_back();  // the start again
    return out;
}

}  // namespace easytoy
