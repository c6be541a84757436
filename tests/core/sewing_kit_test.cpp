// tests/core/sewing_kit_test.cpp — issue 24, from pattern to a sewing kit: the opening left for
// turning and stuffing (pattern/opening_place.h, the `opening` op) and the materials
// (doc/materials.h).
//
// The ball: a sphere of radius 30 cut along its outline seen from the front (seam "A", a loop
// at z = 0 of length 2π·30 ≈ 188.5 mm on the model), into a front and a back hemisphere. Flat, a
// hemisphere's rim is longer (its pieces strain): the opening is measured as sewn, on the pieces,
// where the seam's length is the report's flat length of its pairs. The default opening is then
// min(60, 25 % of the seam), and as the seam
// lies in the plane z = 0 (neither front nor back), the least visible stretch is at its bottom:
// centred at y ≈ −30, x ≈ 0. Both hemispheres have it on their sewing line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <unistd.h>

#include "core/doc/command_registry.h"
#include "core/doc/materials.h"
#include "core/doc/document.h"
#include "core/doc/kit_pdf.h"
#include "core/doc/pattern_build.h"
#include "core/doc/pattern_cache.h"
#include "core/doc/project_file.h"
#include "core/doc/recipe.h"
#include "core/pattern/opening_drag.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_sheet.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;

namespace {

std::vector<std::string> step(Document& doc, const json& s) {
    if (s.at("op") == "view") {
        run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {s}}}, {});
        return {};
    }
    std::vector<std::string> warnings;
    StepContext ctx;
    ctx.warnings = &warnings;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
    return warnings;
}

void ball(Document& doc, double diameter = 60) {
    step(doc, {{"op", "view"}, {"preset", "front"}});
    step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {diameter, diameter, diameter}}, {"edge_mm", 2.5}});
    step(doc, {{"op", "seam"}, {"outline", "ball"}});
}

double polyline_length(const std::vector<Vec2>& line) {
    double l = 0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) l += norm(line[i + 1] - line[i]);
    return l;
}

double distance_to(const std::vector<Vec2>& line, Vec2 q) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], d = line[i + 1] - a;
        const double t = std::clamp(dot(q - a, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
        best = std::min(best, norm(q - (a + t * d)));
    }
    return best;
}

