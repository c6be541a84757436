// src/core/pattern/suggest_cut.h — "Suggest cut" (paper: "The cutting line is suggested by the
// interface, which seeks the greatest gradient-descending direction in the energy field of 2D
// patterns"; issue 9): a dart from a piece's boundary into its area of highest strain.
//
// Contract: the strain energy of every vertex (pattern/strain.h) is smoothed over its
// neighbours; the dart's tip is the highest interior peak of it (where the energy rises only
// towards the outline, the highest interior vertex). From the tip the path
// follows the steepest descent of the energy (the neighbour with the largest energy drop per mm);
// where the energy has a dip short of the boundary it continues along the shortest way out.
// The result runs from the boundary to the tip, on the patch's vertices, object-local, keeping
// only the vertices that hold it within half a mean edge of that vertex walk (Douglas–Peucker): the
// walk zig-zags from vertex to vertex, and a dart sewn along it would be jagged; a seam cut runs
// straight between the points kept.
// Throws InvalidInput if the flat layout does not fit the patch, or if the patch has no interior
// vertex (nothing to cut into).
#pragma once
#include <cstdint>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

struct CutPoint {
    Vec3 position;              //!< object-local, mm, on the patch
    std::uint32_t face = 0;     //!< a patch triangle containing it
    Vec3 barycentric{1, 0, 0};  //!< its weights on that triangle's corners
    std::uint32_t vertex = 0;   //!< the patch vertex it is at
};

struct SuggestedCut {
    std::vector<CutPoint> path;  //!< path.front() on the boundary, path.back() the tip
    double tip_energy = 0;       //!< smoothed strain energy at the tip
    double length = 0;           //!< 3D length of the path, mm
};

SuggestedCut suggest_cut(const Patch& patch, const FlatPatch& flat);

}  // namespace easytoy
