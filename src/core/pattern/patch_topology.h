// src/core/pattern/patch_topology.h — checks that a patch is a topological disk, the only shape
// that lies flat without a cut, and tells where a seam is needed otherwise (issue 9).
//
// The boundary is found from the triangles (edges used by one triangle), not from the Patch's
// own loops, so the test holds for whatever the triangles say.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

struct PatchTopology {
    std::vector<std::vector<std::uint32_t>> loops;    //!< boundary loops, patch on the left
    std::vector<std::array<std::uint32_t, 2>> edges;  //!< unique, a < b, sorted
    std::vector<char> on_boundary;                    //!< per vertex
};

//! Throws, with `op` ("flatten") leading the message: InvalidInput for bad or repeated indices,
//! an unused vertex or no triangles; TopologyError for a non-manifold or inconsistently oriented
//! edge, a vertex where the boundary touches itself, a closed patch (needs a seam to open it),
//! several boundary loops (needs a seam joining them: the closest points of two loops are named)
//! and handles (Euler characteristic != 1: a seam around each).
PatchTopology disk_topology(const Patch& patch, const std::string& op);

}  // namespace easytoy
