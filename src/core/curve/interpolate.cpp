#include "core/curve/interpolate.h"

#include <cmath>
#include <string>

#include "core/curve/basis.h"
#include "core/curve/tridiagonal.h"
#include "core/util/errors.h"
#include "core/util/finite.h"

namespace easytoy {

namespace {

void check_input(const std::vector<Vec2>& points, bool closed) {
    const std::size_t need = closed ? 3 : 2;
    if (points.size() < need)
        throw InvalidInput(std::string(closed ? "a closed" : "an open") + " interpolating curve needs at least " +
                           std::to_string(need) + " points (got " + std::to_string(points.size()) + ")");
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!finite(points[i])) throw InvalidInput("point " + std::to_string(i) + " to interpolate is not finite");
}

void check_params(const std::vector<double>& u, std::size_t n, bool closed) {
    if (u.size() != n)
        throw InvalidInput("interpolation needs one parameter per point (" + std::to_string(n) + "), got " +
                           std::to_string(u.size()));
    if (u.front() != 0.0) throw InvalidInput("the first interpolation parameter must be 0");
    if (!closed && u.back() != 1.0) throw InvalidInput("the last interpolation parameter of an open curve must be 1");
    for (std::size_t i = 1; i < n; ++i)
        if (!std::isfinite(u[i]) || !(u[i] > u[i - 1]))
            throw InvalidInput("interpolation parameter " + std::to_string(i) + " is not larger than the one before");
    if (closed && !(u.back() < 1.0))
        throw InvalidInput("the last interpolation parameter of a closed curve must be below 1");
}

// Bessel end derivative: the parabola through three consecutive points, differentiated at the end.
Vec2 bessel(Vec2 q0, Vec2 q1, Vec2 q2, double u0, double u1, double u2, bool at_start) {
    const double h0 = u1 - u0, h1 = u2 - u1;
    const Vec2 d01 = (1.0 / h0) * (q1 - q0), d12 = (1.0 / h1) * (q2 - q1);
    const Vec2 d012 = (1.0 / (h0 + h1)) * (d12 - d01);
    return at_start ? d01 - h0 * d012 : d12 + h1 * d012;
}

BSplineCurve interpolate_open(const std::vector<Vec2>& q, const std::vector<double>& u, Vec2 d0, Vec2 d1) {
    const std::size_t n = q.size() - 1;  // data Q0..Qn, control P0..P(n+2)
    std::vector<double> knots(n + 7);
    for (std::size_t i = 0; i < 4; ++i) {
        knots[i] = 0.0;
        knots[n + 3 + i] = 1.0;
    }
    for (std::size_t k = 1; k < n; ++k) knots[k + 3] = u[k];
    std::vector<Vec2> p(n + 3);
    p[0] = q[0];
    p[1] = q[0] + (knots[4] / 3.0) * d0;
    p[n + 1] = q[n] - ((1.0 - knots[n + 2]) / 3.0) * d1;
    p[n + 2] = q[n];
    if (n >= 2) {
        // Row k (k = 1..n-1): N_k P_k + N_(k+1) P_(k+1) + N_(k+2) P_(k+2) = Q_k, unknowns P2..Pn.
        const std::size_t m = n - 1;
        std::vector<double> sub(m), diag(m), sup(m);
        std::vector<Vec2> rhs(m);
        for (std::size_t k = 1; k < n; ++k) {
            const auto b = basis_functions(knots.data(), static_cast<int>(k + 3), u[k]);
            const std::size_t row = k - 1;
            sub[row] = b[0];
            diag[row] = b[1];
            sup[row] = b[2];
            rhs[row] = q[k];
        }
        rhs[0] = rhs[0] - sub[0] * p[1];
        rhs[m - 1] = rhs[m - 1] - sup[m - 1] * p[n + 1];
        solve_tridiagonal(sub, diag, sup, rhs);
        for (std::size_t j = 0; j < m; ++j) p[j + 2] = rhs[j];
    }
    return BSplineCurve::open(std::move(p), std::move(knots));
}

BSplineCurve interpolate_closed(const std::vector<Vec2>& q, const std::vector<double>& u) {
    const std::size_t k = q.size();
    std::vector<double> breaks(u);
    breaks.push_back(1.0);
    std::vector<double> knots(k + 7);
    for (std::size_t i = 0; i < k + 7; ++i) knots[i] = periodic_knot(breaks, static_cast<int>(i));
    // Row j: C(u_j) = N_j P_j + N_(j+1) P_(j+1) + N_(j+2) P_(j+2) (indices mod K). With the unknowns
    // x_m = P_(m+1) the matrix is cyclic tridiagonal.
    std::vector<double> sub(k), diag(k), sup(k);
    std::vector<Vec2> rhs(q);
    for (std::size_t j = 0; j < k; ++j) {
        const auto b = basis_functions(knots.data(), static_cast<int>(j + 3), u[j]);
        sub[j] = b[0];
        diag[j] = b[1];
        sup[j] = b[2];
    }
    solve_cyclic_tridiagonal(sub, diag, sup, rhs);
    std::vector<Vec2> p(k);
    for (std::size_t i = 0; i < k; ++i) p[i] = rhs[(i + k - 1) % k];
    return BSplineCurve::closed(std::move(p), std::move(breaks));
}

}  // namespace

std::vector<double> curve_parameters(const std::vector<Vec2>& points, bool closed, Parameterization kind) {
    check_input(points, closed);
    const std::size_t n = points.size();
    const std::size_t chords = closed ? n : n - 1;
    std::vector<double> acc(chords + 1, 0.0);
    for (std::size_t i = 0; i < chords; ++i) {
        const double d = norm(points[(i + 1) % n] - points[i]);
        if (!(d > 0))
            throw InvalidInput("points " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                               " to interpolate coincide");
        acc[i + 1] = acc[i] + (kind == Parameterization::centripetal ? std::sqrt(d) : d);
    }
    std::vector<double> u(n);
    for (std::size_t i = 0; i < n; ++i) u[i] = acc[i] / acc[chords];
    u[0] = 0.0;
    if (!closed) u[n - 1] = 1.0;
    return u;
}

BSplineCurve interpolate(const std::vector<Vec2>& points, bool closed, const std::vector<double>& params,
                         const std::optional<EndDerivatives>& ends) {
    check_input(points, closed);
    const std::vector<double> u = params.empty() ? curve_parameters(points, closed) : params;
    check_params(u, points.size(), closed);
    if (closed) {
        if (ends) throw InvalidInput("a closed curve is periodic: it takes no end derivatives");
        return interpolate_closed(points, u);
    }
    EndDerivatives d;
    if (ends) {
        if (!finite(ends->start) || !finite(ends->end)) throw InvalidInput("the end derivatives are not finite");
        d = *ends;
    } else if (points.size() == 2) {
        d.start = d.end = points[1] - points[0];
    } else {
        const std::size_t n = points.size() - 1;
        d.start = bessel(points[0], points[1], points[2], u[0], u[1], u[2], true);
        d.end = bessel(points[n - 2], points[n - 1], points[n], u[n - 2], u[n - 1], u[n], false);
    }
    return interpolate_open(points, u, d.start, d.end);
}

}  // namespace easytoy
