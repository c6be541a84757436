// src/core/pattern/flatten_patches.h — flattens all patches of a cut surface so that the two
// sides of every seam come out the same length (issue 9: "the two sides of every seam within
// 0.3 % of each other's length").
//
// Why not simply keep every seam side at its 3D length (FlattenOptions' default)? A flat piece of
// a curved surface cannot keep both its interior and its outline at their 3D lengths: on a sphere
// gore, ARAP lets the sides come out ~4.6 % long at 1.1 % mean strain, and forcing them to their
// 3D length raises the mean strain to ~3 %. What sewing needs is that the two sides match.
#pragma once
#include <vector>

#include "core/ops/progress.h"
#include "core/pattern/flatten.h"

namespace easytoy {

//! Flattens every patch of a cut surface so that the two sides of every seam come out the same
//! length: a pass of plain ARAP tells how much each seam side wants to stretch (on a sphere, the
//! sides of a gore come out some % longer than in 3D: a flat piece of a curved surface cannot
//! keep both its interior and its outline at their 3D lengths); each seam then gets the
//! length-weighted mean ratio of its sides, and the patches whose sides are off it are relaxed
//! again with the springs aimed at that ratio, from their first layout. The ratio is kept within
//! 1 ± 30 % (kMaxSeamStretch): a dome's outline, ARAP alone, comes out up to ~40 % long, and a
//! side that cannot follow (a darted neighbour) would then be held back; holding seams at their
//! 3D length instead (tried: within 5 %) halved a hemisphere piece's area, doubled its strain
//! (10.9 -> 24 %) and stuffed two of them into 0.31 of the ball's volume. A piece that far from
//! flat needs darts (auto_darts). A third pass: where a side could not reach its
//! seam's ratio (its outline would fold, at a neck), the seam takes that side's ratio and its
//! other sides are relaxed again to it. Progress runs over the three passes; the springs'
//! weight, iterations and start come from `options`. Same errors as flatten.
std::vector<FlatPatch> flatten_patches(const std::vector<Patch>& patches, const FlattenOptions& options = {},
                                       const ProgressCallback* progress = nullptr);

}  // namespace easytoy
