// src/core/pattern/sewing_pairs.h — which piece edges get sewn to which: every stretch of a seam
// shared by two pieces (or by the two legs of a dart in one piece), with both flat lengths.
//
// A seam may run along several pieces (a front/back loop crossed by a side seam): its sides are
// then several stretches, each sewn to a different piece, and only the two sides of one stretch
// must have the same length. The two sides are found through Patch::source_vertex: a boundary
// edge u→v (source vertices) of one patch is sewn to the boundary edge v→u of the other side.
// A stretch is a maximal run of consecutive boundary edges of one loop with the same seam and the
// same piece on the other side.
//
// A stretch whose two sides are both shorter than kMinSewnStretchMm (1 mm, under half of one
// stitch of 2–2.5 mm) is not sewn as a stretch of its own: it is where seams meet (a seam crossing
// another a few tenths of a millimetre off one point, or a dart's end grazing the next piece), and
// a sewer passes it inside the stitch that joins the neighbouring stretch. Its two sides are added
// to the longest stretch of the same seam (side a to side a), which then carries its mismatch too,
// and it is not listed. A seam whose every stretch is that short keeps them all.
//
// Cost: O(boundary edges · log). Throws InvalidInput when flats and patches do not match.
#pragma once
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

struct SewingPair {
    int seam = -1;
    int patch_a = 0, patch_b = 0;  //!< patch indices; equal for the two legs of a dart
    double flat_a_mm = 0, flat_b_mm = 0;  //!< flat lengths of the two sides (what is sewn)
    double space_mm = 0;                  //!< 3D length of the stretch on the model
    //! |a − b| over their mean, in % (0 when both are 0).
    double difference_pct() const;
};

//! Under this flat length (both sides) a stretch is folded into its seam's longest stretch.
inline constexpr double kMinSewnStretchMm = 1.0;

//! One entry per stretch (short ones folded, see above), ordered by seam, then by the first
//! side's patch and position.
std::vector<SewingPair> sewing_pairs(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats);

}  // namespace easytoy
