// src/core/pattern/pattern_report.cpp — see pattern_report.h for the contract.
#include "core/pattern/pattern_report.h"

#include <algorithm>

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
    report["seams"] = nlohmann::json::array();
    for (const SeamSides& s : seam_sides(patches, flats)) {
        nlohmann::json sides = nlohmann::json::array();
        double lo = 1e300, hi = -1e300;
        for (const SeamSide& side : s.sides) {
            sides.push_back({{"patch", side.patch}, {"length_mm", side.flat_mm}, {"length_3d_mm", side.space_mm}});
            lo = std::min(lo, side.flat_mm);
            hi = std::max(hi, side.flat_mm);
        }
        report["seams"].push_back({{"seam", s.seam},
                                   {"label", seam_name(options, s.seam)},
                                   {"sides", sides},
                                   {"length_difference_mm", s.sides.empty() ? 0.0 : hi - lo}});
    }
    return report;
}

}  // namespace easytoy
