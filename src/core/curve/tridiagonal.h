// src/core/curve/tridiagonal.h — O(n) solvers for the banded systems of spline interpolation.
#pragma once
#include <span>

#include "core/util/geometry.h"

namespace easytoy {

//! Solves the tridiagonal system  sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = rhs[i]
//! (sub[0] and sup[n-1] are ignored) for Vec2 unknowns, in place: rhs becomes x.
//! Thomas algorithm without pivoting: stable for the diagonally dominant / totally positive
//! matrices of B-spline collocation. O(n) time, O(n) scratch.
//! \pre all spans have the same size n >= 1
//! \throw SolverError if a pivot vanishes or the result is not finite
void solve_tridiagonal(std::span<const double> sub, std::span<const double> diag, std::span<const double> sup,
                       std::span<Vec2> rhs);

//! Solves the cyclic tridiagonal system  sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = rhs[i]
//! with indices modulo n (so sub[0] couples x[n-1] and sup[n-1] couples x[0]), in place.
//! Sherman–Morrison on top of solve_tridiagonal: two O(n) solves.
//! \pre all spans have size n >= 3
//! \throw SolverError if the system is singular or the result is not finite
void solve_cyclic_tridiagonal(std::span<const double> sub, std::span<const double> diag, std::span<const double> sup,
                              std::span<Vec2> rhs);

}  // namespace easytoy
