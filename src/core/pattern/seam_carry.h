// src/core/pattern/seam_carry.h — seams found on a coarse copy of a mesh, carried back onto it
// (pattern/suggest_seams' "Resolution": the search runs on the copy, the pieces are flattened on
// the mesh). Object-local millimetres throughout.
#pragma once
#include <cstddef>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/pick.h"
#include "core/pattern/seam.h"

namespace easytoy {

//! The mesh re-meshed isotropically (ops/band remesh_patch, 3 rounds) at the edge length that
//! gives about `faces` equilateral triangles over its area, edges turning by more than
//! `crease_angle_deg` kept. Isotropic, not simplified (ops/simplify): QEM's long thin triangles
//! where the surface is flat are what seam_cut welds and flattening strains on (the cat's search
//! ran for minutes in seam_cut's weld). Empty if re-meshing fails. O(n): ~0.13 s for the
//! teddy's 28.8k-face body.
Mesh coarse_copy(const Mesh& mesh, std::size_t faces, double crease_angle_deg);

//! `seams` moved onto `to`: each anchor to the closest point of `to` (`picker` built on it), its
//! normal interpolated from `to_normals` (mesh/normals.h vertex_normals of `to`). O(anchors · log F).
std::vector<Seam> carried(std::vector<Seam> seams, const Mesh& to, const std::vector<Vec3>& to_normals,
                          const MeshPicker& picker);

//! The proposals of a search on `coarse` (found with `existing_coarse`, the user's seams carried
//! onto it) moved onto `mesh`, so that they cut it as they cut the copy:
//!  - carried();
//!  - an end on a user seam gets that seam's own anchor back (`existing`, the same seams on `mesh`);
//!  - an end within 6 % of a coarse edge of another seam goes onto it (the copy's cut had snapped
//!    it there; the finer mesh would leave the gap open and the pieces joined), that seam getting
//!    the anchor too unless it is the user's (then the end takes its nearer anchor);
//!  - anchors closer than 0.1 of the mesh's mean edge to the previous are dropped, never one
//!    where a seam ends (two coarse crossings 0.09 mm apart with a dart ending on one left a stretch
//!    of 0.014 mm between pieces, "3.3 % apart").
//! The user's seams are never changed. O(anchors · log F + ends · anchors).
std::vector<Seam> carry_back(const std::vector<Seam>& proposals, const Mesh& coarse,
                             const std::vector<Seam>& existing_coarse, const std::vector<Seam>& existing,
                             const Mesh& mesh);

}  // namespace easytoy
