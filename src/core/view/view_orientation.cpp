#include "core/view/view_orientation.h"

namespace easytoy {

bool same_orientation(const Camera& a, const Camera& b) {
    return norm(a.u_axis() - b.u_axis()) < 1e-9 && norm(a.v_axis() - b.v_axis()) < 1e-9;
}

Camera orientation_of(const Camera& c) {
    Camera o;
    o.preset = c.preset;
    o.yaw_deg = c.yaw_deg;
    o.pitch_deg = c.pitch_deg;
    return o;
}

}  // namespace easytoy
