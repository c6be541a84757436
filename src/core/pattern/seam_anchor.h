// src/core/pattern/seam_anchor.h — a seam anchor at a point of a mesh face, for seams made by the
// program rather than drawn (pattern/suggest_seams, pattern/crease_seams): the point is projected
// onto the face's plane, its barycentric weights (Mesh::corners order) clamped into the face and
// renormalised, and its normal interpolated from the vertex normals (seam_cut walks along the
// plane through two anchors and their mean normal).
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/surface_anchor.h"

namespace easytoy {

//! `vertex_normals` as from mesh/normals.h (indexed by VertexId::idx()). O(1).
SurfaceAnchor anchor_on_face(const Mesh& mesh, const std::vector<Vec3>& vertex_normals, FaceId face, Vec3 p);

}  // namespace easytoy
