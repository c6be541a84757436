// src/core/ops/curve_loops.h — the closed loops of a set of marked edges (merge's intersection
// curve, "where the parts join"), as vertex indices in an order that follows from the mesh's
// numbering alone, so that replays give the same loops.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

//! The loops the edges marked in `marked` make, in canonical order (canonical_loops). A run that
//! meets a vertex with other than two marked edges (three parts meeting at a point) is left out,
//! and so is a loop of fewer than 3 vertices. Cost: O(edges + marked log marked). Errors: none.
std::vector<std::vector<std::uint32_t>> curve_loops(const SurfaceMesh& sm, const SurfaceMesh::Property_map<EdgeId, bool>& marked);

//! Puts loops (each at least 3 distinct indices, the first not repeated) in canonical order, after
//! their vertices were renumbered: each starts at its smallest index and goes on towards the
//! smaller of that vertex's two neighbours, and the loops are sorted by their first index. O(n log n).
void canonical_loops(std::vector<std::vector<std::uint32_t>>& loops);

}  // namespace easytoy
