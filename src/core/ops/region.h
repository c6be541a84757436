// src/core/ops/region.h — a region of an object's surface selected by a closed lasso stroke.
//
// The region is the set of faces whose projection the stroke encloses (the face's centroid, seen
// along the view direction, lies inside the closed polygon). By default only the faces the viewer
// sees count: front-facing and not hidden by another part of the same object; `through` selects
// both sides. Regions serve the smoothness tools (simplify, smooth, refine) and later fill
// painting and local deformation.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/polygon.h"  // polygon_contains, which a lasso region is made of
#include "core/view/camera.h"

namespace easytoy {

//! Faces of one mesh by index (FaceId::idx() of a compact mesh, ascending). Empty means "the
//! whole mesh" to the operations that take a region.
struct Region {
    std::vector<std::uint32_t> faces;
    bool empty() const { return faces.empty(); }
};

struct RegionOptions {
    bool through = false;  //!< also the faces on the far side and the hidden ones
};

//! The faces of `mesh`, placed in the world by `to_world`, whose centroids project inside the
//! closed polygon `stroke` (view-plane (u, v) of `view`, in mm; the last point joins the first).
//! Cost: O(F · stroke points) for the enclosure test plus, without `through`, an AABB tree over
//! the mesh (O(F log F)) and one ray per enclosed front-facing face.
//! \throw InvalidInput if the stroke has fewer than 3 points or encloses no area, or if it
//!        encloses no face of the mesh (the message says which and suggests `through`)
Region select_region(const Mesh& mesh, const Affine& to_world, const Camera& view, const std::vector<Vec2>& stroke,
                     const RegionOptions& options = {});

//! Vertex classes of a region on a compact mesh: 0 outside (no region face), 1 on the region's
//! border (region and other faces), 2 inside (only region faces). O(F).
std::vector<std::uint8_t> region_vertex_classes(const Mesh& mesh, const Region& region);

}  // namespace easytoy
