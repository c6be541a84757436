#include "core/curve/tridiagonal.h"

#include <cmath>
#include <vector>

#include "core/util/errors.h"
#include "core/util/finite.h"

namespace easytoy {

namespace {

// Forward elimination and back substitution for several right-hand sides of one matrix.
template <typename T>
void thomas(std::span<const double> sub, std::span<const double> diag, std::span<const double> sup, std::span<T> rhs,
            std::vector<double>& scratch) {
    const std::size_t n = diag.size();
    scratch.resize(n);
    double pivot = diag[0];
    if (!(std::abs(pivot) > 1e-300)) throw SolverError("tridiagonal solve: zero pivot in row 0");
    rhs[0] = (1.0 / pivot) * rhs[0];
    for (std::size_t i = 1; i < n; ++i) {
        scratch[i] = sup[i - 1] / pivot;
        pivot = diag[i] - sub[i] * scratch[i];
        if (!(std::abs(pivot) > 1e-300)) throw SolverError("tridiagonal solve: zero pivot in row " + std::to_string(i));
        rhs[i] = (1.0 / pivot) * (rhs[i] - sub[i] * rhs[i - 1]);
    }
    for (std::size_t i = n - 1; i-- > 0;) rhs[i] = rhs[i] - scratch[i + 1] * rhs[i + 1];
}

}  // namespace

void solve_tridiagonal(std::span<const double> sub, std::span<const double> diag, std::span<const double> sup,
                       std::span<Vec2> rhs) {
    std::vector<double> scratch;
    thomas(sub, diag, sup, rhs, scratch);
    for (const Vec2& v : rhs)
        if (!finite(v)) throw SolverError("tridiagonal solve: the result is not finite");
}

void solve_cyclic_tridiagonal(std::span<const double> sub, std::span<const double> diag, std::span<const double> sup,
                              std::span<Vec2> rhs) {
    const std::size_t n = diag.size();
    if (n < 3) throw SolverError("cyclic tridiagonal solve needs at least 3 unknowns");
    // A = T + u v^T with u = (g, 0, .., 0, sup[n-1]) and v = (1, 0, .., 0, sub[0] / g):
    // T is A with its two corners removed and its first and last diagonal entries corrected.
    const double alpha = sub[0];     // A[0][n-1]
    const double beta = sup[n - 1];  // A[n-1][0]
    const double g = -diag[0];
    std::vector<double> d(diag.begin(), diag.end());
    d[0] -= g;
    d[n - 1] -= alpha * beta / g;
    std::vector<double> scratch;
    thomas<Vec2>(sub, d, sup, rhs, scratch);
    std::vector<double> z(n, 0.0);
    z[0] = g;
    z[n - 1] = beta;
    thomas<double>(sub, d, sup, std::span<double>(z), scratch);
    const double vz = z[0] + alpha / g * z[n - 1];
    if (!(std::abs(1.0 + vz) > 1e-300)) throw SolverError("cyclic tridiagonal solve: the system is singular");
    const Vec2 vy = rhs[0] + (alpha / g) * rhs[n - 1];
    const Vec2 f = (1.0 / (1.0 + vz)) * vy;
    for (std::size_t i = 0; i < n; ++i) {
        rhs[i] = rhs[i] - z[i] * f;
        if (!finite(rhs[i])) throw SolverError("cyclic tridiagonal solve: the result is not finite");
    }
}

}  // namespace easytoy
