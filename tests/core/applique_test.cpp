// tests/core/applique_test.cpp — issue 24, deliverable 3: appliqué pieces and embroidery lines
// from the paint (doc/applique_build.h, the paint_layer op's "applique" and "embroidery").
//
// The area test: a cylinder of radius R = 30 along y, cut by suggest_seams into its side (one
// piece, its side seam down the front at x ≈ 0 seen from the front) and two caps. Its side is
// developable, so the piece it is flattened into barely strains. A disk of radius r = 10 is
// filled from the front view on it, centred at x = c = −14 (clear of the side seam): on the
// surface z = sqrt(R² − x²), the region {(x − c)² + y² ≤ r²} has the area
//     A = ∫∫ R / sqrt(R² − x²) dx dy = ∫_{−π/2}^{π/2} 2 r² cos²θ · R / sqrt(R² − (c + r sin θ)²) dθ
// (x = c + r sin θ), which the test integrates itself (Simpson). The drawn disk is a 128-gon,
// whose area is sin(2π/128)/(2π/128) ≈ 0.9996 of the circle's: far inside the 1 % asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <unistd.h>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/document.h"
#include "core/doc/materials.h"
#include "core/doc/pattern_build.h"
#include "core/doc/project_file.h"
#include "core/doc/recipe.h"
#include "core/pattern/label_fit.h"
#include "core/pattern/layout.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_sheet.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;

namespace {

constexpr double kR = 30, kDisk = 10, kCentre = -14;
// An embroidered smile below the disk, clear of the side seam.
const json kSmile = {{-22, -20}, {-18, -23}, {-14, -24}, {-10, -23}, {-6, -20}};

json recipe(const json& steps) { return {{"easytoy_recipe", 1}, {"steps", steps}}; }

json disk(double cx, double cy, double r, int n = 128) {
    json pts = json::array();
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        pts.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
    }
    return pts;
}

// The cylinder with suggested seams and the disk filled on its front, centred at x = cx.
void cylinder(Document& doc, double cx = kCentre) {
    run_recipe(doc,
               recipe({{{"op", "view"}, {"preset", "front"}},
                       {{"op", "primitive"}, {"id", "can"}, {"shape", "cylinder"}, {"size", {2 * kR, 80, 2 * kR}}, {"edge_mm", 1.5}},
                       {{"op", "suggest_seams"}, {"object", "can"}, {"darts", false}},
                       {{"op", "fill"}, {"object", "can"}, {"id", "patch"}, {"region", disk(cx, 0, kDisk)}, {"color", "#2050c0"}},
                       {{"op", "paint_curve"}, {"object", "can"}, {"id", "smile"},
                        {"points", kSmile}, {"color", "#202020"}, {"width", 1.0}}}),
               {});
}

// The 3D area of the disk's region on the cylinder (see the header comment).
double cylinder_disk_area(double R, double r, double cx) {
    const int n = 2000;  // even
    auto f = [&](double th) {
        const double c = std::cos(th), x = cx + r * std::sin(th);
        return 2 * r * r * c * c * R / std::sqrt(R * R - x * x);
    };
    const double a = -std::numbers::pi / 2, h = std::numbers::pi / n;
    double sum = f(a) + f(-a);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(a + i * h);
    return sum * h / 3;
}

double shoelace(const std::vector<Vec2>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
    return 0.5 * a;
}

// Even-odd point in polygon (the test's own, not the program's).
bool inside(const std::vector<Vec2>& poly, Vec2 q) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        if ((poly[i].y > q.y) != (poly[j].y > q.y) &&
            q.x < poly[j].x + (q.y - poly[j].y) * (poly[i].x - poly[j].x) / (poly[i].y - poly[j].y))
            in = !in;
    return in;
}

