#include "app/view_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace easytoy {

Vec3 euler_deg_about_axis(Vec3 a, double angle_deg) {
    const double t = angle_deg * std::numbers::pi / 180.0, c = std::cos(t), s = std::sin(t), k = 1 - c;
    // Rodrigues' rotation matrix, row-major.
    const double r00 = c + a.x * a.x * k, r01 = a.x * a.y * k - a.z * s;
    const double r10 = a.y * a.x * k + a.z * s, r11 = c + a.y * a.y * k;
    const double r20 = a.z * a.x * k - a.y * s, r21 = a.z * a.y * k + a.x * s, r22 = c + a.z * a.z * k;
    // R = Rz(γ) Ry(β) Rx(α): r20 = −sin β, r21 = cos β sin α, r22 = cos β cos α, r10 = cos β sin γ,
    // r00 = cos β cos γ. At β = ±90° only α − γ (or α + γ) is fixed: put it all in γ.
    const double deg = 180.0 / std::numbers::pi;
    const double beta = std::asin(std::clamp(-r20, -1.0, 1.0));
    if (std::abs(r20) > 1 - 1e-9) return {0, beta * deg, std::atan2(-r01, r11) * deg};
    return {std::atan2(r21, r22) * deg, beta * deg, std::atan2(r10, r00) * deg};
}

}  // namespace easytoy
