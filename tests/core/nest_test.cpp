// Tests of pattern/nest.h: pieces nested by their outlines onto pages (issue 21, "the PDF nests
// the pieces on as few pages as the paper allows").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/pattern/layout.h"
#include "core/pattern/nest.h"
#include "core/pattern/nest_roll.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_sheet.h"
#include "core/util/errors.h"

using namespace easytoy;

namespace {

PatternPiece piece(const std::string& name, std::vector<Vec2> cutting) {
    PatternPiece p;
    p.name = name;
    p.outline = cutting;
    p.allowance = std::move(cutting);
    return p;
}

// A right triangle with legs a (along x) and b (along y), counter-clockwise.
PatternPiece triangle(const std::string& name, double a, double b) { return piece(name, {{0, 0}, {a, 0}, {0, b}}); }

PatternPiece rectangle(const std::string& name, double w, double h) { return piece(name, {{0, 0}, {w, 0}, {w, h}, {0, h}}); }

}  // namespace

// Two right triangles with legs 170 and 240 mm: their bounding boxes (170 × 240 each) cannot
// share a 190 × 277 mm page (A4 less its margins) side by side or one above the other, so
// packing the boxes needs two pages; turned 180° against each other along the long side they
// make a 170 × 240 rectangle with a gap along its diagonal, and go on one.
TEST(Nest, TrianglesShareAPageTheirBoxesCannot) {
    const std::vector<PatternPiece> pieces{triangle("front", 170, 240), triangle("back", 170, 240)};
    NestOptions o;  // 190 × 277, no band
    const Nesting n = nest_on_pages(pieces, o);
    EXPECT_EQ(n.layout.sheets, 1);
    ASSERT_EQ(n.layout.placements.size(), 2u);
    EXPECT_TRUE(n.too_large.empty());
    EXPECT_EQ(check_nest(pieces, n, o), "");
    LayoutOptions boxes;
    boxes.fabric_width_mm = o.page_w_mm;
    boxes.page_length_mm = o.page_h_mm;
    boxes.gap_mm = o.gap_mm / 2;
    boxes.allow_90 = true;
    EXPECT_EQ(layout_pieces(pieces, boxes).sheets, 2);
}

// The first page keeps a free square for the PDF's test square; a piece larger than a page at
// every quarter turn is left out for the PDF to tile; copies ("cut 2") are not placed again.
TEST(Nest, KeepsTheBandFreeLeavesOutWhatIsTooLargeAndSkipsCopies) {
    std::vector<PatternPiece> pieces{rectangle("big", 300, 100), rectangle("a", 180, 150), rectangle("b", 180, 150),
                                     rectangle("copy of a", 180, 150)};
    pieces[3].duplicate_of = 1;
    NestOptions o;
    // A 70 mm square and one 180 × 150 piece fit a 190 × 277 page together; two such pieces do
    // not (2 × 150 + gaps > 277 mm, and turned they are 300 mm wide): 2 pages.
    o.first_page_box_mm = 70;
    const Nesting n = nest_on_pages(pieces, o);
    EXPECT_EQ(n.too_large, std::vector<int>{0});
    ASSERT_EQ(n.layout.placements.size(), 2u);
    EXPECT_EQ(n.layout.sheets, 2);
    EXPECT_GE(n.box_at.x, 0.0);
    EXPECT_LE(n.box_at.x + 70, o.page_w_mm + 1e-6);
    EXPECT_LE(n.box_at.y + 70, o.page_h_mm + 1e-6);
    EXPECT_EQ(check_nest(pieces, n, o), "");  // nothing on the square
}

// The stage's check names what is wrong: two pieces on top of each other, one off its page.
TEST(Nest, CheckNamesOverlapsAndPiecesOffThePage) {
    const std::vector<PatternPiece> pieces{rectangle("ear", 50, 50), rectangle("paw", 50, 50)};
    Nesting n;
    n.layout.width_mm = 190, n.layout.length_mm = 277, n.layout.sheets = 1;
    n.layout.placements = {Placement{0, 0, 0, {10, 10}}, Placement{1, 0, 0, {30, 30}}};
    EXPECT_NE(check_nest(pieces, n).find("ear and paw overlap on page 1"), std::string::npos) << check_nest(pieces, n);
    n.layout.placements[1].offset = {170, 10};
    EXPECT_NE(check_nest(pieces, n).find("paw runs off page 1"), std::string::npos) << check_nest(pieces, n);
    n.layout.placements.pop_back();
    EXPECT_NE(check_nest(pieces, n).find("paw is not placed"), std::string::npos) << check_nest(pieces, n);
    NestOptions bad;
    bad.gap_mm = 0;
    EXPECT_THROW(nest_on_pages(pieces, bad), InvalidInput);
}

