// Pattern pieces and their layout (issue 9: "Pattern pieces"). Patches are built by hand:
// planar polygons whose flat uv is their own xy, so every length is known exactly. The exports
// and the report: pieces_export_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <sstream>

#include "core/pattern/layout.h"
#include "core/pattern/pattern_dxf.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_png.h"
#include "core/pattern/pattern_report.h"
#include "core/pattern/pattern_sheet.h"
#include "core/pattern/pattern_svg.h"
#include "core/pattern/piece.h"
#include "core/util/errors.h"
#include "pieces_test_support.h"

using namespace easytoy;
using namespace easytoy::pieces_test;

// ---------------------------------------------------------------------------------------------
// Notches

TEST(Notches, EqualArcLengthOnBothSidesOfAStraightSeam) {
    auto [patches, flats] = two_rectangles();
    const auto pieces = build_pieces(patches, flats);
    ASSERT_EQ(pieces.size(), 2u);
    // Independent arc lengths: along x = 200 from the seam end y = 0 (source vertex 0), in each
    // piece's flat coordinates (B's are stretched, so the same arc sits at a different point).
    std::map<std::string, std::vector<double>> arcs;
    for (const PatternPiece& p : pieces)
        for (const Notch& n : p.notches) {
            ASSERT_EQ(n.seam, 0);
            EXPECT_NEAR(n.position.x, 200, 1e-9);
            arcs[n.label].push_back(n.position.y);
            // Outward: A's outside is +x, B's is −x.
            EXPECT_NEAR(n.normal.x, p.patch == 0 ? 1 : -1, 1e-9) << n.label;
        }
    // Sides of 300 and 303 mm: notches at 50, 100, 150, 200, 250 (the midpoint 150.75 is within
    // a quarter spacing of 150, so no extra one).
    ASSERT_EQ(arcs.size(), 5u);
    for (const auto& [label, a] : arcs) {
        ASSERT_EQ(a.size(), 2u) << label;
        EXPECT_LE(std::abs(a[0] - a[1]), 0.5) << label;
        EXPECT_EQ(label.substr(0, 1), "A");
    }
    EXPECT_NEAR(arcs["A1"][0], 50, 1e-9);
    EXPECT_NEAR(arcs["A5"][1], 250, 1e-9);
    // Seam labels: both sides of seam 0 say "A".
    for (const PatternPiece& p : pieces) {
        const auto it = std::find_if(p.seam_labels.begin(), p.seam_labels.end(), [](const SeamLabel& l) { return l.seam == 0; });
        ASSERT_NE(it, p.seam_labels.end());
        EXPECT_EQ(it->label, "A");
        EXPECT_NEAR(it->position.x, p.patch == 0 ? 192 : 208, 1e-6);  // 8 mm inside
    }
}

