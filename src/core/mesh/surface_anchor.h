// src/core/mesh/surface_anchor.h — a point fixed on an object's surface (paint and seams).
#pragma once
#include <cstdint>

#include "core/util/geometry.h"

namespace easytoy {

//! A point on an object's surface: the face it lies on, its barycentric weights (Mesh::corners
//! order), and its object-local position and unit surface normal there (kept so that the anchor
//! can be found again by closest point after the face is gone).
struct SurfaceAnchor {
    std::uint32_t face = 0;
    Vec3 barycentric{1.0 / 3, 1.0 / 3, 1.0 / 3};
    Vec3 point{};
    Vec3 normal{0, 0, 1};
    friend bool operator==(const SurfaceAnchor&, const SurfaceAnchor&) = default;
};

}  // namespace easytoy
