// src/core/doc/materials.h — what to buy and how long it takes (issue 24, "materials and time"),
// from the built patterns, with every model stated here and in the report.
//
// Contract: kit_materials(set, settings) returns
//   - fabric per colour (the pieces' fabric colours): every piece to cut counted (a "cut 2"
//     piece twice), its area inside the cutting line (the allowance included) and inside the
//     sewing line, mm², and the length to buy off a roll of settings.fabric_width_mm: the
//     pieces of that colour nested alone on the roll by their outlines (pattern/nest_roll.h:
//     libnest2d, by their convex hulls, 5 mm apart, turned 0 or 180 degrees so the grain runs
//     along the roll). Should the nester fail, the bounding-box layout (pattern/layout.h) gives
//     the length instead, and FabricNeed::nested says so;
//   - thread: the sewn length (every stretch of every seam and dart, the mean of its two sides,
//     once) × kThreadFactor;
//   - appliqué felt (and fabric) per colour and kind (doc/applique_build.h): the appliqué pieces'
//     count and area inside their cutting lines, and the strip of kFeltWidthMm (a craft-felt
//     sheet's width) they need laid out alone (pattern/layout.h as for the fabric, 3 mm apart);
//   - stuffing: the volume of every closed sewn object (its cut mesh in the world, divergence
//     theorem) × kFibreFillGPerCm3, grams;
//   - the sewing time, for machine and for hand, by the model of sewing_minutes().
// Cost: one nesting (0.1-0.5 s) and one layout per colour and one sewing_pairs pass per object; no building.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

#include "core/doc/pattern_build.h"
#include "core/doc/sewing_order.h"

namespace easytoy {

//! Needle and bobbin thread of a lockstitch use about 2.5 times the seam's length; with the ends
//! tied off, the tacking and the hand-sewn closing, 3.
constexpr double kThreadFactor = 3.0;
//! Polyester fibre fill stuffed firmly, as a plush toy is: 0.03 g/cm³ (30 kg/m³).
constexpr double kFibreFillGPerCm3 = 0.03;

//! The time model (minutes), after Pillow's estimate from seam length: cutting kCutMinutes per
//! piece to cut; every dart and seam step kPinMinutes (pinning, lining up the notches) plus its
//! length at kMachineMmPerS by machine or kHandMmPerS by hand (back stitch); every attach step
//! kAttachMinutes; every close step kStuffMinutes (turning and stuffing) plus the opening
//! ladder-stitched by hand at kLadderMmPerS (by machine too).
constexpr double kCutMinutes = 1.5, kPinMinutes = 2, kMachineMmPerS = 5, kHandMmPerS = 1, kAttachMinutes = 10,
                 kStuffMinutes = 10, kLadderMmPerS = 0.5;

struct FabricNeed {
    Color color;
    int pieces = 0;            //!< pieces to cut in it
    double cut_area_mm2 = 0;   //!< inside the cutting lines
    double sewn_area_mm2 = 0;  //!< inside the sewing lines
    double roll_length_mm = 0; //!< off a roll of fabric_width_mm
    bool nested = true;        //!< by the nester (false: by bounding boxes, the nester failed)
};

//! Craft felt is sold in sheets about 200 × 300 mm: the appliqués are laid out across 200 mm.
constexpr double kFeltWidthMm = 200;

struct FeltNeed {
    Color color;
    KitUse use = KitUse::AppliqueFelt;  //!< felt, or a woven fabric with its 3 mm turned under
    int pieces = 0;
    double cut_area_mm2 = 0;    //!< inside the cutting lines
    double strip_length_mm = 0; //!< of a strip kFeltWidthMm wide (or narrower: the pieces' width)
    double strip_width_mm = 0;
};

struct KitMaterials {
    std::vector<FabricNeed> fabric;  //!< by colour, largest area first
    std::vector<FeltNeed> felt;      //!< appliqués by colour and kind, largest area first
    double fabric_width_mm = 0;
    double sewn_length_mm = 0;
    double thread_m = 0;
    double volume_mm3 = 0;           //!< of the closed sewn objects
    double stuffing_g = 0;
    double machine_minutes = 0, hand_minutes = 0;
};

//! The minutes cutting set.pieces and sewing `steps` take, by machine (`machine`) or by hand, by
//! the model above (a close step's opening is its object's, PlacedOpening::length_mm).
double sewing_minutes(const std::vector<SewingStep>& steps, const PatternSet& set, bool machine);

KitMaterials kit_materials(const PatternSet& set, const PatternSettings& settings, const std::vector<SewingStep>& steps);

//! For the pattern report: {"fabric": [{"color" "#rrggbb", "pieces", "cut_area_mm2",
//! "sewn_area_mm2", "roll_length_mm", "roll_layout": "nested" or "bounding boxes"}], "appliques": [{"color", "material" ("felt" or
//! "fabric"), "pieces", "cut_area_mm2", "strip_mm": [width, length]}], "fabric_width_mm", "thread": {"sewn_length_mm",
//! "factor", "length_m"}, "stuffing": {"volume_mm3", "density_g_per_cm3", "grams", "fill"},
//! "time": {"machine_minutes", "hand_minutes", "model"}}.
nlohmann::json kit_materials_json(const KitMaterials& m);

}  // namespace easytoy