TEST(Notches, ClosedCapSeamAgainstTheCylinderSide) {
    // Cap: regular 48-gon of radius 40 (flat = its xy). Side: a rectangle as long as the cap's
    // perimeter, its top edge the same 48 seam vertices cut open at source vertex 0, its left and
    // right edges the vertical seam 1.
    const int n = 48;
    const double r = 40, chord = 2 * r * std::sin(kPi / n), height = 120;
    std::vector<Vec2> cap;
    std::vector<std::uint32_t> cap_ids;
    for (int i = 0; i < n; ++i) cap.push_back({r * std::cos(2 * kPi * i / n), r * std::sin(2 * kPi * i / n)}), cap_ids.push_back(static_cast<std::uint32_t>(i));
    Built c = fan_patch(0, cap, std::vector<int>(n, 0), cap_ids);
    // Side loop, CCW: bottom (-1) left to right, right edge up (seam 1), top right to left along
    // the cap (seam 0; vertex k at s = n·chord − k·chord... walks source ids 0, 1, …, n-1, 0).
    std::vector<Vec2> side;
    std::vector<int> seams;
    std::vector<std::uint32_t> ids;
    side.push_back({0, 0}), seams.push_back(-1), ids.push_back(500);
    side.push_back({n * chord, 0}), seams.push_back(1), ids.push_back(500);
    for (int k = 0; k < n; ++k) side.push_back({(n - k) * chord, height}), seams.push_back(0), ids.push_back(static_cast<std::uint32_t>(k));
    side.push_back({0, height}), seams.push_back(1), ids.push_back(0);
    Built s = fan_patch(1, side, seams, ids);
    const auto pieces = build_pieces({c.patch, s.patch}, {c.flat, s.flat});
    const double perimeter = n * chord;
    std::map<std::string, std::vector<double>> arcs;
    for (const PatternPiece& p : pieces)
        for (const Notch& nt : p.notches) {
            if (nt.seam != 0) continue;
            double arc;
            if (p.patch == 1) {
                arc = perimeter - nt.position.x;  // from the top-right corner (source 0)
            } else {
                // From cap vertex 0 along the polygon, counter-clockwise (the side walks 0, 1, …).
                const double angle = std::atan2(nt.position.y, nt.position.x);
                const double a = angle < -1e-12 ? angle + 2 * kPi : std::max(angle, 0.0);
                const int k = std::min(n - 1, static_cast<int>(a / (2 * kPi / n)));
                arc = k * chord + norm(nt.position - cap[static_cast<std::size_t>(k)]);
            }
            arcs[nt.label].push_back(arc);
        }
    // 251.1 mm: notches at 50…200 and the midpoint 125.5 (not within 12.5 of 100 or 150).
    ASSERT_EQ(arcs.size(), 5u);
    for (const auto& [label, a] : arcs) {
        ASSERT_EQ(a.size(), 2u) << label;
        EXPECT_LE(std::abs(a[0] - a[1]), 0.5) << label;
    }
    // The side's two vertical edges are the two sides of seam 1 (120 mm): one notch at 50 mm on
    // each (100 is too close to the end, the midpoint 60 too close to 50), both 50 mm from the top
    // or both from the bottom.
    std::vector<double> vertical;
    for (const Notch& nt : pieces[1].notches)
        if (nt.seam == 1) vertical.push_back(nt.position.y);
    ASSERT_EQ(vertical.size(), 2u);
    EXPECT_NEAR(vertical[0], vertical[1], 1e-9);
    EXPECT_NEAR(std::abs(vertical[0] - 60), 10, 1e-9);
}

TEST(Notches, DartSidesMeasuredFromTheTip) {
    // A 100 × 100 piece with a dart opening at the top edge between x = 40 and 60, tip (50, 40).
    // The dart's two sides are one run of seam 5 in the same loop; its vertices share sources
    // pairwise (20, 21, tip 22, 21, 20), so both sides are measured from the tip.
    const std::vector<Vec2> poly = {{0, 0}, {100, 0}, {100, 100}, {60, 100}, {55, 70}, {50, 40}, {45, 70}, {40, 100}, {0, 100}};
    Built b = fan_patch(0, poly, {-1, -1, -1, 5, 5, 5, 5, -1, -1}, {0, 1, 2, 20, 21, 22, 21, 20, 3});
    const auto pieces = build_pieces({b.patch}, {b.flat});
    std::vector<const Notch*> dart;
    for (const Notch& n : pieces[0].notches)
        if (n.seam == 5) dart.push_back(&n);
    // Sides of √(10² + 60²) = 60.83 mm: only the midpoint notch (50 is within 25 of the end).
    ASSERT_EQ(dart.size(), 2u);
    const double side = std::hypot(10, 60);
    for (const Notch* n : dart) {
        EXPECT_EQ(n->label, "F1");
        EXPECT_NEAR(norm(n->position - Vec2{50, 40}), side / 2, 0.5);
    }
    EXPECT_NEAR(dart[0]->position.x + dart[1]->position.x, 100, 1e-9);  // mirror images
    EXPECT_NEAR(dart[0]->position.y, dart[1]->position.y, 1e-9);
    // Outward from the piece: into the dart's wedge, i.e. towards x = 50.
    for (const Notch* n : dart) EXPECT_LT(n->normal.x * (n->position.x - 50), 0);
}

// ---------------------------------------------------------------------------------------------
// Seam allowance

