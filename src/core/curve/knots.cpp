#include "core/curve/knots.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/curve/basis.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr double kKnotGap = 1e-9;

int mod(int i, int k) {
    const int r = i % k;
    return r < 0 ? r + k : r;
}

// Uniform access to knots and control points by index in the (closed: infinite periodic) sequence.
struct View {
    const BSplineCurve& c;
    bool closed;
    int count;                   // distinct control points
    std::vector<double> breaks;  // closed only

    explicit View(const BSplineCurve& curve) : c(curve), closed(curve.is_closed()), count(curve.control_point_count()) {
        if (closed) breaks = curve.breakpoints();
    }
    double knot(int i) const { return closed ? periodic_knot(breaks, i) : c.knots()[static_cast<std::size_t>(i)]; }
    Vec2 point(int i) const { return c.control_point(closed ? mod(i, count) : i); }
};

// Gauss–Legendre, 4 points on [-1, 1]: exact for the degree-6 products of cubic basis functions.
constexpr double kGx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kGw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};

// One way to remove knot index r: the new points A, B replacing P(r-3), P(r-2), P(r-1), and the
// control point differences E (in the old basis) that describe the change.
struct Removal {
    int r = 0;
    Vec2 a, b;
    std::array<Vec2, 3> e{};
    double l2 = INFINITY;  // integral of |C_old - C_new|^2 du
};

// A span on which the change lives, with its local knot window and, for each of its four basis
// functions, the affected slot (0..2 for P(r-3), P(r-2), P(r-1)) or -1.
struct Span {
    double a = 0, b = 0;
    double knots[6] = {};  // knot(s-2) .. knot(s+3)
    int slot[4] = {};
};

std::vector<Span> affected_spans(const View& v, int r) {
    std::vector<Span> spans;
    const int first = r - 3;
    const int last = (v.closed && v.count < 6) ? r - 4 + v.count : r + 2;
    for (int s = first; s <= last; ++s) {
        if (!v.closed && (s < 3 || s > v.count - 1)) continue;
        Span sp;
        for (int j = 0; j < 6; ++j) sp.knots[j] = v.knot(s - 2 + j);
        sp.a = sp.knots[2];
        sp.b = sp.knots[3];
        if (!(sp.b > sp.a)) continue;
        for (int q = 0; q < 4; ++q) {
            const int j = s - 3 + q;
            const int slot = v.closed ? mod(j - (r - 3), v.count) : j - (r - 3);
            sp.slot[q] = slot >= 0 && slot < 3 ? slot : -1;
        }
        spans.push_back(sp);
    }
    return spans;
}

// The weights of the affected slots at u in the span.
std::array<double, 3> slot_basis(const Span& sp, double u) {
    const auto n = basis_functions(sp.knots, 2, u);
    std::array<double, 3> w{0, 0, 0};
    for (int q = 0; q < 4; ++q)
        if (sp.slot[q] >= 0) w[static_cast<std::size_t>(sp.slot[q])] += n[static_cast<std::size_t>(q)];
    return w;
}

Removal solve_removal(const View& v, int r) {
    Removal out;
    out.r = r;
    // Gram matrix of the three affected basis functions over their support.
    double g[3][3] = {};
    for (const Span& sp : affected_spans(v, r)) {
        const double half = 0.5 * (sp.b - sp.a), mid = 0.5 * (sp.a + sp.b);
        for (int k = 0; k < 4; ++k) {
            const auto w = slot_basis(sp, mid + half * kGx[k]);
            for (int p = 0; p < 3; ++p)
                for (int q = 0; q < 3; ++q)
                    g[p][q] += kGw[k] * half * w[static_cast<std::size_t>(p)] * w[static_cast<std::size_t>(q)];
        }
    }
    // Re-inserting knot u_r into the new curve gives old-basis points c - M (A, B) (eq. 5.28).
    const double ur = v.knot(r);
    double alpha[3];
    for (int k = 0; k < 3; ++k) {
        const int i = r - 3 + k;
        alpha[k] = (ur - v.knot(i)) / (v.knot(i + 4) - v.knot(i));
    }
    const double m[3][2] = {{alpha[0], 0.0}, {1.0 - alpha[1], alpha[1]}, {0.0, 1.0 - alpha[2]}};
    const Vec2 c[3] = {v.point(r - 3) - (1.0 - alpha[0]) * v.point(r - 4), v.point(r - 2),
                       v.point(r - 1) - alpha[2] * v.point(r)};
    // Normal equations (M^T G M) x = M^T G c, the same 2x2 matrix for x and y.
    double gm[3][2] = {};
    for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 2; ++q)
            for (int k = 0; k < 3; ++k) gm[p][q] += g[p][k] * m[k][q];
    double h[2][2] = {};
    Vec2 rhs[2];
    for (int p = 0; p < 2; ++p) {
        for (int q = 0; q < 2; ++q)
            for (int k = 0; k < 3; ++k) h[p][q] += m[k][p] * gm[k][q];
        for (int k = 0; k < 3; ++k) rhs[p] = rhs[p] + gm[k][p] * c[k];
    }
    const double det = h[0][0] * h[1][1] - h[0][1] * h[1][0];
    if (!(std::abs(det) > 1e-300)) return out;
    out.a = (1.0 / det) * (h[1][1] * rhs[0] - h[0][1] * rhs[1]);
    out.b = (1.0 / det) * (h[0][0] * rhs[1] - h[1][0] * rhs[0]);
    for (int k = 0; k < 3; ++k) out.e[static_cast<std::size_t>(k)] = c[k] - (m[k][0] * out.a + m[k][1] * out.b);
    out.l2 = 0;
    for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q)
            out.l2 += g[p][q] * dot(out.e[static_cast<std::size_t>(p)], out.e[static_cast<std::size_t>(q)]);
    return out;
}

