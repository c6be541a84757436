// src/core/pattern/piece_shape.cpp — see piece_shape.h for the contract.
#include "core/pattern/piece_shape.h"
#include "core/util/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace easytoy {

namespace {

constexpr int kSamples = 128;

struct Moments {
    Vec2 centroid;
    double ixx = 0, iyy = 0, ixy = 0;  // about the centroid
};

Moments moments(const std::vector<Vec2>& p) {
    Moments m;
    m.centroid = polygon_centroid(p);
    // Second moments of area of the polygon, shifted to the centroid first for accuracy.
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i] - m.centroid, b = p[(i + 1) % p.size()] - m.centroid;
        const double c = cross(a, b);
        m.ixx += c * (a.x * a.x + a.x * b.x + b.x * b.x) / 12;
        m.iyy += c * (a.y * a.y + a.y * b.y + b.y * b.y) / 12;
        m.ixy += c * (a.x * b.y + 2 * a.x * a.y + 2 * b.x * b.y + b.x * a.y) / 24;
    }
    return m;
}

// Angle of the axis of largest spread (the piece's length direction).
double main_axis_angle(const Moments& m) { return 0.5 * std::atan2(2 * m.ixy, m.ixx - m.iyy); }

double point_segment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double l2 = dot(d, d);
    const double s = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
    return norm(p - (a + s * d));
}

// Largest distance from a point of `a` to the closed polyline `b`, stopping early above `limit`.
double directed(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double limit) {
    double worst = 0;
    for (Vec2 p : a) {
        double best = std::numeric_limits<double>::max();
        for (std::size_t i = 0; i < b.size() && best > 0; ++i) best = std::min(best, point_segment(p, b[i], b[(i + 1) % b.size()]));
        worst = std::max(worst, best);
        if (worst > limit) return worst;
    }
    return worst;
}

// Coordinates in the frame of the centroid, rotated by -angle.
std::vector<Vec2> to_frame(const std::vector<Vec2>& p, Vec2 c, double angle) {
    const double cs = std::cos(angle), sn = std::sin(angle);
    std::vector<Vec2> out;
    for (Vec2 q : p) {
        const Vec2 d = q - c;
        out.push_back({cs * d.x + sn * d.y, -sn * d.x + cs * d.y});
    }
    return out;
}

}  // namespace

Vec2 polygon_centroid(const std::vector<Vec2>& p) {
    double a = 0;
    Vec2 c;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 u = p[i], v = p[(i + 1) % p.size()];
        const double w = cross(u, v);
        a += w;
        c = c + (w / 3) * (u + v);
    }
    if (std::abs(a) > 1e-12) return (1.0 / a) * c;
    Vec2 mean;
    for (Vec2 q : p) mean = mean + (1.0 / static_cast<double>(p.size())) * q;
    return mean;
}

GrainLine grain_line(const Patch& patch, const std::vector<Vec2>& uv, const std::vector<Vec2>& outline, Vec3 up) {
    // Mean gradient of the height h = up·p over the flat piece, weighted by flat area.
    const Vec3 u = normalized(up);
    Vec2 gradient;
    double area = 0;
    for (const auto& t : patch.triangles) {
        const Vec2 e1 = uv[t[1]] - uv[t[0]], e2 = uv[t[2]] - uv[t[0]];
        const double det = cross(e1, e2);
        if (std::abs(det) < 1e-12) continue;
        const double h1 = dot(u, patch.positions[t[1]] - patch.positions[t[0]]);
        const double h2 = dot(u, patch.positions[t[2]] - patch.positions[t[0]]);
        // Solve [e1; e2] g = [h1; h2].
        const Vec2 g{(h1 * e2.y - h2 * e1.y) / det, (e1.x * h2 - e2.x * h1) / det};
        const double w = std::abs(det) / 2;
        gradient = gradient + w * g;
        area += w;
    }
    Vec2 dir;
    if (area > 0 && norm(gradient) / area >= 0.3) {
        dir = (1.0 / norm(gradient)) * gradient;
    } else {
        const double a = main_axis_angle(moments(outline));
        dir = {std::cos(a), std::sin(a)};
    }
    const Vec2 c = polygon_centroid(outline);
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (Vec2 p : outline) {
        lo = std::min(lo, dot(p - c, dir));
        hi = std::max(hi, dot(p - c, dir));
    }
    const double mid = (lo + hi) / 2, half = 0.3 * (hi - lo);
    return {c + (mid - half) * dir, c + (mid + half) * dir};
}