TEST(Allowance, EveryPointAtSixMillimetresFromTheSewingLine) {
    // A non-convex piece: a 120 × 80 rectangle with a 40 × 30 notch cut into its top edge.
    std::vector<Vec2> poly = {{0, 0}, {120, 0}, {120, 80}, {80, 80}, {80, 50}, {40, 50}, {40, 80}, {0, 80}};
    // Fan from the bottom middle (star-shaped from there): build by hand with the centre at (60, 20).
    Built b = plain(0, poly);
    b.patch.positions.back() = {60, 20, 0};
    b.flat.uv.back() = {60, 20};
    const auto pieces = build_pieces({b.patch}, {b.flat});
    const auto& cut = pieces[0].allowance;
    ASSERT_GT(cut.size(), 20u);
    EXPECT_GT(polygon_area(cut), 0);
    for (std::size_t i = 0; i < cut.size(); ++i) {
        const Vec2 mid = 0.5 * (cut[i] + cut[(i + 1) % cut.size()]);
        EXPECT_NEAR(distance_to_polygon(cut[i], poly), 6, 0.05) << i;
        EXPECT_NEAR(distance_to_polygon(mid, poly), 6, 0.05) << i;
    }
    // The notch's inner corners are 6 mm in from the offset, not rounded: the offset's closest
    // approach to (60, 50) is straight above it.
    EXPECT_NEAR(distance_to_polygon({60, 56}, cut), 0, 0.05);
}

TEST(Allowance, PerSeamAndPerPieceWidths) {
    // 100 × 60 rectangle, bottom edge seam 3 with 15 mm, the others 10 mm (the piece's width).
    Built b = fan_patch(4, rectangle(100, 60), {3, -1, -1, -1}, {0, 1, 2, 3});
    PieceOptions o;
    o.piece_allowance_mm[4] = 10;
    o.seam_allowance_mm[3] = 15;
    const auto pieces = build_pieces({b.patch}, {b.flat}, o);
    const auto [lo, hi] = bounds(pieces[0].allowance);
    EXPECT_NEAR(lo.y, -15, 0.01);
    EXPECT_NEAR(hi.y, 70, 0.01);
    EXPECT_NEAR(lo.x, -15, 0.01);  // the 15 mm run's round end reaches past the 10 mm side
    EXPECT_NEAR(hi.x, 115, 0.01);
    // Along the sides, away from the bottom run's round ends: 10 mm.
    EXPECT_NEAR(distance_to_polygon({-10, 40}, pieces[0].allowance), 0, 0.01);
    EXPECT_EQ(pieces[0].edge_allowance_mm, (std::vector<double>{15, 10, 10, 10}));
}

// ---------------------------------------------------------------------------------------------
// Cut count, grain line, errors

