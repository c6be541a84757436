// src/core/util/barycentric.h — the barycentric weights of a point in a 3D triangle.
#pragma once
#include <cmath>

#include "core/util/geometry.h"

namespace easytoy {

//! Weights (wa, wb, wc), summing to 1, of the projection of q onto the plane of triangle (a, b, c),
//! unclamped (outside the triangle some are negative). A degenerate triangle (no area, to 1e-30
//! of its squared edges' product) gives a third each. O(1).
inline Vec3 barycentric_weights(Vec3 a, Vec3 b, Vec3 c, Vec3 q) {
    const Vec3 e0 = b - a, e1 = c - a, e2 = q - a;
    const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1), d20 = dot(e2, e0), d21 = dot(e2, e1);
    const double den = d00 * d11 - d01 * d01;
    if (!(std::abs(den) > 1e-30)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
    const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    return {1 - v - w, v, w};
}

}  // namespace easytoy