std::string refusal(Document& doc, const json& s) {
    try {
        step(doc, s);
    } catch (const InvalidInput& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST(Opening, DefaultIsAQuarterOfTheSeamAtTheBallsBottomOnBothPieces) {
    Document doc;
    ball(doc);
    const auto set = cached_patterns(doc);
    ASSERT_EQ(set->objects.size(), 1u);
    const ObjectPattern& op = set->objects[0];
    ASSERT_EQ(op.pieces.size(), 2u);
    const PlacedOpening& o = op.opening;
    ASSERT_EQ(o.seam, 0);
    EXPECT_TRUE(o.is_default);
    // The seam's sewn length: its one pair's flat lengths (the two hemispheres' rims).
    const json r = pattern_set_report(*set, doc.pattern_settings());
    ASSERT_EQ(r.at("pairs").size(), 1u);
    const double flat = 0.5 * (r["pairs"][0]["lengths_mm"][0].get<double>() + r["pairs"][0]["lengths_mm"][1].get<double>());
    EXPECT_GT(r["pairs"][0]["length_3d_mm"].get<double>(), 185.0);
    EXPECT_LT(r["pairs"][0]["length_3d_mm"].get<double>(), 2 * std::numbers::pi * 30 + 0.1);
    EXPECT_NEAR(o.seam_length_mm, flat, 1e-6 * flat);
    EXPECT_NEAR(o.length_mm, std::min(60.0, 0.25 * flat), 1e-9);
    const Vec3 c = op.transform.apply(o.center);
    EXPECT_LT(c.y, -29.0) << "at the bottom";
    EXPECT_NEAR(c.x, 0.0, 3.0);
    EXPECT_TRUE(o.warnings.empty()) << "47 mm on a 60 mm ball";
    // On both hemispheres, as long on the flat pieces as on the model (the seam keeps its length).
    ASSERT_EQ(o.patches.size(), 2u);
    for (const PatternPiece& p : op.pieces) {
        ASSERT_EQ(p.opening.size(), 1u) << p.name;
        EXPECT_NEAR(polyline_length(p.opening[0]), o.length_mm, 0.01 * o.length_mm) << p.name;
        // Along the sewing line (the closed outline).
        std::vector<Vec2> closed = p.outline;
        closed.push_back(p.outline.front());
        for (Vec2 q : p.opening[0]) EXPECT_LT(distance_to(closed, q), 1e-6) << p.name;
        // No notch strictly inside the opening, and still notches elsewhere on the seam.
        int inside = 0;
        for (const Notch& n : p.notches)
            if (distance_to(p.opening[0], n.position) < 0.05 && norm(n.position - p.opening[0].front()) > 0.5 &&
                norm(n.position - p.opening[0].back()) > 0.5)
                ++inside;
        EXPECT_EQ(inside, 0) << p.name;
        EXPECT_GE(p.notches.size(), 2u) << p.name;
    }
    // The report names it.
    ASSERT_EQ(r.at("opening").size(), 1u);
    EXPECT_EQ(r["opening"][0]["object"], "ball");
    EXPECT_EQ(r["opening"][0]["seam"], "A");
    EXPECT_EQ(r["opening"][0]["default"], true);
    EXPECT_EQ(r["opening"][0]["pieces"].size(), 2u);
}

TEST(Opening, DrawnAsAGapWithEndBarsOnTheSheet) {
    Document doc;
    ball(doc);
    const auto set = cached_patterns(doc);
    const std::vector<Sheet> sheets = make_sheets(set->pieces, set->layout);
    int drawn = 0;
    for (const Sheet& s : sheets)
        for (const SheetPiece& p : s.pieces) {
            const PatternPiece& piece = set->pieces[static_cast<std::size_t>(p.piece)];
            ASSERT_EQ(p.sewing_runs.size(), 1u) << p.name;
            // The sewing line less the opening: the perimeter minus the gap.
            double perimeter = 0;
            for (std::size_t i = 0; i < p.sewing.size(); ++i) perimeter += norm(p.sewing[(i + 1) % p.sewing.size()] - p.sewing[i]);
            EXPECT_NEAR(polyline_length(p.sewing_runs[0]), perimeter - polyline_length(piece.opening[0]), 0.01) << p.name;
            // A bar across the line at each end of the gap: it passes through the end.
            ASSERT_EQ(p.opening_marks.size(), 2u) << p.name;
            for (const auto& [a, b] : p.opening_marks) {
                const double to_start = std::min(distance_to({a, b}, p.sewing_runs[0].front()), distance_to({a, b}, p.sewing_runs[0].back()));
                EXPECT_LT(to_start, 1e-6) << p.name;
                EXPECT_GT(norm(b - a), 5.0) << "3 mm in, 4 mm out";
            }
            EXPECT_TRUE(std::any_of(p.texts.begin(), p.texts.end(), [](const SheetText& t) { return t.text == "leave open"; }));
            ++drawn;
        }
    // Both hemispheres have the opening: printed as two pieces, or as one "cut 2" that has it.
    const auto printed = std::count_if(set->pieces.begin(), set->pieces.end(), [](const PatternPiece& p) { return p.duplicate_of < 0; });
    EXPECT_EQ(drawn, int(printed));
    EXPECT_GE(drawn, 1);
}

TEST(Opening, TheOpMovesAndResizesItUndoablySavedAndCached) {
    Document doc;
    ball(doc);
    step(doc, {{"op", "opening"}, {"object", "ball"}, {"seam", "A"}, {"at", 0.5}, {"length_mm", 40}});
    EXPECT_EQ(doc.object("ball").opening, (SeamOpening{"A", 0.5, 40}));
    auto set = cached_patterns(doc);
    EXPECT_FALSE(set->objects[0].opening.is_default);
    EXPECT_DOUBLE_EQ(set->objects[0].opening.length_mm, 40);
    for (const PatternPiece& p : set->objects[0].pieces) {
        ASSERT_EQ(p.opening.size(), 1u);
        EXPECT_NEAR(polyline_length(p.opening[0]), 40, 0.4);
    }
    // Saved in the project and read back.
    const auto path = std::filesystem::temp_directory_path() / ("h24_opening_" + std::to_string(::getpid()) + ".etoy");
    save_project(doc, path);
    Document back;
    load_project(back, path);
    std::filesystem::remove(path);
    EXPECT_EQ(back.object("ball").opening, (SeamOpening{"A", 0.5, 40}));
    // Undo: the default again (and the cache rebuilt for it).
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.object("ball").opening.seam.empty());
    set = cached_patterns(doc);
    EXPECT_TRUE(set->objects[0].opening.is_default);
    ASSERT_TRUE(doc.redo());
    EXPECT_DOUBLE_EQ(cached_patterns(doc)->objects[0].opening.length_mm, 40);
}

TEST(Opening, ShortOnAWideToyWarnsThatTurningIsHard) {
    Document doc;
    ball(doc, 100);  // 100 mm wide
    const auto w20 = step(doc, {{"op", "opening"}, {"object", "ball"}, {"seam", "A"}, {"at", 0.3}, {"length_mm", 20}});
    ASSERT_EQ(w20.size(), 1u);
    EXPECT_NE(w20[0].find("hard"), std::string::npos) << w20[0];
    EXPECT_NE(w20[0].find("30.0 mm"), std::string::npos) << w20[0];
    EXPECT_TRUE(step(doc, {{"op", "opening"}, {"object", "ball"}, {"seam", "A"}, {"at", 0.3}, {"length_mm", 35}}).empty());
    Document small;
    ball(small, 60);  // 60 mm wide: a short opening is fine
    EXPECT_TRUE(step(small, {{"op", "opening"}, {"object", "ball"}, {"seam", "A"}, {"at", 0.3}, {"length_mm", 20}}).empty());
}

TEST(Opening, BadInputIsRefusedNamingTheField) {
    Document doc;
    ball(doc);
    auto op = [](json extra) {
        json s = {{"op", "opening"}, {"object", "ball"}, {"seam", "A"}, {"at", 0.5}, {"length_mm", 40}};
        for (auto& [k, v] : extra.items()) s[k] = v;
        return s;
    };
    auto has = [](const std::string& msg, const std::string& what) {
        return msg.find(what) != std::string::npos ? ::testing::AssertionSuccess() : ::testing::AssertionFailure() << msg;
    };
    EXPECT_TRUE(has(refusal(doc, op({{"object", "nothing"}})), "nothing"));
    EXPECT_TRUE(has(refusal(doc, op({{"seam", "Q"}})), "\"seam\""));
    EXPECT_TRUE(has(refusal(doc, op({{"at", -0.1}})), "\"at\""));
    EXPECT_TRUE(has(refusal(doc, op({{"at", 1.5}})), "\"at\""));
    EXPECT_TRUE(has(refusal(doc, op({{"at", 1e308}})), "\"at\""));
    EXPECT_TRUE(has(refusal(doc, op({{"at", std::nan("")}})), "\"at\""));
    EXPECT_TRUE(has(refusal(doc, op({{"at", "middle"}})), "\"at\""));
    EXPECT_TRUE(has(refusal(doc, op({{"length_mm", 0}})), "\"length_mm\""));
    EXPECT_TRUE(has(refusal(doc, op({{"length_mm", -5}})), "\"length_mm\""));
    EXPECT_TRUE(has(refusal(doc, op({{"length_mm", 1e308}})), "\"length_mm\""));
    EXPECT_TRUE(has(refusal(doc, op({{"length_mm", std::nan("")}})), "\"length_mm\""));
    EXPECT_TRUE(has(refusal(doc, op({{"length_mm", 300}})), "longer than the seam"));
    EXPECT_TRUE(has(refusal(doc, op({{"colour", 1}})), "colour"));
    EXPECT_TRUE(doc.object("ball").opening.seam.empty()) << "nothing changed";
    EXPECT_EQ(doc.history().undo_count(), 2u) << "the primitive and the seam";
}

// seam_edit and a saved opening (issue 24's rest, item 2). The ball's outline loop A splits it
// into front and back; an open seam B down the middle of the front, its ends snapped onto A, splits
// the front in two. An opening saved on B: removing A leaves B a slit inside one piece (a dart's
// kind: it joins no two pieces), which cannot hold an opening, so it is dropped with a warning and
// the default rule takes over. Removing B itself drops it too. Undo brings both back.
TEST(Opening, SeamEditDropsAnOpeningItLeavesStale) {
    Document doc;
    ball(doc);
    step(doc, {{"op", "seam"}, {"id", "B"}, {"points", {{0, 29.8}, {0, 15}, {0, 0}, {0, -15}, {0, -29.8}}}});
    ASSERT_EQ(doc.object("ball").seams.size(), 2u);
    step(doc, {{"op", "opening"}, {"object", "ball"}, {"seam", "B"}, {"at", 0.5}, {"length_mm", 30}});
    ASSERT_EQ(doc.object("ball").opening.seam, "B");
    const auto removed_a = step(doc, {{"op", "seam_edit"}, {"object", "ball"}, {"seam", "A"}, {"remove", true}});
    EXPECT_TRUE(doc.object("ball").opening.seam.empty());
    ASSERT_EQ(removed_a.size(), 1u);
    EXPECT_NE(removed_a[0].find("seam B of ball no longer fits"), std::string::npos) << removed_a[0];
    EXPECT_NE(removed_a[0].find("default rule"), std::string::npos) << removed_a[0];
    EXPECT_NO_THROW(build_patterns(doc));  // the default: no seam joins two pieces, no opening
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.object("ball").opening.seam, "B");
    const auto removed_b = step(doc, {{"op", "seam_edit"}, {"object", "ball"}, {"seam", "B"}, {"remove", true}});
    EXPECT_TRUE(doc.object("ball").opening.seam.empty());
    ASSERT_EQ(removed_b.size(), 1u);
    EXPECT_NE(removed_b[0].find("went with the seam"), std::string::npos) << removed_b[0];
    const PatternSet set = build_patterns(doc);
    EXPECT_TRUE(set.objects.at(0).opening.is_default);
    EXPECT_EQ(set.objects[0].opening.seam_id, "A");
    // An opening the edit leaves fitting stays: back to A and B, the opening on A, remove B.
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.undo());  // the opening on B
    step(doc, {{"op", "opening"}, {"object", "ball"}, {"seam", "A"}, {"at", 0.5}, {"length_mm", 40}});
    EXPECT_TRUE(step(doc, {{"op", "seam_edit"}, {"object", "ball"}, {"seam", "B"}, {"remove", true}}).empty());
    EXPECT_EQ(doc.object("ball").opening, (SeamOpening{"A", 0.5, 40}));
}