// The PDF: the two triangles are printed whole on one page (the test square's page: A3 leaves
// room for the band above them), where tiling the fabric layout took more.
TEST(Nest, PdfPrintsNestedPiecesWholeOnFewerPages) {
    std::vector<PatternPiece> pieces{triangle("front", 170, 240), triangle("back", 170, 240)};
    Layout fabric = layout_pieces(pieces);
    PdfOptions a3;
    a3.paper = Paper::A3;  // 277 × 400 mm tiles
    const PdfSheets nested = pdf_sheets(pieces, fabric, a3);
    EXPECT_EQ(pdf_page_count(nested, a3), 1);
    EXPECT_GE(nested.square_box.x, 0.0);  // the test square nested on that page too
    const std::string pdf = pattern_pdf(pieces, fabric, a3);
    std::size_t pages = 0;
    for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1))
        if (pdf.compare(at, 12, "/Type /Pages") != 0) ++pages;
    EXPECT_EQ(pages, 1u);
    PdfOptions tiled = a3;
    tiled.nest = false;
    EXPECT_GT(pdf_page_count(pdf_sheets(pieces, fabric, tiled), tiled), 1);
}

// The roll (pattern/nest_roll.h, the materials' length to buy). Two right triangles with legs
// 100 mm across and 150 mm along a 130 mm roll: their boxes (100 wide) cannot go side by side
// (2 · 100 + 3 gaps > 130), so the box layout stacks them, 2 · (150 + 10) = 320 mm (layout.h:
// 5 mm on every side of each box). Turned 180° against each other they make a 100 × 150
// rectangle split by a 5 mm gap along the diagonal, about 106 mm wide: one triangle's height plus
// a gap at each end, 160 mm, is the least any nesting can use, and what an interlock gives.
TEST(NestRoll, TrianglesInterlockOnTheRollWhereTheirBoxesStack) {
    const std::vector<PatternPiece> pieces{triangle("front", 100, 150), triangle("back", 100, 150)};
    const Layout roll = nest_on_roll(pieces, 130, 5);
    ASSERT_EQ(roll.placements.size(), 2u);
    EXPECT_GE(roll.length_mm, 160 - 1e-6);
    EXPECT_LT(roll.length_mm, 175);
    LayoutOptions boxes;
    boxes.fabric_width_mm = 130;
    boxes.include_duplicates = true;
    EXPECT_NEAR(layout_pieces(pieces, boxes).length_mm, 320, 1e-6);
    // The grain stays along the roll: 0 or 180 degrees only; everything on the strip.
    for (const Placement& p : roll.placements) {
        EXPECT_TRUE(p.rotation_deg == 0 || p.rotation_deg == 180) << p.rotation_deg;
        for (Vec2 q : pieces[std::size_t(p.piece)].allowance) {
            const Vec2 at = p.apply(q);
            EXPECT_GE(at.x, -1e-3);
            EXPECT_LE(at.x, 130 + 1e-3);
            EXPECT_GE(at.y, -1e-3);
            EXPECT_LE(at.y, roll.length_mm + 1e-3);
        }
    }
}

// Two 100 × 40 rectangles on a 150 mm roll cannot go side by side at 0 or 180 degrees: stacked
// one gap apart, with a gap at each end, they use 40 + 5 + 40 + 2 · 5 = 95 mm. A piece wider than
// the roll (at 0 or 180 degrees) is refused, naming it.
TEST(NestRoll, RectanglesStackAndAPieceWiderThanTheRollIsRefused) {
    const Layout roll = nest_on_roll({rectangle("a", 100, 40), rectangle("b", 100, 40)}, 150, 5);
    EXPECT_NEAR(roll.length_mm, 95, 1.0);
    try {
        nest_on_roll({rectangle("wide", 200, 40)}, 150, 5);
        FAIL() << "accepted";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("wide"), std::string::npos) << e.what();
    }
}
