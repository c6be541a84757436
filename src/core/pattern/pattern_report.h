// src/core/pattern/pattern_report.h — the .json pattern report (RECIPES.md, `export` to .json).
//
// Contract: {"pieces": [{"name", "patch", "area_mm2" (inside the sewing line), "perimeter_mm",
// "mean_edge_strain", "max_edge_strain" (fractions, from the FlatPatch), "count", "count_text",
// "mirrored_pair", "duplicate_of" (-1 or a piece index)}], "seams": [{"seam", "label",
// "sides": [{"patch", "length_mm" (flat, what is sewn), "length_3d_mm"}],
// "length_difference_mm" (largest − smallest flat side)}]}. `pieces` are build_pieces' output
// for these patches; the seam labels come from `options`.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "core/pattern/patch.h"
#include "core/pattern/piece.h"

namespace easytoy {

nlohmann::json pattern_report(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                              const std::vector<PatternPiece>& pieces, const PieceOptions& options = {});

}  // namespace easytoy
