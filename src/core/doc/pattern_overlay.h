// src/core/doc/pattern_overlay.h — what the window draws over the model from the patterns and the
// stuffed preview, computed here (no Qt) so that a test can check it: the fabric strain of each
// face of an object's mesh (the Strain heat map on the model), and the ring around the place
// where the stuffed toy is furthest from the design, in a frame that faces out of the surface.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/util/geometry.h"

namespace easytoy {

//! One value per face of `mesh` (the object's mesh that `pattern` was cut from), in the order of
//! mesh.surface().faces(), the order of a per-face colour buffer: the largest strain
//! (FlatPatch::face_strain) of the flat triangles cut from that face, 0 for a face no piece
//! covers. A face split by a seam lies in several pieces: it shows the most stretched part.
//! Triangles whose cut face `pattern` does not map back (stale or partial data) are skipped.
//! Cost: O(faces of mesh + triangles of the pieces).
std::vector<double> strain_per_face(const ObjectPattern& pattern, const Mesh& mesh);

//! An orthonormal, right-handed frame at a vertex of a triangle mesh: `normal` (the area-weighted
//! normal of the triangles around it, unit, outward for outward-oriented triangles) and two unit
//! tangents with cross(u, v) == normal. u = normal × x̂ normalised (normal × ŷ when the normal
//! is within about 25° of x̂, |normal.x| ≥ 0.9), v = normal × u.
struct VertexFrame {
    Vec3 normal, u, v;
};

//! The frame at `vertex`; nullopt when it is out of range or its triangles have no area (or it is
//! in none). Cost: O(triangles).
std::optional<VertexFrame> vertex_frame(const std::vector<Vec3>& positions,
                                        const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                        std::uint32_t vertex);

//! A closed ring of `segments` points around the stuffed toy's largest deviation
//! (result.deviation.worst_vertex), in the tangent plane of its vertex_frame, radius 5 % of the
//! diagonal of the stuffed toy's bounding box, in world coordinates (the preview's transform
//! applied). Point k is at angle 2πk/segments from u towards v. Empty when the worst vertex has
//! no frame (or segments < 1).
std::vector<Vec3> deviation_ring(const ObjectPreview& preview, int segments = 32);

}  // namespace easytoy
