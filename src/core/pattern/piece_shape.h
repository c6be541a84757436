// src/core/pattern/piece_shape.h — shape analysis of pattern pieces used by build_pieces: the
// grain-line direction and the congruence test behind "cut 2" / "cut 2, one mirrored".
//
// Contract:
//   - grain_line: the arrow described in piece.h (flat image of `up`, else the main axis),
//     centred on the outline's centroid, 60 % of the outline's extent along it.
//   - congruent(a, b, reflect, tol): true if closed polygon b, reflected first when `reflect`,
//     can be moved by a rotation and translation onto a so that every point of either outline is
//     within tol of the other (compared on 128 points resampled by arc length). Shapes are
//     aligned by centroid and principal axes; when the two principal moments are within 5 %
//     (no reliable axis, e.g. a disc), every whole degree is tried.
//   - mark_duplicates: sets duplicate_of/count/mirrored_pair/count_text as piece.h describes;
//     pieces with a printed texture (PatternPiece::texture) are duplicates only when their
//     textures also cover the same area with each colour (within 2 % of the piece's area), and a
//     piece with an opening (PatternPiece::opening) is never the twin of one without, nor one
//     with more or fewer appliqué placements or stitch guides (PatternPiece::guides).
#pragma once
#include <vector>

#include "core/pattern/patch.h"
#include "core/pattern/piece.h"

namespace easytoy {

GrainLine grain_line(const Patch& patch, const std::vector<Vec2>& uv, const std::vector<Vec2>& outline, Vec3 up);

bool congruent(const std::vector<Vec2>& a, const std::vector<Vec2>& b, bool reflect, double tolerance);

void mark_duplicates(std::vector<PatternPiece>& pieces);

//! Area centroid of a closed polygon (the vertex mean if it has no area).
Vec2 polygon_centroid(const std::vector<Vec2>& polygon);

}  // namespace easytoy