TEST(Count, MirroredPairIsCutTwoOneMirrored) {
    // An asymmetric pentagon, its mirror image turned by 37° and moved, a copy turned by 120°,
    // and an unrelated square.
    const std::vector<Vec2> shape = {{0, 0}, {90, 0}, {110, 50}, {40, 85}, {-10, 40}};
    auto transform = [](const std::vector<Vec2>& p, bool mirror, double deg, Vec2 t) {
        std::vector<Vec2> out;
        const double a = deg * kPi / 180;
        for (Vec2 q : p) {
            if (mirror) q.x = -q.x;
            out.push_back(Vec2{std::cos(a) * q.x - std::sin(a) * q.y, std::sin(a) * q.x + std::cos(a) * q.y} + t);
        }
        if (mirror) std::reverse(out.begin(), out.end());
        return out;
    };
    {
        Built a = plain(0, shape), b = plain(1, transform(shape, true, 37, {300, 40}), 10);
        Built sq = plain(2, rectangle(70, 70), 20);
        const auto pieces = build_pieces({a.patch, b.patch, sq.patch}, {a.flat, b.flat, sq.flat});
        EXPECT_EQ(pieces[0].count_text, "cut 2, one mirrored");
        EXPECT_TRUE(pieces[0].mirrored_pair);
        EXPECT_EQ(pieces[0].count, 2);
        EXPECT_EQ(pieces[1].duplicate_of, 0);
        EXPECT_EQ(pieces[2].count_text, "cut 1");
        EXPECT_EQ(pieces[2].duplicate_of, -1);
    }
    {
        Built a = plain(0, shape), b = plain(1, transform(shape, false, 120, {-200, 10}), 10);
        const auto pieces = build_pieces({a.patch, b.patch}, {a.flat, b.flat});
        EXPECT_EQ(pieces[0].count_text, "cut 2");
        EXPECT_FALSE(pieces[0].mirrored_pair);
    }
    {
        // A shape that is its own mirror image (a kite, symmetric about the y axis): its mirror
        // image is a plain copy, cut either side up, so nothing is "mirrored".
        const std::vector<Vec2> kite = {{0, 0}, {40, 50}, {0, 120}, {-40, 50}};
        Built a = plain(0, kite), b = plain(1, transform(kite, true, 25, {200, 0}), 10),
              c = plain(2, transform(kite, false, 70, {-200, 0}), 20);
        const auto pieces = build_pieces({a.patch, b.patch, c.patch}, {a.flat, b.flat, c.flat});
        EXPECT_EQ(pieces[0].count_text, "cut 3");
        EXPECT_FALSE(pieces[0].mirrored_pair);
        Built d = plain(0, kite), e = plain(1, transform(kite, true, 25, {200, 0}), 10);
        const auto two = build_pieces({d.patch, e.patch}, {d.flat, e.flat});
        EXPECT_EQ(two[0].count_text, "cut 2");
        EXPECT_FALSE(two[0].mirrored_pair);
    }
    {
        // A slightly different shape (one vertex 3 mm off) is not a duplicate.
        auto other = transform(shape, true, 0, {300, 0});
        other[2].y += 3;
        Built a = plain(0, shape), b = plain(1, other, 10);
        const auto pieces = build_pieces({a.patch, b.patch}, {a.flat, b.flat});
        EXPECT_EQ(pieces[0].count_text, "cut 1");
        EXPECT_EQ(pieces[1].count_text, "cut 1");
    }
}

TEST(Pieces, FlippedFlatPatchIsMirroredToCounterClockwise) {
    Built b = plain(0, rectangle(100, 40));
    for (Vec2& p : b.flat.uv) p.x = -p.x;  // a clockwise layout
    const auto pieces = build_pieces({b.patch}, {b.flat});
    EXPECT_TRUE(pieces[0].flipped);
    EXPECT_NEAR(polygon_area(pieces[0].outline), 4000, 1e-9);
    EXPECT_NEAR(pieces[0].area_mm2, 4000, 1e-9);
}

TEST(Pieces, BadInputIsRefusedNamingThePatch) {
    Built b = plain(7, rectangle(10, 10));
    EXPECT_THROW(build_pieces({b.patch}, {}), InvalidInput);
    Built two = b;
    two.patch.boundary_loops.push_back({0, 1, 2});
    two.patch.boundary_seam.push_back({-1, -1, -1});
    try {
        build_pieces({two.patch}, {two.flat});
        FAIL();
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("patch 7"), std::string::npos) << e.what();
    }
    Built short_uv = b;
    short_uv.flat.uv.pop_back();
    EXPECT_THROW(build_pieces({short_uv.patch}, {short_uv.flat}), InvalidInput);
    PieceOptions o;
    o.seam_allowance_mm[-1] = -2;
    EXPECT_THROW(build_pieces({b.patch}, {b.flat}, o), InvalidInput);
}

// ---------------------------------------------------------------------------------------------
// Layout