std::string recipe_error(Document& doc, const json& steps) {
    try {
        run_recipe(doc, recipe(steps), {});
    } catch (const InvalidInput& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST(Applique, FlatAreaWithinOnePercentOfThePaintedAreaOnTheCylinder) {
    Document doc;
    cylinder(doc);
    run_recipe(doc, recipe({{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", true}}}), {});
    EXPECT_EQ(doc.object("can").paint.at(0).kit, KitUse::AppliqueFelt);
    const PatternSet set = build_patterns(doc);
    ASSERT_EQ(set.kit.appliques.size(), 1u);
    const KitApplique& a = set.kit.appliques[0];
    const double expected = cylinder_disk_area(kR, kDisk, kCentre);
    // Independent sanity: the region is larger than the flat disk (by 17 %), by less than 25 %.
    EXPECT_GT(expected, std::numbers::pi * kDisk * kDisk);
    EXPECT_LT(expected, 1.25 * std::numbers::pi * kDisk * kDisk);
    EXPECT_NEAR(shoelace(a.piece.outline), expected, 0.01 * expected);
    EXPECT_NEAR(a.flat_area_mm2, expected, 0.01 * expected);
    // Felt: no allowance, the cutting line is the outline; printed in the layer's colour.
    EXPECT_EQ(a.piece.allowance, a.piece.outline);
    EXPECT_EQ(to_string(a.piece.color), "#2050c0");
    EXPECT_TRUE(a.piece.applique);
    // The host is the side piece the disk lies on, which barely strains.
    ASSERT_GE(a.host, 0);
    const auto [oi, patch] = set.piece_source[std::size_t(a.host)];
    EXPECT_LT(set.objects[std::size_t(oi)].flats[std::size_t(patch)].mean_edge_strain, 0.01);
    EXPECT_TRUE(set.kit.warnings.empty()) << set.kit.warnings.front();
}

TEST(Applique, PlacementOutlineLiesInsideTheHostPieceAndIsPrinted) {
    Document doc;
    cylinder(doc);
    run_recipe(doc, recipe({{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", "fabric"}},
                            {{"op", "paint_layer"}, {"object", "can"}, {"layer", "smile"}, {"embroidery", true}}}),
               {});
    const PatternSet set = build_patterns(doc);
    ASSERT_EQ(set.kit.appliques.size(), 1u);
    const KitApplique& a = set.kit.appliques[0];
    const PatternPiece& host = set.pieces.at(std::size_t(a.host));
    const auto placed = std::find_if(host.guides.begin(), host.guides.end(),
                                     [](const PieceGuide& g) { return g.kind == PieceGuide::Kind::Placement; });
    ASSERT_NE(placed, host.guides.end());
    EXPECT_EQ(placed->label, "patch");
    for (Vec2 q : placed->points) EXPECT_TRUE(inside(host.outline, q)) << q.x << ", " << q.y;
    // Fabric: 3 mm turned under, so the cutting line is 3 mm out: its area grows by about
    // perimeter · 3 + π · 3² (a convex loop's offset).
    double perimeter = 0;
    for (std::size_t i = 0; i < a.piece.outline.size(); ++i)
        perimeter += norm(a.piece.outline[(i + 1) % a.piece.outline.size()] - a.piece.outline[i]);
    const double grown = shoelace(a.piece.allowance) - shoelace(a.piece.outline);
    EXPECT_NEAR(grown, perimeter * 3 + std::numbers::pi * 9, 0.02 * grown);
    // The embroidery line: a stitch guide on the piece below, as long as its path, in its colour.
    ASSERT_EQ(set.kit.embroidery.size(), 1u);
    const KitEmbroidery& e = set.kit.embroidery[0];
    EXPECT_EQ(e.layer, "smile");
    // The curve through the smile's points, on the cylinder z = sqrt(R² − x²): about as long as
    // the polyline through them there (a smooth curve through them is a little longer).
    double polyline = 0;
    for (std::size_t i = 0; i + 1 < kSmile.size(); ++i) {
        auto on = [](const json& p) {
            const double x = p[0].get<double>();
            return Vec3{x, p[1].get<double>(), std::sqrt(kR * kR - x * x)};
        };
        polyline += norm(on(kSmile[i + 1]) - on(kSmile[i]));
    }
    EXPECT_GT(e.length_mm, 0.99 * polyline);
    EXPECT_LT(e.length_mm, 1.06 * polyline);
    ASSERT_EQ(e.hosts.size(), 1u);
    const auto stitch = std::find_if(set.pieces[std::size_t(e.hosts[0])].guides.begin(), set.pieces[std::size_t(e.hosts[0])].guides.end(),
                                     [](const PieceGuide& g) { return g.kind == PieceGuide::Kind::Stitch; });
    ASSERT_NE(stitch, set.pieces[std::size_t(e.hosts[0])].guides.end());
    EXPECT_EQ(to_string(stitch->color), "#202020");
    // Printed: the appliqué is a piece of its own after the toy's, and both guides are on the
    // host's sheet piece.
    const std::vector<PatternPiece> printed = printed_pieces(set);
    ASSERT_EQ(printed.size(), set.pieces.size() + 1);
    const std::vector<Sheet> sheets = make_sheets(printed, printed_layout(set, printed));
    bool applique_printed = false;
    std::size_t guides = 0;
    for (const Sheet& s : sheets)
        for (const SheetPiece& p : s.pieces) {
            if (p.piece == int(set.pieces.size())) {
                applique_printed = true;
                EXPECT_TRUE(p.grain.empty());
            }
            guides += p.guides.size();
        }
    EXPECT_TRUE(applique_printed);
    EXPECT_EQ(guides, 2u);
    // The report and the materials.
    const json report = pattern_set_report(set, doc.pattern_settings());
    ASSERT_EQ(report.at("appliques").size(), 1u);
    EXPECT_EQ(report["appliques"][0]["material"], "fabric");
    EXPECT_EQ(report["appliques"][0]["piece"], host.name);
    EXPECT_EQ(report.at("embroidery").size(), 1u);
    const json& felt = report.at("materials").at("appliques");
    ASSERT_EQ(felt.size(), 1u);
    EXPECT_EQ(felt[0]["color"], "#2050c0");
    EXPECT_NEAR(felt[0]["cut_area_mm2"].get<double>(), shoelace(a.piece.allowance), 1e-6);
}

// Centred at x = 3, the disk crosses the side seam (at x ≈ 0): flat, its points beyond the seam
// land on the piece's other edge, 188 mm away. The appliqué keeps the larger part, cut off along
// the seam, says so, and stays inside the piece; it is smaller than the whole disk's region and
// larger than half of it.
TEST(Applique, AcrossASeamInsideItsPieceItIsCutOffThereWithAWarning) {
    Document doc;
    cylinder(doc, 3);
    run_recipe(doc, recipe({{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", true}}}), {});
    const PatternSet set = build_patterns(doc);
    ASSERT_EQ(set.kit.appliques.size(), 1u);
    const KitApplique& a = set.kit.appliques[0];
    ASSERT_EQ(set.kit.warnings.size(), 1u);
    EXPECT_NE(set.kit.warnings[0].find("crosses a seam of can 1: it is cut off there"), std::string::npos) << set.kit.warnings[0];
    const double whole = cylinder_disk_area(kR, kDisk, 3);
    EXPECT_LT(a.flat_area_mm2, whole);
    EXPECT_GT(a.flat_area_mm2, 0.5 * whole);
    const auto [lo, hi] = bounds(a.piece.outline);
    EXPECT_LT(hi.x - lo.x, 2 * kDisk + 1);  // not stretched across the piece
    const PatternPiece& host = set.pieces.at(std::size_t(a.host));
    for (Vec2 q : a.piece.outline) {
        double edge = 1e300;
        for (std::size_t i = 0; i < host.outline.size(); ++i) {
            const Vec2 p0 = host.outline[i], d = host.outline[(i + 1) % host.outline.size()] - p0;
            const double t = std::clamp(dot(q - p0, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
            edge = std::min(edge, norm(q - (p0 + t * d)));
        }
        EXPECT_TRUE(inside(host.outline, q) || edge < 0.05) << q.x << ", " << q.y;
    }
}

// Four small felt appliqués (disks of 3 mm radius, 6 mm across) with long layer names: each
// name, written under its piece on one line, is several times wider than the piece (the teddy's
// "ear_left inner, cut 1 in felt" is about 30 mm under a 20 mm disk). On the printed roll and on
// the nested PDF pages, no name runs over another piece's cutting line or another name.
TEST(Applique, NamesUnderSmallAppliquesKeepClearOfEveryOtherPiece) {
    Document doc;
    cylinder(doc);
    const char* names[] = {"left_eye_button", "right_eye_button", "left_cheek_patch", "right_cheek_patch"};
    const double xs[] = {-20, -8, 4, 16};
    for (int i = 0; i < 4; ++i)
        run_recipe(doc, recipe({{{"op", "fill"}, {"object", "can"}, {"id", names[i]}, {"region", disk(xs[i], 20, 3, 64)}, {"color", "#202020"}},
                                {{"op", "paint_layer"}, {"object", "can"}, {"layer", names[i]}, {"applique", "felt"}}}),
                   {});
    const PatternSet set = build_patterns(doc);
    ASSERT_EQ(set.kit.appliques.size(), 4u);
    const std::vector<PatternPiece> printed = printed_pieces(set);
    auto box_of = [](const SheetText& t) { return text_box(t.at, t.angle, t.size_mm, t.text.size()); };
    auto clear = [&](const std::vector<Sheet>& sheets, const std::string& where) {
        int labels = 0;
        for (const Sheet& s : sheets)
            for (const SheetPiece& a : s.pieces) {
                if (a.piece < int(set.pieces.size())) continue;  // the toy's own pieces write inside
                ASSERT_EQ(a.texts.size(), 1u);
                const LabelBox label = box_of(a.texts[0]);
                ++labels;
                for (const SheetPiece& b : s.pieces) {
                    if (&b == &a) continue;
                    // No corner or middle of the name's box inside b's cutting line, and no
                    // point of b's cutting line inside the box.
                    const Vec2 mid = 0.5 * (label.lo + label.hi);
                    for (Vec2 q : {label.lo, label.hi, Vec2{label.lo.x, label.hi.y}, Vec2{label.hi.x, label.lo.y}, mid}) {
                        EXPECT_FALSE(inside(b.cutting, q)) << where << ": " << a.texts[0].text << " over " << b.name;
                    }
                    for (Vec2 q : b.cutting) {
                        EXPECT_FALSE(q.x > label.lo.x && q.x < label.hi.x && q.y > label.lo.y && q.y < label.hi.y)
                            << where << ": " << a.texts[0].text << " over " << b.name;
                    }
                    if (b.piece >= int(set.pieces.size()) && b.texts.size() == 1) {
                        EXPECT_FALSE(overlap(label, box_of(b.texts[0]))) << where << ": " << a.texts[0].text << " and " << b.texts[0].text;
                    }
                }
            }
        EXPECT_EQ(labels, 4) << where;
    };
    const Layout roll = printed_layout(set, printed);
    clear(make_sheets(printed, roll), "the roll");
    PdfOptions pdf;
    pdf.test_square = false;
    clear(pdf_sheets(printed, roll, pdf).sheets, "the PDF");
}

TEST(Applique, FlagIsUndoableSavedAndNotPrintedAsPaint) {
    Document doc;
    cylinder(doc);
    run_recipe(doc, recipe({{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", true}}}), {});
    const auto path = std::filesystem::temp_directory_path() / ("applique_" + std::to_string(getpid()) + ".etoy");
    save_project(doc, path);
    Document back;
    load_project(back, path);
    std::filesystem::remove(path);
    EXPECT_EQ(back.object("can").paint.at(0).kit, KitUse::AppliqueFelt);
    EXPECT_EQ(back.object("can").paint.at(1).kit, KitUse::Print);
    doc.undo();
    EXPECT_EQ(doc.object("can").paint.at(0).kit, KitUse::Print);
    EXPECT_TRUE(build_patterns(doc).kit.appliques.empty());
    doc.redo();
    EXPECT_EQ(doc.object("can").paint.at(0).kit, KitUse::AppliqueFelt);
    // Turned off again: printed, no appliqué.
    run_recipe(doc, recipe({{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", false}}}), {});
    EXPECT_EQ(doc.object("can").paint.at(0).kit, KitUse::Print);
}

TEST(Applique, BadInputNamesTheStepAndTheField) {
    Document doc;
    cylinder(doc);
    const std::string unknown =
        recipe_error(doc, {{{"op", "paint_layer"}, {"object", "can"}, {"layer", "nose"}, {"applique", true}}});
    EXPECT_NE(unknown.find("step 1 (paint_layer)"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("no paint layer named \"nose\""), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("patch, smile"), std::string::npos) << unknown;
    const std::string curve =
        recipe_error(doc, {{{"op", "paint_layer"}, {"object", "can"}, {"layer", "smile"}, {"applique", true}}});
    EXPECT_NE(curve.find("step 1 (paint_layer): field \"applique\""), std::string::npos) << curve;
    EXPECT_NE(curve.find("not a fill"), std::string::npos) << curve;
    const std::string fill =
        recipe_error(doc, {{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"embroidery", true}}});
    EXPECT_NE(fill.find("field \"embroidery\""), std::string::npos) << fill;
    const std::string value =
        recipe_error(doc, {{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", "silk"}}});
    EXPECT_NE(value.find("field \"applique\": must be true, false, \"felt\" or \"fabric\""), std::string::npos) << value;
    EXPECT_EQ(doc.object("can").paint.at(0).kit, KitUse::Print);
    // A layer left with no surface path (what re-anchoring would drop): nothing to cut.
    SceneObject emptied = doc.object("can");
    emptied.paint.at(0).path.clear();
    doc.execute(std::make_unique<ReplaceObjectsCommand>(std::vector<SceneObject>{doc.object("can")},
                                                        std::vector<SceneObject>{emptied}, json{{"op", "edit"}}, "empty", false));
    const std::string empty =
        recipe_error(doc, {{{"op", "paint_layer"}, {"object", "can"}, {"layer", "patch"}, {"applique", true}}});
    EXPECT_NE(empty.find("step 1 (paint_layer): field \"applique\""), std::string::npos) << empty;
    EXPECT_NE(empty.find("is empty"), std::string::npos) << empty;
}
