// src/core/mesh/faces_under.h — the faces a view's picking rays through a region of its plane can
// meet: a stroke drawn on a 30k-triangle object covers a few hundred of them, so a picker over
// only those (MeshPicker's subset constructor) is built in a fraction of the whole mesh's time and
// casts the stroke's rays to the same hits.
#pragma once
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/view/camera.h"

namespace easytoy {

//! Every face of `mesh` (placed by `to_world`) whose projection on the view plane of `view`
//! meets the bounding box of `points` (view-plane mm) widened by `margin_mm`: a superset of the
//! faces a ray of view.ray() through a point of that box can hit (the test is on the projected
//! corners' bounding box), in the mesh's face order. O(F) with no tree; no points give no faces.
std::vector<FaceId> faces_under_points(const Mesh& mesh, const Affine& to_world, const Camera& view,
                                       std::span<const Vec2> points, double margin_mm);

}  // namespace easytoy
