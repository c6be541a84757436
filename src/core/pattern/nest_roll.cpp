// src/core/pattern/nest_roll.cpp — see nest_roll.h for the contract.
#include "core/pattern/nest_roll.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/pattern/nest.h"
#include "core/pattern/nest_backend.h"
#include "core/util/errors.h"

namespace easytoy {

Layout nest_on_roll(const std::vector<PatternPiece>& pieces, double width_mm, double gap_mm) {
    if (!(width_mm > 0) || !(gap_mm >= 0)) throw InvalidInput("nest_on_roll: the width must be over 0 mm and the gap not negative");
    Layout layout;
    layout.width_mm = width_mm;
    layout.sheets = 1;
    if (pieces.empty()) return layout;
    // Phase 1: the cutting lines, and a strip long enough for all of them stacked.
    std::vector<std::vector<std::array<double, 2>>> polygons;
    double stacked = gap_mm;
    for (const PatternPiece& p : pieces) {
        const std::vector<Vec2>& line = p.allowance.empty() ? p.outline : p.allowance;
        const auto [lo, hi] = bounds(line);
        if (hi.x - lo.x + 2 * gap_mm > width_mm)
            throw InvalidInput(p.name + " is " + std::to_string(int(hi.x - lo.x + 0.5)) + " mm wide with its allowance: wider than the " +
                               std::to_string(int(width_mm + 0.5)) + " mm fabric (turned 0 or 180 degrees, to keep the grain)");
        stacked += hi.y - lo.y + gap_mm;
        std::vector<std::array<double, 2>> poly;
        for (Vec2 q : line) poly.push_back({q.x, q.y});
        polygons.push_back(std::move(poly));
    }
    // Phase 2: nested in a bin smaller by a gap all round (the nester keeps only roughly to its
    // edge, nest.cpp), shifted back.
    std::vector<nest_backend::Placed> placed;
    try {
        placed = nest_backend::nest(polygons, width_mm - 2 * gap_mm, stacked, gap_mm, -1, true);
    } catch (const std::runtime_error& e) {
        throw SolverError(std::string("the pattern pieces could not be nested on the roll: ") + e.what());
    }
    double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
    for (std::size_t k = 0; k < placed.size(); ++k) {
        if (placed[k].bin != 0)
            throw SolverError("the pattern pieces could not be nested on the roll: " + pieces[k].name + " was not placed");
        Placement pl;
        pl.piece = int(k);
        pl.rotation_deg = 90.0 * placed[k].quarter_turns;
        pl.offset = {placed[k].offset[0] + gap_mm, placed[k].offset[1] + gap_mm};
        for (const auto& q : polygons[k]) {
            const double y = pl.apply({q[0], q[1]}).y;
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
        layout.placements.push_back(pl);
    }
    // Phase 3: checked in the bin, then the strip starts a gap before the first cutting line.
    Nesting check;
    check.layout = layout;
    check.layout.length_mm = stacked + 2 * gap_mm;
    NestOptions o;
    o.page_w_mm = width_mm;
    o.page_h_mm = stacked + 2 * gap_mm;
    o.gap_mm = 0;  // the bin was already a gap smaller; the check asks for no overlap, inside
    std::vector<PatternPiece> all = pieces;
    for (PatternPiece& p : all) p.duplicate_of = -1;
    if (const std::string bad = check_nest(all, check, o); !bad.empty())
        throw SolverError("the pattern pieces could not be nested on the roll: " + bad);
    for (Placement& pl : layout.placements) pl.offset = pl.offset + Vec2{0, gap_mm - y0};
    layout.length_mm = y1 - y0 + 2 * gap_mm;
    return layout;
}

}  // namespace easytoy
