// src/core/doc/materials.cpp — see materials.h for the contract.
#include "core/doc/materials.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/pattern/layout.h"
#include "core/pattern/nest_roll.h"
#include "core/pattern/sewing_pairs.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

std::uint32_t key(Color c) { return (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | c.b; }

// Phase 1: the fabric per colour, each colour's pieces nested alone on the roll.
std::vector<FabricNeed> fabric_needs(const PatternSet& set, double width_mm) {
    std::map<std::uint32_t, std::vector<PatternPiece>> by_color;
    for (const PatternPiece& p : set.pieces) {
        PatternPiece q = p;
        q.duplicate_of = -1;  // every copy is cut
        q.texture.clear();
        q.texture_colors.clear();
        by_color[key(p.color)].push_back(std::move(q));
    }
    std::vector<FabricNeed> out;
    for (auto& [k, pieces] : by_color) {
        FabricNeed f;
        f.color = pieces.front().color;
        f.pieces = int(pieces.size());
        for (const PatternPiece& p : pieces) {
            f.cut_area_mm2 += std::abs(polygon_area(p.allowance.empty() ? p.outline : p.allowance));
            f.sewn_area_mm2 += p.area_mm2;
        }
        try {
            f.roll_length_mm = nest_on_roll(pieces, width_mm, 5).length_mm;
        } catch (const SolverError&) {
            LayoutOptions lo;
            lo.fabric_width_mm = width_mm;
            lo.include_duplicates = true;
            f.roll_length_mm = layout_pieces(pieces, lo).length_mm;
            f.nested = false;
        }
        out.push_back(f);
    }
    std::stable_sort(out.begin(), out.end(), [](const FabricNeed& a, const FabricNeed& b) { return a.cut_area_mm2 > b.cut_area_mm2; });
    return out;
}

// Phase 2: the appliqués per colour and kind, each group laid out alone across a felt sheet.
std::vector<FeltNeed> felt_needs(const PatternSet& set) {
    std::map<std::pair<std::uint32_t, int>, std::vector<PatternPiece>> groups;
    for (const KitApplique& a : set.kit.appliques) groups[{key(a.color), int(a.use)}].push_back(a.piece);
    std::vector<FeltNeed> out;
    for (auto& [k, pieces] : groups) {
        FeltNeed f;
        f.color = pieces.front().color;
        f.use = KitUse(k.second);
        f.pieces = int(pieces.size());
        double widest = 0;
        for (const PatternPiece& p : pieces) {
            f.cut_area_mm2 += std::abs(polygon_area(p.allowance));
            const auto [lo, hi] = bounds(p.allowance);
            widest = std::max(widest, hi.x - lo.x);
        }
        LayoutOptions lo;
        lo.fabric_width_mm = std::max(kFeltWidthMm, widest + 10);
        lo.gap_mm = 3;
        lo.include_duplicates = true;
        lo.allow_90 = true;
        const Layout layout = layout_pieces(pieces, lo);
        double used_w = 0;
        for (const Placement& pl : layout.placements) {
            const PatternPiece& p = pieces[std::size_t(pl.piece)];
            for (Vec2 q : p.allowance) used_w = std::max(used_w, pl.apply(q).x + lo.gap_mm);
        }
        f.strip_width_mm = std::min(lo.fabric_width_mm, used_w);
        f.strip_length_mm = layout.length_mm;
        out.push_back(f);
    }
    std::stable_sort(out.begin(), out.end(), [](const FeltNeed& a, const FeltNeed& b) { return a.cut_area_mm2 > b.cut_area_mm2; });
    return out;
}

// The sewn length of every stretch of every seam and dart, once (the mean of its two sides).
double sewn_length(const PatternSet& set) {
    double total = 0;
    for (const ObjectPattern& op : set.objects)
        for (const SewingPair& p : sewing_pairs(op.cut.patches, op.flats)) total += 0.5 * (p.flat_a_mm + p.flat_b_mm);
    return total;
}

}  // namespace

