// src/app/view_math.h — small conversions between what the mouse and keys do on screen and the
// fields of recipe steps.
#pragma once
#include "core/util/geometry.h"

namespace easytoy {

//! Euler angles (degrees, the transform op's convention: about x, then y, then z) of the rotation
//! by `angle_deg` about the unit `axis` (right-handed).
Vec3 euler_deg_about_axis(Vec3 axis, double angle_deg);

}  // namespace easytoy
