// src/core/mesh/normals_update.h — vertex normals brought up to date after some vertices moved,
// without recomputing the whole mesh's: what the window's live previews upload (issue 25).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

//! Brings `normals` (vertex_normals() of the mesh before some vertices moved, indexed by idx())
//! up to date after the vertices `moved` moved (same connectivity). The vertices whose normal
//! that changes, the corners of the faces around `moved`, are recomputed bit for bit as
//! vertex_normals() gives them (each sums its faces in the same order, with the same formula) and
//! listed in `changed`, ascending by idx(). `faces`, when given, receives the faces with a corner
//! in `changed` (whose corners' normals changed), ascending by idx(). Repeated or isolated
//! vertices in `moved` are fine. Cost: O(faces around `changed`) plus a pass over V + F marks.
//! \pre normals.size() == mesh.surface().num_vertices()
void update_vertex_normals(const Mesh& mesh, const std::vector<VertexId>& moved, std::vector<Vec3>& normals,
                           std::vector<std::uint32_t>& changed, std::vector<std::uint32_t>* faces = nullptr);

namespace normals_detail {
//! The angle-weighted normal face `f` adds at each of its corners c[i]: its unit normal times the
//! corner's angle. The one formula of vertex_normals() and update_vertex_normals().
inline void face_corner_normals(const Mesh& mesh, FaceId f, std::array<VertexId, 3>& c, Vec3 out[3]) {
    c = mesh.corners(f);
    const Vec3 p[3] = {mesh.position(c[0]), mesh.position(c[1]), mesh.position(c[2])};
    const Vec3 fn = normalized(cross(p[1] - p[0], p[2] - p[0]));
    for (int i = 0; i < 3; ++i) {
        const Vec3 e1 = normalized(p[(i + 1) % 3] - p[i]), e2 = normalized(p[(i + 2) % 3] - p[i]);
        const double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
        out[i] = angle * fn;
    }
}
}  // namespace normals_detail

}  // namespace easytoy