double sewing_minutes(const std::vector<SewingStep>& steps, const PatternSet& set, bool machine) {
    double minutes = kCutMinutes * double(set.pieces.size());
    const double speed = machine ? kMachineMmPerS : kHandMmPerS;
    for (const SewingStep& s : steps) {
        switch (s.kind) {
            case SewingStepKind::Dart:
            case SewingStepKind::Seam: minutes += kPinMinutes + s.length_mm / speed / 60.0; break;
            case SewingStepKind::Attach: minutes += kAttachMinutes; break;
            case SewingStepKind::Close: {
                minutes += kStuffMinutes;
                for (const ObjectPattern& op : set.objects)
                    if (op.object == s.object && op.opening.seam >= 0) minutes += op.opening.length_mm / kLadderMmPerS / 60.0;
                break;
            }
        }
    }
    return minutes;
}

KitMaterials kit_materials(const PatternSet& set, const PatternSettings& settings, const std::vector<SewingStep>& steps) {
    KitMaterials m;
    m.fabric_width_mm = settings.fabric_width_mm;
    m.fabric = fabric_needs(set, settings.fabric_width_mm);
    m.felt = felt_needs(set);
    m.sewn_length_mm = sewn_length(set);
    m.thread_m = m.sewn_length_mm * kThreadFactor / 1000.0;
    for (const ObjectPattern& op : set.objects)
        if (is_closed_sewn(op.cut)) m.volume_mm3 += std::abs(world_volume(op));
    m.stuffing_g = m.volume_mm3 / 1000.0 * kFibreFillGPerCm3;
    m.machine_minutes = sewing_minutes(steps, set, true);
    m.hand_minutes = sewing_minutes(steps, set, false);
    return m;
}

nlohmann::json kit_materials_json(const KitMaterials& m) {
    nlohmann::json fabric = nlohmann::json::array();
    for (const FabricNeed& f : m.fabric)
        fabric.push_back({{"color", to_string(f.color)},
                          {"pieces", f.pieces},
                          {"cut_area_mm2", f.cut_area_mm2},
                          {"sewn_area_mm2", f.sewn_area_mm2},
                          {"roll_length_mm", f.roll_length_mm},
                          {"roll_layout", f.nested ? "nested" : "bounding boxes"}});
    nlohmann::json felt = nlohmann::json::array();
    for (const FeltNeed& f : m.felt)
        felt.push_back({{"color", to_string(f.color)},
                        {"material", f.use == KitUse::AppliqueFabric ? "fabric" : "felt"},
                        {"pieces", f.pieces},
                        {"cut_area_mm2", f.cut_area_mm2},
                        {"strip_mm", {f.strip_width_mm, f.strip_length_mm}}});
    char model[512];
    std::snprintf(model, sizeof model,
                  "%.1f min to cut each piece; per dart or seam %.0f min to pin plus its length at %.0f mm/s by machine "
                  "or %.0f mm/s by hand; %.0f min to attach a part; %.0f min to turn and stuff each part plus its "
                  "opening ladder-stitched at %.1f mm/s",
                  kCutMinutes, kPinMinutes, kMachineMmPerS, kHandMmPerS, kAttachMinutes, kStuffMinutes, kLadderMmPerS);
    return {{"fabric", fabric},
            {"appliques", felt},
            {"fabric_width_mm", m.fabric_width_mm},
            {"thread", {{"sewn_length_mm", m.sewn_length_mm}, {"factor", kThreadFactor}, {"length_m", m.thread_m}}},
            {"stuffing",
             {{"volume_mm3", m.volume_mm3},
              {"density_g_per_cm3", kFibreFillGPerCm3},
              {"grams", m.stuffing_g},
              {"fill", "polyester fibre fill, stuffed firmly"}}},
            {"time", {{"machine_minutes", m.machine_minutes}, {"hand_minutes", m.hand_minutes}, {"model", model}}}};
}

}  // namespace easytoy
