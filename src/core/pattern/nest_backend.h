// src/core/pattern/nest_backend.h — the one door to libnest2d (Debian's libnest2d-dev, the nester
// Cura uses, on Clipper), for nest.cpp only. libnest2d 5.0's headers do not compile as C++20
// (an ambiguous comparison of its Radians type), so nest_backend.cpp is the one C++17 file of the
// core, and this header uses only the standard library.
//
// Contract: nests closed polygons (mm, counter-clockwise, any start; no repeated last point) into
// as few bins of bin_w × bin_h mm as it can, each polygon at 0, 90, 180 or 270 degrees, kept
// gap_mm apart and inside the bin, each by its convex hull (libnest2d's no-fit polygons are those
// of convex shapes: on a concave outline they let pieces overlap by up to 470 mm²). Every polygon
// must fit a bin (the caller filters); NFP placement (libnest2d's NfpPlacer, first-fit selection,
// one thread: the result depends on nothing else). The nester keeps only roughly to the bin's
// edge: the caller gives it a smaller bin.
// Cost: about 0.1-0.5 s for 10-20 pieces of a few hundred vertices. Throws std::runtime_error
// with libnest2d's message when it fails.
#pragma once
#include <array>
#include <vector>

namespace easytoy::nest_backend {

struct Placed {
    int bin = -1;             //!< -1: not placed
    int quarter_turns = 0;    //!< counter-clockwise, 0..3
    std::array<double, 2> offset{0, 0};  //!< mm: bin point = R(quarter_turns) p + offset, bin corner at (0, 0)
};

//! `first`: the index of a polygon placed before all the others (on bin 0), or -1; the others go
//! largest first. `roll`: for a roll of fabric (nest_roll.h) — each polygon at 0 or 180 degrees
//! only (the grain stays along the bin's height, the roll's length), the first in the bin's
//! bottom left corner and each next one where its bounding box's top is lowest (then leftmost),
//! inside the bin, so the pile grows along the roll; without it, pages — every quarter turn,
//! the pile gathered round the bin's centre (libnest2d's default objective).
std::vector<Placed> nest(const std::vector<std::vector<std::array<double, 2>>>& polygons, double bin_w_mm,
                         double bin_h_mm, double gap_mm, int first = -1, bool roll = false);

}  // namespace easytoy::nest_backend
