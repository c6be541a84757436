// src/core/view/view_orientation.h — which way a camera looks, zoom and target aside: what a
// reference drawing belongs to, and what lets view-plane points drawn in one camera be used in
// another (a lasso drawn before a zoom, a paint curve's control points).
#pragma once
#include "core/view/camera.h"

namespace easytoy {

//! True when both look the same way (the same u and v axes, within 1e-9): view-plane coordinates
//! of one then map to the other by a shift only (a.to_view(b.to_world(uv))).
bool same_orientation(const Camera& a, const Camera& b);
//! Which way `c` looks and nothing else: its preset, yaw and pitch, with zoom 1 and target 0.
Camera orientation_of(const Camera& c);

}  // namespace easytoy