// Dragging the opening (pattern/opening_drag.h): a point on a piece's border is the fraction of
// the seam's length at its nearest seam vertex. The ball's seam A is the circle z = 0 of radius
// 30; going round it from its first vertex, the fraction at a vertex is nearly its angle from the
// first over 2π (the sewn length is the flat one, stretched nearly evenly round the rim), checked
// at the vertices a quarter, half and three quarters of the way along the chain, on both pieces,
// each asked from 1 mm off the vertex.
TEST(Opening, APointOnAPieceIsTheFractionOfItsSeamForTheDrag) {
    Document doc;
    ball(doc);
    const PatternSet set = build_patterns(doc);
    const ObjectPattern& op = set.objects.at(0);
    const auto& chain = op.cut.seam_vertices.at(0);
    ASSERT_GT(chain.size(), 40u);
    auto angle = [&](std::uint32_t v) {
        const Vec3 p = op.cut.mesh.position(VertexId(v));
        return std::atan2(p.y, p.x);
    };
    // The chain's direction round the circle.
    const double a0 = angle(chain[0]);
    double turn = angle(chain[1]) - a0;
    turn = std::remainder(turn, 2 * std::numbers::pi);
    const double sign = turn > 0 ? 1 : -1;
    for (int patch = 0; patch < 2; ++patch) {
        const Patch& p = op.cut.patches[std::size_t(patch)];
        for (std::size_t k : {chain.size() / 4, chain.size() / 2, 3 * chain.size() / 4}) {
            std::uint32_t pv = 0xffffffffu;
            for (std::uint32_t v : p.boundary_loops.at(0))
                if (p.source_vertex[v] == chain[k]) pv = v;
            ASSERT_NE(pv, 0xffffffffu);
            const Vec2 q = op.pieces[std::size_t(patch)].from_flat(op.flats[std::size_t(patch)].uv[pv]) + Vec2{0.6, 0.8};
            double expected = sign * (angle(chain[k]) - a0) / (2 * std::numbers::pi);
            expected -= std::floor(expected);
            EXPECT_NEAR(seam_fraction_at(op.cut, op.flats, op.pieces, 0, true, patch, q), expected, 0.02) << k;
        }
    }
    EXPECT_EQ(seam_fraction_at(op.cut, op.flats, op.pieces, 5, true, 0, {0, 0}), -1);
    EXPECT_EQ(seam_fraction_at(op.cut, op.flats, op.pieces, 0, true, 7, {0, 0}), -1);
}

