// src/core/pattern/nest_roll.h — pattern pieces nested by their outlines on a roll of fabric, for
// the length to buy (issue 24, "materials": "the layout nests the pieces by their outlines").
//
// Contract: nest_on_roll places every piece given (duplicates too: the caller lists every copy
// to cut) by its cutting line on one strip width_mm wide, gap_mm apart and from the strip's
// sides, at 0 or 180 degrees only (the straight grain, which build_pieces turns along +y, stays
// along the roll), with the nester of nest.h (libnest2d's no-fit polygons, each piece by its
// convex hull: two triangles interlock, an L does not take a piece into its corner), largest
// first, each where its top is lowest (nest_backend.h's roll mode: the pile grows along the roll
// like the skyline of layout.h, not round a page's centre). The strip is as long as all the
// pieces stacked (so all fit); the length used is the extent along the roll of the placed
// cutting lines plus a gap at each end. Output: a roll-mode Layout (one sheet,
// width_mm wide, length_mm the length used, placements shifted so the strip starts at y = 0),
// checked by check_nest (nest.h): every cutting line inside the strip, no two overlapping.
// Cost: about 0.1-0.5 s for 10-20 pieces. Throws InvalidInput when a piece is wider than the
// strip at 0 and 180 degrees, or the width is not positive; SolverError when the nester fails.
#pragma once
#include <vector>

#include "core/pattern/layout.h"
#include "core/pattern/piece.h"

namespace easytoy {

Layout nest_on_roll(const std::vector<PatternPiece>& pieces, double width_mm, double gap_mm = 5);

}  // namespace easytoy
