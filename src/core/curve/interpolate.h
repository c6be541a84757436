// src/core/curve/interpolate.h — global cubic B-spline interpolation through given points
// (The NURBS Book 9.2.2–9.2.4; the paper's Q = AP completed by two end-tangent conditions).
#pragma once
#include <optional>
#include <vector>

#include "core/curve/bspline.h"
#include "core/util/geometry.h"

namespace easytoy {

enum class Parameterization {
    chord_length,  //!< parameter steps proportional to the chords (NURBS Book eq. 9.5)
    centripetal,   //!< steps proportional to the square roots of the chords (eq. 9.6)
};

//! Parameters of the points in [0, 1]. Open: n values from 0 to 1. Closed: K values from 0,
//! all below 1; the closing chord (last point back to the first) ends at 1.
//! \throw InvalidInput if two consecutive points coincide or there are too few points
std::vector<double> curve_parameters(const std::vector<Vec2>& points, bool closed,
                                     Parameterization kind = Parameterization::chord_length);

//! First derivatives dC/du prescribed at the two ends of an open interpolant.
struct EndDerivatives {
    Vec2 start, end;
};

//! The cubic B-spline that passes through every point, at the given parameters (empty: chord
//! length). O(n): one tridiagonal solve (open) or one cyclic tridiagonal solve by
//! Sherman–Morrison (closed); no dense matrix.
//!
//! Open (n >= 2 points Q0..Q(n-1)): knots {0,0,0,0, u1, .., u(n-2), 1,1,1,1} (the interior
//! parameters), n+2 control points, C(u_k) = Q_k and C'(0) = ends.start, C'(1) = ends.end. Without
//! `ends` the end derivatives are Bessel's (the parabola through the first / last three points;
//! the chord for two points). This is scipy's make_interp_spline(u, Q, k=3,
//! bc_type=([(1, start)], [(1, end)])).
//!
//! Closed (K >= 3 points): a periodic spline with breakpoints {u0 = 0, .., u(K-1), 1} and K control
//! points, C(u_k) = Q_k, C2 everywhere including the join; scipy's bc_type='periodic'.
//!
//! \pre params (if given) has one value per point, strictly increasing, open: from exactly 0 to
//!      exactly 1; closed: from exactly 0, last value < 1
//! \throw InvalidInput for too few points, non-finite values, bad parameters, `ends` on a closed
//!        curve; SolverError if the system is singular (it is not, for valid parameters)
BSplineCurve interpolate(const std::vector<Vec2>& points, bool closed, const std::vector<double>& params = {},
                         const std::optional<EndDerivatives>& ends = std::nullopt);

}  // namespace easytoy
