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

#include "core/util/progress.h"
#include "core/pattern/flatten.h"

namespace easytoy {

//! Flattens every patch of a cut surface so that the two sides of every seam come out the same
//! length: a pass of plain ARAP tells how much each seam edge wants to stretch (on a sphere, the
//! sides of a gore come out some % longer than in 3D: a flat piece of a curved surface cannot
//! keep both its interior and its outline at their 3D lengths); each seam edge then gets the
//! ratio both its sides reached, averaged along its seam over 10 mm either side (the same ratio
//! for both sides, so they keep the same length edge by edge, and so notch by notch), and the
//! patches whose sides are off it are relaxed again with the springs aimed at those ratios, from
//! their first layout. Why along the seam and not one ratio a seam: a dome's outline wants to be
//! longer flat, but less so at a concave bend (an armpit, the inner corner of a fish's tail);
//! one ratio forced the extra length in there, where the outline folded and crossed itself, and
//! it strained the fabric along the whole seam (the fish's mean strain went 3.8 -> 2.0 %, the
//! teddy's body 10.0 -> 5.7 %). A seam whose sides do not share their edges (patches not made by
//! seam_cut) gets one ratio, the mean of its sides'. Ratios stay within 1 ± 30 % (kMaxSeamStretch):
//! a dome's outline, ARAP alone, comes out up to ~40 % long, and a
//! side that cannot follow (a darted neighbour) would then be held back; holding seams at their
//! 3D length instead (tried: within 5 %) halved a hemisphere piece's area, doubled its strain
//! (10.9 -> 24 %) and stuffed two of them into 0.31 of the ball's volume. A piece that far from
//! flat needs darts (auto_darts). A third pass: where a side could not reach its targets (its
//! outline would fold, at a neck), its seam's targets are scaled down to what that side reached
//! and its other sides are relaxed again to them. A fourth, only for a seam whose sides pass 3
//! left more than 1.5 tolerances (and under 10 %) apart, because a side could not shrink either
//! (a piece far from flat: the soak's design 7, 28 % mean strain, stayed 1.7 % long): its shorter
//! sides are relaxed again to the longest's, in up to 4 rounds while they come closer (0.30 %
//! there). The first pass skips the overlap penalty and
//! the spreading of strain peaks (options.remove_overlaps, spread_peaks): most patches are
//! relaxed again, and those that are not get them from their first layout at the end (the
//! teddy's patterns: 3.5 -> 2.5 s). Each pass lays its patches out on options.threads threads at
//! once (0: every core); what they share is summed in patch order after, so the result does not
//! depend on it. options.progress runs over the passes (called on the calling thread
//! only); the springs' weight, iterations and start come from `options`. Same errors as flatten.
//! The last two results are remembered (thread-safe; the input is compared whole, O(n)): the
//! result depends on nothing else, and the patterns step after suggest_seams, or a second export,
//! flattens the very patches that were just flattened (the teddy body: 1.9 s saved).
std::vector<FlatPatch> flatten_patches(const std::vector<Patch>& patches, const FlattenOptions& options = {});

}  // namespace easytoy
