// src/core/pattern/pattern_report.cpp — see pattern_report.h for the contract.
#include "core/pattern/pattern_report.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/pattern/sewing_pairs.h"
#include "core/util/errors.h"

namespace easytoy {

nlohmann::json pattern_report(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                              const std::vector<PatternPiece>& pieces, const PieceOptions& options) {
    if (pieces.size() != patches.size() || flats.size() != patches.size())
        throw InvalidInput("pattern report: " + std::to_string(patches.size()) + " patches, " + std::to_string(flats.size()) +
                           " flat patches and " + std::to_string(pieces.size()) + " pieces must match");
    nlohmann::json report;
    report["pieces"] = nlohmann::json::array();
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PatternPiece& p = pieces[i];
        report["pieces"].push_back({{"name", p.name},
                                    {"patch", p.patch},
                                    {"area_mm2", p.area_mm2},
                                    {"perimeter_mm", polygon_perimeter(p.outline)},
                                    {"mean_edge_strain", flats[i].mean_edge_strain},
                                    {"max_edge_strain", flats[i].max_edge_strain},
                                    {"count", p.count},
                                    {"count_text", p.count_text},
                                    {"mirrored_pair", p.mirrored_pair},
                                    {"duplicate_of", p.duplicate_of}});
    }
    // Every stretch of seam between two pieces, with both flat lengths: what gets sewn together.
    const std::vector<SewingPair> pairs = sewing_pairs(patches, flats);
    std::map<int, double> worst_mm;  // per seam, the largest difference of one of its pairs
    report["pairs"] = nlohmann::json::array();
    for (const SewingPair& q : pairs) {
        worst_mm[q.seam] = std::max(worst_mm[q.seam], std::abs(q.flat_a_mm - q.flat_b_mm));
        report["pairs"].push_back({{"seam", seam_name(options, q.seam)},
                                   {"pieces", {pieces[static_cast<std::size_t>(q.patch_a)].name, pieces[static_cast<std::size_t>(q.patch_b)].name}},
                                   {"lengths_mm", {q.flat_a_mm, q.flat_b_mm}},
                                   {"length_3d_mm", q.space_mm},
                                   {"difference_pct", q.difference_pct()}});
    }
    report["seams"] = nlohmann::json::array();
    for (const SeamSides& s : seam_sides(patches, flats)) {
        nlohmann::json sides = nlohmann::json::array();
        for (const SeamSide& side : s.sides)
            sides.push_back({{"patch", side.patch}, {"length_mm", side.flat_mm}, {"length_3d_mm", side.space_mm}});
        report["seams"].push_back({{"seam", s.seam},
                                   {"label", seam_name(options, s.seam)},
                                   {"sides", sides},
                                   {"length_difference_mm", worst_mm.count(s.seam) ? worst_mm[s.seam] : 0.0}});
    }
    return report;
}

}  // namespace easytoy
