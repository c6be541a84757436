// src/core/pattern/crease_seams.h — seams along the sharp creases of a closed mesh (the rims of a
// cylinder's caps, a cube's edges, where a limb was merged onto a body): where a sewn toy has its
// seams anyway, since a flat piece cannot fold over a crease without stretching.
//
// Contract: a crease edge is one whose two faces' normals differ by at least `min_angle_deg`.
// Crease chains that end in the open (a crease fading out, or a lone sharp edge) are pruned back
// to where they meet other creases, since a seam ending inside a piece is a slit; what is left is
// a network of loops. Connected parts of it with fewer than `min_edges` edges are dropped (noise).
// A region the creases fence off that is smaller than `limits` (by default 100 mm², the pattern's
// absolute sliver limit, see pattern_check.h) loses the creases round it, and the chains this
// leaves dangling are pruned again: the tip of a claw or a spike a few mm across is no piece a
// maker can cut and sew, and it flattens as part of its neighbour instead (an imported dinosaur's
// claws made 7 pieces of 0.1–20 mm²). A region over 100 mm² but under 1 % of the object keeps its
// creases: uncreasing it changes the pieces round it (the corpus elephant went from 17 pieces to
// 23), and seam_cut merges it if it is still a sliver at the end. Never more than a tenth of the
// mesh's area.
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

struct CreaseLimits {
    double min_region_mm2 = 100;       //!< a region fenced off by creases must have this area (mm²)…
    double min_region_fraction = 0;     //!< … or this share of the mesh's area, whichever is larger
};

//! Cost: O(n) per round of uncreasing (at most 16; one when no region is too small).
//! \throw TopologyError if the mesh is open or non-manifold, naming the edge
std::vector<Seam> crease_seams(const Mesh& mesh, double min_angle_deg = 40, int min_edges = 8,
                               const CreaseLimits& limits = {});

}  // namespace easytoy