// Materials (doc/materials.h) on a ball of radius 30: its volume is 4/3·π·30³ = 113,097 mm³ (the
// mesh, inscribed, a little less), its two pieces are nearly round and convex, so each one's
// cutting line (a round-joined offset by the 6 mm allowance) encloses A + P·w + π·w², and the sewn
// length is the one seam's, the mean of its two flat sides in the report.
TEST(Materials, StuffingIsVolumeTimesDensityThreadIsSeamTimesFactor) {
    Document doc;
    step(doc, {{"op", "view"}, {"preset", "front"}});
    step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {60, 60, 60}}, {"edge_mm", 1.5}});
    step(doc, {{"op", "seam"}, {"outline", "ball"}});
    const auto set = cached_patterns(doc);
    const json r = pattern_set_report(*set, doc.pattern_settings());
    const json& m = r.at("materials");
    const double volume = 4.0 / 3.0 * std::numbers::pi * 30 * 30 * 30;
    EXPECT_NEAR(m["stuffing"]["grams"].get<double>(), volume / 1000 * kFibreFillGPerCm3, 0.01 * volume / 1000 * kFibreFillGPerCm3);
    EXPECT_DOUBLE_EQ(m["stuffing"]["density_g_per_cm3"].get<double>(), kFibreFillGPerCm3);
    const double seam = 0.5 * (r["pairs"][0]["lengths_mm"][0].get<double>() + r["pairs"][0]["lengths_mm"][1].get<double>());
    EXPECT_NEAR(m["thread"]["sewn_length_mm"].get<double>(), seam, 1e-6 * seam);
    EXPECT_NEAR(m["thread"]["length_m"].get<double>(), seam * kThreadFactor / 1000, 1e-9);
    // One colour (the default white), both hemispheres.
    ASSERT_EQ(m["fabric"].size(), 1u);
    const json& f = m["fabric"][0];
    EXPECT_EQ(f["pieces"], 2);
    double sewn = 0, cut = 0;
    const double w = doc.pattern_settings().seam_allowance_mm;
    for (const json& p : r["pieces"]) {
        sewn += p["area_mm2"].get<double>();
        cut += p["area_mm2"].get<double>() + p["perimeter_mm"].get<double>() * w + std::numbers::pi * w * w;
    }
    EXPECT_NEAR(f["sewn_area_mm2"].get<double>(), sewn, 1e-6 * sewn);
    EXPECT_NEAR(f["cut_area_mm2"].get<double>(), cut, 0.01 * cut) << "round-joined offset of a convex piece";
    // Off a 1500 mm roll: both pieces side by side, so at least one piece's height, under two.
    EXPECT_GT(f["roll_length_mm"].get<double>(), 60.0);
    EXPECT_LT(f["roll_length_mm"].get<double>(), 2 * std::sqrt(cut));
    // Sewing by hand takes longer than by machine; the model is stated.
    EXPECT_GT(m["time"]["hand_minutes"].get<double>(), m["time"]["machine_minutes"].get<double>());
    EXPECT_GT(m["time"]["machine_minutes"].get<double>(), 0.0);
    EXPECT_FALSE(m["time"]["model"].get<std::string>().empty());
}

