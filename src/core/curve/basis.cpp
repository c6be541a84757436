#include "core/curve/basis.h"

#include <algorithm>

namespace easytoy {

namespace {
constexpr int kP = 3;
}  // namespace

int find_span(std::span<const double> knots, int last, double u) {
    if (u >= knots[last + 1]) return last;
    if (u <= knots[kP]) return kP;
    // First index s in [3, last] with knots[s] <= u < knots[s+1]: upper_bound on the domain knots.
    const auto begin = knots.begin() + kP;
    const auto end = knots.begin() + last + 2;
    const auto it = std::upper_bound(begin, end, u);
    return static_cast<int>(it - knots.begin()) - 1;
}

std::array<double, 4> basis_functions(const double* knots, int s, double u) {
    std::array<double, 4> n{1.0, 0.0, 0.0, 0.0};
    double left[kP + 1];
    double right[kP + 1];
    for (int j = 1; j <= kP; ++j) {
        left[j] = u - knots[s + 1 - j];
        right[j] = knots[s + j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double temp = n[r] / (right[r + 1] + left[j - r]);
            n[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        n[j] = saved;
    }
    return n;
}

std::array<std::array<double, 4>, 4> basis_derivatives(const double* knots, int s, double u, int order) {
    order = std::clamp(order, 0, kP);
    double ndu[kP + 1][kP + 1];
    double left[kP + 1];
    double right[kP + 1];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= kP; ++j) {
        left[j] = u - knots[s + 1 - j];
        right[j] = knots[s + j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;  // upper triangle: basis functions
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    std::array<std::array<double, 4>, 4> ders{};
    for (int j = 0; j <= kP; ++j) ders[0][j] = ndu[j][kP];
    double a[2][kP + 1];
    for (int r = 0; r <= kP; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= order; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = kP - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : kP - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[k][r] = d;
            std::swap(s1, s2);
        }
    }
    double factor = kP;
    for (int k = 1; k <= order; ++k) {
        for (int j = 0; j <= kP; ++j) ders[k][j] *= factor;
        factor *= (kP - k);
    }
    return ders;
}

}  // namespace easytoy