// max_u |sum E_k N_k(u)|: 32 samples per span, then golden-section search (30 steps, to ~1e-8 of
// the span) around the best one; |.| is smooth there, so the value is exact to rounding.
double max_deviation(const View& v, const Removal& rm) {
    double best = 0;
    for (const Span& sp : affected_spans(v, rm.r)) {
        const double a = sp.a, b = sp.b;
        const auto dev = [&](double u) {
            const auto w = slot_basis(sp, u);
            return norm(w[0] * rm.e[0] + w[1] * rm.e[1] + w[2] * rm.e[2]);
        };
        constexpr int kSamples = 32;
        int arg = 0;
        double top = -1;
        for (int q = 0; q <= kSamples; ++q) {
            const double d = dev(a + (b - a) * q / kSamples);
            if (d > top) top = d, arg = q;
        }
        double lo = a + (b - a) * std::max(arg - 1, 0) / kSamples;
        double hi = a + (b - a) * std::min(arg + 1, kSamples) / kSamples;
        constexpr double kInvPhi = 0.6180339887498949;
        double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
        double f1 = dev(x1), f2 = dev(x2);
        for (int it = 0; it < 30; ++it) {
            if (f1 > f2) {
                hi = x2, x2 = x1, f2 = f1;
                x1 = hi - kInvPhi * (hi - lo), f1 = dev(x1);
            } else {
                lo = x1, x1 = x2, f1 = f2;
                x2 = lo + kInvPhi * (hi - lo), f2 = dev(x2);
            }
        }
        best = std::max({best, top, f1, f2});
    }
    return best;
}

// Picks the knot to remove for control point i and solves for the new points.
Removal plan_removal(const BSplineCurve& curve, int i) {
    if (curve.empty()) throw InvalidInput("cannot remove a control point from an empty curve");
    const View v(curve);
    if (i < 0 || i >= v.count)
        throw InvalidInput("control point " + std::to_string(i) + " does not exist (the curve has " +
                           std::to_string(v.count) + ")");
    if (!v.closed && (i == 0 || i == v.count - 1))
        throw InvalidInput("control point " + std::to_string(i) +
                           " is an end of the open curve and cannot be removed; remove an inner one");
    const int min_count = v.closed ? 3 : 4;
    if (v.count <= min_count)
        throw InvalidInput(std::string("the curve has only ") + std::to_string(v.count) + " control points; a " +
                           (v.closed ? "closed" : "open") + " curve needs at least " + std::to_string(min_count));
    Removal best;
    // Candidates in order of preference on ties: the knot centred on P_i first.
    for (int r : {i + 2, i + 1, i + 3}) {
        int rr = r;
        if (v.closed) {
            const int b = mod(r - 3, v.count);
            if (b == 0) continue;  // the knot at u = 0 stays
            rr = 3 + b;
        } else if (r < 4 || r > v.count - 1) {
            continue;
        }
        const Removal cand = solve_removal(v, rr);
        if (cand.l2 < best.l2 * (1 - 1e-12) || best.l2 == INFINITY) best = cand;
    }
    if (best.l2 == INFINITY)
        throw InvalidInput("control point " + std::to_string(i) + " cannot be removed (degenerate knots)");
    return best;
}

}  // namespace