// The kit PDF (doc/kit_pdf.h): the instruction pages, then exactly the pattern PDF's pages. Pages
// are counted in the PDF's own page tree ("/Type /Page" objects, not "/Pages").
static int pdf_pages(const std::string& pdf) {
    int n = 0;
    for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1))
        if (pdf.compare(at, 12, "/Type /Pages") != 0) ++n;
    return n;
}

TEST(KitPdf, InstructionsThenThePatternPages) {
    Document doc;
    ball(doc);
    const auto set = cached_patterns(doc);
    const std::string kit = kit_pdf(*set, doc.pattern_settings());
    ASSERT_EQ(kit.compare(0, 5, "%PDF-"), 0);
    PdfOptions o;
    o.paper = doc.pattern_settings().paper;
    const std::string pattern = pattern_pdf(set->pieces, set->layout, o);
    const int instructions = kit_instruction_pages(*set, doc.pattern_settings());
    EXPECT_GE(instructions, 1);
    EXPECT_EQ(pdf_pages(kit), instructions + pdf_pages(pattern));
    EXPECT_EQ(kit, kit_pdf(*set, doc.pattern_settings())) << "the same design gives the same bytes";
    // The recipe's export: "kit" only for a PDF.
    const auto dir = std::filesystem::temp_directory_path() / ("h24_kit_" + std::to_string(::getpid()));
    RecipeOptions ro;
    ro.out_dir = dir;
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {{{"op", "export"}, {"path", "ball_kit.pdf"}, {"kit", true}}}}}, ro);
    EXPECT_TRUE(std::filesystem::exists(dir / "ball_kit.pdf"));
    try {
        run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {{{"op", "export"}, {"path", "ball.svg"}, {"kit", true}}}}}, ro);
        ADD_FAILURE() << "a kit SVG was accepted";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("\"kit\""), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}
