// src/core/mesh/normals.h — face and vertex normals.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

//! Unit normal of a triangle (counter-clockwise corners face outward); zero if degenerate.
Vec3 face_normal(const Mesh& mesh, FaceId f);

//! Area of a triangle in mm².
double face_area(const Mesh& mesh, FaceId f);

//! Unit vertex normals, angle-weighted average of the incident face normals, indexed by
//! VertexId::idx() (size num_vertices() including garbage slots). O(faces).
std::vector<Vec3> vertex_normals(const Mesh& mesh);

}  // namespace easytoy
