// src/core/curve/basis.h — cubic B-spline basis functions (The NURBS Book, A2.1–A2.3).
// Low-level helpers shared by the curve module; the degree is fixed at 3.
#pragma once
#include <array>
#include <span>

namespace easytoy {

//! Index s of the knot span [U[s], U[s+1]) that holds u, for a curve with control points
//! 0..last and knot vector U (size last + 5). u below U[3] gives 3; u at or above U[last+1]
//! gives `last`, so the end of the domain belongs to the last span (A2.1). O(log n).
//! \pre knots are nondecreasing, last >= 3, knots.size() == last + 5
int find_span(std::span<const double> knots, int last, double u);

//! The four cubic basis functions N_{s-3..s}(u) that can be nonzero in span s (A2.2).
//! Reads knots[s-2 .. s+3] only, so `knots` may point into a small local window.
//! \pre knots[s] <= u <= knots[s+1] (a little outside is fine: it extrapolates the span)
std::array<double, 4> basis_functions(const double* knots, int s, double u);

//! basis_functions and their derivatives up to `order` (<= 3): out[k][j] is the k-th derivative
//! of N_{s-3+j} at u (A2.3). Rows above `order` are zero. Reads knots[s-2 .. s+3].
std::array<std::array<double, 4>, 4> basis_derivatives(const double* knots, int s, double u, int order);

}  // namespace easytoy
