// src/core/pattern/pattern_report.h — the .json pattern report (RECIPES.md, `export` to .json).
//
// Contract: {"pieces": [{"name", "patch", "area_mm2" (inside the sewing line), "perimeter_mm",
// "mean_edge_strain", "max_edge_strain" (fractions, from the FlatPatch), "count", "count_text",
// "mirrored_pair", "duplicate_of" (-1 or a piece index)}], "seams": [{"seam", "label",
// "sides": [{"patch", "length_mm" (flat, what is sewn), "length_3d_mm"}],
// "length_difference_mm" (the worst sewing pair of the seam: the largest |a − b| of its pairs)}],
// "pairs": [{"seam" (label), "pieces": [name a, name b], "lengths_mm": [a, b] (flat),
// "length_3d_mm", "difference_pct" (|a − b| over their mean)}]} — one pair per stretch of seam
// shared by two pieces (sewing_pairs.h; one under 1 mm is folded into its seam's longest), so a
// seam along several pieces lists each stretch and its sides, rather than comparing sides that
// are never sewn together. `pieces` are build_pieces' output for these patches; the seam labels
// come from `options`.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "core/pattern/patch.h"
#include "core/pattern/piece.h"

namespace easytoy {

nlohmann::json pattern_report(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                              const std::vector<PatternPiece>& pieces, const PieceOptions& options = {});

}  // namespace easytoy
