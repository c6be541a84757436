// src/core/util/finite.h — whether every coordinate of a point is a finite number (no NaN, no
// infinity): the one check that curve fitting, the solvers and the simulation use on their inputs
// and results.
#pragma once
#include <cmath>

#include "core/util/geometry.h"

namespace easytoy {

inline bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace easytoy
