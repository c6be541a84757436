// src/core/doc/commands/deform_commands.h — the deformation ops deform_disk, deform_articulate
// and deform_box, and the scene helpers the window's deformation tools share with them (so a live
// preview computes exactly what the command will).
#pragma once
#include <optional>
#include <string>

#include "core/doc/document.h"
#include "core/mesh/mesh.h"
#include "core/ops/deform_box.h"

namespace easytoy {

//! A surface point under a view-plane point: the nearest visible surface along the view direction.
struct ScenePick {
    std::string object;
    FaceId face;
    Vec3 world;  //!< the hit point in world coordinates
    Vec3 local;  //!< the same in the object's local coordinates
};

//! The nearest visible object surface under (u, v) in the document's current view, if any.
//! `only` restricts the search to one object. O(n log n) per object (an AABB tree is built).
std::optional<ScenePick> pick_surface(const Document& doc, Vec2 uv, const std::string& only = {});

//! Local → view coordinates (u, v, depth) of an object seen with `camera`.
Affine object_to_view(const SceneObject& object, const Camera& camera);

//! The box lattice deform_box puts around `object` (axis and optional grid as in the step).
BoxLattice object_box_lattice(const SceneObject& object, const Camera& camera, Vec2 axis_from, Vec2 axis_to,
                              int nu = 0, int nv = 0);

//! The warning a deformation gives when the moved part crosses the surface ("" when count is 0).
std::string self_intersection_warning(const std::string& object, std::size_t count);

}  // namespace easytoy