int insert_knot(BSplineCurve& curve, double u) {
    if (curve.empty()) throw InvalidInput("cannot insert a knot into an empty curve");
    if (!std::isfinite(u)) throw InvalidInput("the knot to insert is not a finite number");
    const View v(curve);
    if (curve.is_closed())
        u -= std::floor(u);
    else if (!(u > 0.0 && u < 1.0))
        throw InvalidInput("a knot inserted into an open curve must lie strictly between 0 and 1 (got " +
                           std::to_string(u) + ")");
    const std::vector<double> breaks = curve.breakpoints();
    const auto it = std::upper_bound(breaks.begin(), breaks.end(), u);
    const std::size_t a = static_cast<std::size_t>(it - breaks.begin()) - 1;  // breaks[a] <= u < breaks[a+1]
    if (u - breaks[a] < kKnotGap || breaks[a + 1] - u < kKnotGap)
        throw InvalidInput("there is already a knot at u = " + std::to_string(u) +
                           "; insert the control point a little away from it");
    const int count = v.count;
    if (!curve.is_closed()) {
        // Open: span k in the clamped knot vector is 3 + a.
        const int k = 3 + static_cast<int>(a);
        std::vector<Vec2> pts(static_cast<std::size_t>(count) + 1);
        for (int i = 0; i <= count; ++i) {
            Vec2 q;
            if (i <= k - 3)
                q = v.point(i);
            else if (i <= k) {
                const double alpha = (u - v.knot(i)) / (v.knot(i + 3) - v.knot(i));
                q = alpha * v.point(i) + (1.0 - alpha) * v.point(i - 1);
            } else
                q = v.point(i - 1);
            pts[static_cast<std::size_t>(i)] = q;
        }
        std::vector<double> knots(curve.knots().begin(), curve.knots().end());
        knots.insert(knots.begin() + k + 1, u);
        curve = BSplineCurve::open(std::move(pts), std::move(knots));
        return k - 1;
    }
    // Closed: Boehm on the periodic sequence; the new period's K+1 points are indices k-2..k-2+K.
    const int k = 3 + static_cast<int>(a);
    std::vector<Vec2> pts(static_cast<std::size_t>(count) + 1);
    for (int i = k - 2; i <= k - 2 + count; ++i) {
        Vec2 q;
        if (i <= k) {
            const double alpha = (u - v.knot(i)) / (v.knot(i + 3) - v.knot(i));
            q = alpha * v.point(i) + (1.0 - alpha) * v.point(i - 1);
        } else
            q = v.point(i - 1);
        pts[static_cast<std::size_t>(mod(i, count + 1))] = q;
    }
    std::vector<double> nb = breaks;
    nb.insert(nb.begin() + static_cast<std::ptrdiff_t>(a) + 1, u);
    curve = BSplineCurve::closed(std::move(pts), std::move(nb));
    return mod(k - 1, count + 1);
}

double removal_deviation(const BSplineCurve& curve, int i) {
    const Removal rm = plan_removal(curve, i);
    return max_deviation(View(curve), rm);
}

double remove_control_point(BSplineCurve& curve, int i) {
    const Removal rm = plan_removal(curve, i);
    const View v(curve);
    const double deviation = max_deviation(v, rm);
    const int r = rm.r;
    const int count = v.count;
    if (!v.closed) {
        std::vector<Vec2> pts;
        pts.reserve(static_cast<std::size_t>(count) - 1);
        for (int j = 0; j <= r - 4; ++j) pts.push_back(v.point(j));
        pts.push_back(rm.a);
        pts.push_back(rm.b);
        for (int j = r; j < count; ++j) pts.push_back(v.point(j));
        std::vector<double> knots(curve.knots().begin(), curve.knots().end());
        knots.erase(knots.begin() + r);
        curve = BSplineCurve::open(std::move(pts), std::move(knots));
        return deviation;
    }
    // Closed: new period = indices r-3 .. r+K-5 (A, B, then the old points from r on).
    std::vector<Vec2> pts(static_cast<std::size_t>(count) - 1);
    for (int j = r - 3; j <= r + count - 5; ++j) {
        const Vec2 q = j == r - 3 ? rm.a : (j == r - 2 ? rm.b : v.point(j + 1));
        pts[static_cast<std::size_t>(mod(j, count - 1))] = q;
    }
    std::vector<double> nb = v.breaks;
    nb.erase(nb.begin() + (r - 3));
    curve = BSplineCurve::closed(std::move(pts), std::move(nb));
    return deviation;
}

}  // namespace easytoy
