// src/core/util/angle.h — the angle between two vectors from their cross and dot products,
// without a call to the C library: the hot loop of the vertex normals (three angles a face)
// spends most of its time in atan2.
#pragma once
#include <numbers>
#include <span>

namespace easytoy {

//! atan2(y, x) for y ≥ 0 (the angle in [0, π] whose sine is proportional to y and cosine to x):
//! the angle at a triangle's corner from |e1 × e2| and e1 · e2. Cephes' rational approximation of
//! atan after reducing the ratio to |r| ≤ 0.66, within 2 ulp of std::atan2 (tests/core/angle_test);
//! no branches, so loops over it vectorise. 0 when x = y = 0 (std::atan2 gives 0 or π).
inline double corner_angle(double y, double x) {
    // std::numbers::pi is the double nearest π; the *Lo terms are what it leaves out.
    constexpr double kPi = std::numbers::pi, kPiLo = 1.2246467991473531772e-16;  // π = kPi + kPiLo
    constexpr double kHalfPi = std::numbers::pi / 2, kHalfPiLo = 6.123233995736765886130e-17;
    constexpr double kQuarterPi = std::numbers::pi / 4, kQuarterPiLo = 3.061616997868382943065e-17;
    const double ax = x < 0 ? -x : x;
    const double lo = ax < y ? ax : y, hi = ax < y ? y : ax;
    // atan(lo/hi) ∈ [0, π/4]: directly below 0.66, else π/4 + atan((lo − hi)/(lo + hi)) (lo − hi
    // is exact there, by Sterbenz's lemma).
    const bool big = lo > 0.66 * hi;
    const double num = big ? lo - hi : lo, den = big ? lo + hi : hi;
    const double t = num / (den > 0 ? den : 1);  // den = 0 only where num = 0
    const double z = t * t;
    const double p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
                      1.228866684490136173410e2) * z - 6.485021904942025371773e1;
    const double q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
                      4.853903996359136964868e2) * z + 1.945506571482613964425e2;
    double a = t + t * (z * p / q);
    a = big ? kQuarterPi + (a + kQuarterPiLo) : a;
    a = ax < y ? kHalfPi + (kHalfPiLo - a) : a;  // atan(hi/lo) = π/2 − atan(lo/hi)
    return x < 0 ? kPi + (kPiLo - a) : a;
}

//! out[i] = corner_angle(y[i], x[i]) for every i (out apart from x and y): the loop compiled for AVX2
//! too, chosen at run time where the processor has it. \pre x, y and out of one size
void corner_angles(std::span<const double> y, std::span<const double> x, std::span<double> out);

}  // namespace easytoy
