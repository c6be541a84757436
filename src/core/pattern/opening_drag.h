// src/core/pattern/opening_drag.h — the inverse of where an opening lands on the pieces
// (pattern/opening_place.h), for dragging it along its seam in the window (issue 24, "a drag
// along the seam in the window"): a point on a piece, as the `at` of the `opening` op.
//
// Contract: seam_fraction_at returns the fraction 0..1 of the seam's sewn length, from its first
// vertex along SeamCut::seam_vertices (measured as place_opening measures it: every edge at the
// mean flat length of its two sides), at the seam vertex on piece `patch`'s border nearest to q
// (q in that piece's coordinates, PatternPiece::outline's). −1 when the seam or patch index is
// out of range, the seam has no length, or none of its vertices is on that piece. Implemented in
// opening_place.cpp, with the measure it shares. Cost: O(seam edges · log + border vertices).
#pragma once
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

struct PatternPiece;  // pattern/piece.h
struct SeamCut;       // pattern/seam_cut.h

double seam_fraction_at(const SeamCut& cut, const std::vector<FlatPatch>& flats, const std::vector<PatternPiece>& pieces,
                        int seam, bool closed, int patch, Vec2 q);

}  // namespace easytoy