TEST(Layout, NoOverlapsInsideTheFabricWidth) {
    const auto pieces = many_pieces(25);
    LayoutOptions o;
    o.fabric_width_mm = 500;
    const Layout layout = layout_pieces(pieces, o);
    ASSERT_EQ(layout.placements.size(), 25u);
    std::vector<std::pair<Vec2, Vec2>> boxes;
    for (const Placement& pl : layout.placements) {
        EXPECT_TRUE(pl.rotation_deg == 0 || pl.rotation_deg == 180);
        std::vector<Vec2> placed;
        for (Vec2 q : pieces[static_cast<std::size_t>(pl.piece)].allowance) placed.push_back(pl.apply(q));
        const auto box = bounds(placed);
        EXPECT_GE(box.first.x, o.gap_mm - 1e-9);
        EXPECT_LE(box.second.x, 500 - o.gap_mm + 1e-9);
        EXPECT_GE(box.first.y, o.gap_mm - 1e-9);
        EXPECT_LE(box.second.y, layout.length_mm + 1e-9);
        boxes.push_back(box);
    }
    // Cutting lines' boxes pairwise apart by at least the gap (so the outlines cannot overlap).
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            const bool apart = boxes[i].second.x + 2 * o.gap_mm <= boxes[j].first.x + 1e-6 ||
                               boxes[j].second.x + 2 * o.gap_mm <= boxes[i].first.x + 1e-6 ||
                               boxes[i].second.y + 2 * o.gap_mm <= boxes[j].first.y + 1e-6 ||
                               boxes[j].second.y + 2 * o.gap_mm <= boxes[i].first.y + 1e-6;
            EXPECT_TRUE(apart) << i << " " << j;
        }
    // Not wasteful: at most twice the area of the boxes.
    double area = 0;
    for (const auto& b : boxes) area += (b.second.x - b.first.x + 2 * o.gap_mm) * (b.second.y - b.first.y + 2 * o.gap_mm);
    EXPECT_LT(layout.length_mm * 500, 2 * area);
}

TEST(Layout, PagesAndRefusals) {
    // Boxes with allowance and gap: up to 212 mm wide and 171 mm tall; piece 12 is 154.5 × 157.75.
    const auto pieces = many_pieces(12);
    LayoutOptions o;
    o.fabric_width_mm = 250;
    o.page_length_mm = 300;
    auto check = [&](const Layout& layout, double width, double length) {
        EXPECT_EQ(layout.placements.size(), pieces.size());
        for (const Placement& pl : layout.placements) {
            std::vector<Vec2> placed;
            for (Vec2 q : pieces[static_cast<std::size_t>(pl.piece)].allowance) placed.push_back(pl.apply(q));
            const auto box = bounds(placed);
            EXPECT_GE(box.first.x, 0);
            EXPECT_GE(box.first.y, 0);
            EXPECT_LE(box.second.x, width);
            EXPECT_LE(box.second.y, length);
            EXPECT_LT(pl.sheet, layout.sheets);
        }
    };
    const Layout paged = layout_pieces(pieces, o);
    EXPECT_GT(paged.sheets, 1);
    check(paged, 250, 300);
    o.page_length_mm = 0;
    o.fabric_width_mm = 100;
    EXPECT_THROW(layout_pieces(pieces, o), InvalidInput);  // pieces wider than 100 mm
    // Turning by 90° fits every piece into 160 mm…
    o.allow_90 = true;
    o.fabric_width_mm = 160;
    const Layout turned = layout_pieces(pieces, o);
    check(turned, 160, turned.length_mm);
    EXPECT_TRUE(std::any_of(turned.placements.begin(), turned.placements.end(), [](const Placement& p) { return p.rotation_deg == 90; }));
    // …but not into 150 mm: piece 12 is too large both ways, and the message names it.
    o.fabric_width_mm = 150;
    try {
        layout_pieces(pieces, o);
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("Piece 12"), std::string::npos) << e.what();
    }
}

TEST(Layout, DuplicatesAreNotPlaced) {
    const std::vector<Vec2> shape = {{0, 0}, {90, 0}, {110, 50}, {40, 85}, {-10, 40}};
    std::vector<Vec2> mirrored;
    for (auto it = shape.rbegin(); it != shape.rend(); ++it) mirrored.push_back({300 - it->x, it->y});
    Built a = plain(0, shape), b = plain(1, mirrored, 10);
    const auto pieces = build_pieces({a.patch, b.patch}, {a.flat, b.flat});
    EXPECT_EQ(layout_pieces(pieces).placements.size(), 1u);
    LayoutOptions o;
    o.include_duplicates = true;
    EXPECT_EQ(layout_pieces(pieces, o).placements.size(), 2u);
}
