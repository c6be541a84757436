// src/core/pattern/crease_seams.h — seams along the sharp creases of a closed mesh (the rims of a
// cylinder's caps, a cube's edges, where a limb was merged onto a body): where a sewn toy has its
// seams anyway, since a flat piece cannot fold over a crease without stretching.
//
// Contract: a crease edge is one whose two faces' normals differ by at least `min_angle_deg`.
// Crease chains that end in the open (a crease fading out, or a lone sharp edge) are pruned back
// to where they meet other creases, since a seam ending inside a piece is a slit; what is left is
// a network of loops. Connected parts of it with fewer than `min_edges` edges are dropped (noise).
// The network is split at its junctions (vertices where three or more crease edges meet) into
// open seams from junction to junction; a loop without junctions is one closed seam. Anchors sit
// at the mesh vertices along the crease (seam_cut then follows the mesh edges exactly); seams
// meeting at a junction share its anchor bit for bit, so their ends join. Ids are left empty.
// O(n).
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/pattern/seam.h"

namespace easytoy {

//! \throw TopologyError if the mesh is open or non-manifold, naming the edge
std::vector<Seam> crease_seams(const Mesh& mesh, double min_angle_deg = 40, int min_edges = 8);

}  // namespace easytoy
