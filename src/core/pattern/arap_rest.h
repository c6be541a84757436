// src/core/pattern/arap_rest.h — the rest shape of each triangle of a patch, for the ARAP energy
// that flatten (flatten.h) and the overlap penalty (flatten_overlap.h) both minimise: one home, so
// the two solve the same energy.
#pragma once
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

//! A triangle's rest shape in a local 2D frame, as edge vectors: edge k runs from corner k+1 to
//! corner k+2 (opposite corner k), mm; and the ARAP weight of edge k, ½·cot of corner k.
struct RestTriangle {
    double x[3][2];
    double w[3];
};

//! Per triangle of `p` (in order), its rest shape from its 3D corners: the frame has its first
//! axis along corner 0 → corner 1 and its second in the triangle's plane. A degenerate triangle
//! (twice its area under 1e-12 of its summed squared edge lengths) gets weights 0: it carries
//! no stiffness. O(triangles).
std::vector<RestTriangle> rest_shapes(const Patch& p);

}  // namespace easytoy