bool congruent(const std::vector<Vec2>& a, const std::vector<Vec2>& b_in, bool reflect, double tolerance) {
    std::vector<Vec2> b = b_in;
    if (reflect) {
        for (Vec2& p : b) p.x = -p.x;
        std::reverse(b.begin(), b.end());
    }
    const double area_a = polygon_area(a), area_b = polygon_area(b);
    if (std::abs(area_a - area_b) > 0.005 * std::abs(area_a)) return false;  // twins: areas within 0.5 %
    if (std::abs(polygon_perimeter(a) - polygon_perimeter(b)) > 0.02 * polygon_perimeter(a) + 2 * tolerance) return false;
    const Moments ma = moments(a), mb = moments(b);
    // Samples of each against the other's exact outline (samples against samples would cut
    // corners by up to half a sample spacing).
    const auto fa = to_frame(resample_equal_arc(a, true, kSamples), ma.centroid, main_axis_angle(ma));
    const auto fa_poly = to_frame(a, ma.centroid, main_axis_angle(ma));
    const auto sb = resample_equal_arc(b, true, kSamples);
    auto fits = [&](double angle) {
        const auto fb = to_frame(sb, mb.centroid, angle);
        const auto fb_poly = to_frame(b, mb.centroid, angle);
        return directed(fa, fb_poly, tolerance) <= tolerance && directed(fb, fa_poly, tolerance) <= tolerance;
    };
    const double spread = std::hypot(ma.ixx - ma.iyy, 2 * ma.ixy);
    const double isotropy = spread / std::max(ma.ixx + ma.iyy, 1e-12);
    if (isotropy > 0.05) {
        const double angle = main_axis_angle(mb);
        return fits(angle) || fits(angle + std::numbers::pi);
    }
    for (int deg = 0; deg < 360; ++deg)
        if (fits(main_axis_angle(mb) + deg * std::numbers::pi / 180)) return true;
    return false;
}

// As many appliqué placements and as many stitch guides on both (their shapes mirror each other
// on a symmetric pair, with the layers' own names: not compared).
static bool same_guide_kinds(const PatternPiece& a, const PatternPiece& b) {
    auto count = [](const PatternPiece& p, PieceGuide::Kind k) {
        return std::count_if(p.guides.begin(), p.guides.end(), [k](const PieceGuide& g) { return g.kind == k; });
    };
    return count(a, PieceGuide::Kind::Placement) == count(b, PieceGuide::Kind::Placement) &&
           count(a, PieceGuide::Kind::Stitch) == count(b, PieceGuide::Kind::Stitch);
}

// Printed textures of two pieces agree when they use the same colours over the same areas (within
// 2 % of the piece's area): a mirrored pair of a symmetric toy does, a face painted on one side
// only does not. Pieces without texture agree.
static bool same_texture(const PatternPiece& a, const PatternPiece& b) {
    if (a.texture.empty() && b.texture.empty()) return true;
    std::map<std::uint32_t, double> area;
    double total = 0;
    auto add = [&](const PatternPiece& p, double sign) {
        for (std::size_t t = 0; t < p.texture.size(); ++t) {
            const auto& q = p.texture[t];
            const double w = std::abs(cross(q[1] - q[0], q[2] - q[0])) / 6;  // a third of the area
            for (Color c : p.texture_colors[t]) area[(std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | c.b] += sign * w;
            total += w;
        }
    };
    add(a, 1), add(b, -1);
    double off = 0;
    for (const auto& [c, w] : area) off += std::abs(w);
    return off <= 0.02 * total;
}

void mark_duplicates(std::vector<PatternPiece>& pieces) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        PatternPiece& p = pieces[i];
        if (p.duplicate_of >= 0) continue;
        double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
        for (Vec2 q : p.outline) lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x), lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
        // Within what a plush maker cuts to (a millimetre, or 0.5 % of a big piece): the halves of
        // a symmetric toy are flattened each on its own mesh, which is symmetric only to the
        // meshing, and came out a little over 0.5 mm apart at the star's tips.
        const double tol = std::max(1.0, 0.005 * std::hypot(hi_x - lo_x, hi_y - lo_y));
        int mirrored = 0;
        for (std::size_t j = i + 1; j < pieces.size(); ++j) {
            PatternPiece& q = pieces[j];
            // A piece with an opening (pattern/opening_place.h) is printed apart from its twin
            // without; so is one with appliqué placements or stitch guides (PatternPiece::guides)
            // its twin lacks: a front ear with its inner ear marked, the back ear without.
            if (q.duplicate_of >= 0 || !(q.color == p.color) || !same_texture(p, q) || p.opening.empty() != q.opening.empty() ||
                !same_guide_kinds(p, q))
                continue;
            if (congruent(p.outline, q.outline, false, tol)) {
                q.duplicate_of = static_cast<int>(i);
            } else if (congruent(p.outline, q.outline, true, tol)) {
                q.duplicate_of = static_cast<int>(i);
                ++mirrored;
            } else {
                continue;
            }
            ++p.count;
        }
        // A piece that is its own mirror image (a gore, a lens) is cut the same either side up:
        // its mirrored copies are plain copies ("cut 8", not "cut 8, 1 mirrored").
        if (mirrored > 0 && congruent(p.outline, p.outline, true, tol)) mirrored = 0;
        p.mirrored_pair = p.count == 2 && mirrored == 1;
        if (p.mirrored_pair) p.count_text = "cut 2, one mirrored";
        else if (mirrored > 0) p.count_text = "cut " + std::to_string(p.count) + ", " + std::to_string(mirrored) + " mirrored";
        else p.count_text = "cut " + std::to_string(p.count);
        for (std::size_t j = i + 1; j < pieces.size(); ++j)
            if (pieces[j].duplicate_of == static_cast<int>(i)) {
                pieces[j].count = p.count;
                pieces[j].mirrored_pair = p.mirrored_pair;
                pieces[j].count_text = "see " + p.name;
            }
    }
}

}  // namespace easytoy
