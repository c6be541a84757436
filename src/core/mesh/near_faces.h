// src/core/mesh/near_faces.h — the faces of a mesh that come within a distance of some of a set
// of points, found without a tree: re-anchoring a few thousand paint and seam anchors on a
// million-face merge result needs a closest-point tree over only the faces near them.
#pragma once
#include <span>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

//! Every face with a point within `radius` of one of `points`, and maybe some a little farther
//! (up to about 2·√3·radius: the test is on a grid of cells of side `radius` against the face's
//! bounding box), in the mesh's face order. O(F + P). A non-positive or non-finite radius, or no
//! points, gives no faces.
std::vector<FaceId> faces_near_points(const Mesh& mesh, std::span<const Vec3> points, double radius);

}  // namespace easytoy
