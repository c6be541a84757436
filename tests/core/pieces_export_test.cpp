// Pattern exports (issue 9: "Export": SVG, DXF, PDF and PNG at 1:1) and the pattern report.
// Patches are built by hand (pieces_test_support.h): planar polygons whose flat uv is their own
// xy, so every length is known exactly. Pieces, notches, allowance and layout: pieces_test.cpp.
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
// Exports: a 500 × 100 mm piece printed at 1:1

TEST(Export, SvgIsInMillimetresAtOneToOne) {
    const auto pieces = long_piece();
    LayoutOptions lo;
    lo.fabric_width_mm = 600;
    const Layout layout = layout_pieces(pieces, lo);
    const std::string svg = pattern_svg(make_sheets(pieces, layout));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(width="([0-9.]+)mm" height="([0-9.]+)mm" viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")));
    EXPECT_DOUBLE_EQ(std::stod(m[1]), 600);
    EXPECT_NEAR(std::stod(m[2]), layout.length_mm, 1e-3);
    EXPECT_EQ(m[1], m[3]);
    EXPECT_EQ(m[2], m[4]);
    ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(class="sewing" d="([^"]+)")re")));
    const auto v = numbers_in(m[1]);
    ASSERT_EQ(v.size(), 8u);
    std::vector<Vec2> pts;
    for (std::size_t i = 0; i < v.size(); i += 2) pts.push_back({v[i], v[i + 1]});
    EXPECT_NEAR(polygon_perimeter(pts), 1200, 0.2);
    const auto [a, b] = bounds(pts);
    EXPECT_NEAR(b.x - a.x, 500, 0.2);
    EXPECT_NEAR(b.y - a.y, 100, 0.2);
    EXPECT_NE(svg.find(">Long</text>"), std::string::npos);
    EXPECT_NE(svg.find(">cut 1</text>"), std::string::npos);
}

TEST(Export, DxfReadBackByEzdxf) {
    // Debian's python3-ezdxf is for /usr/bin/python3, which a pyenv shim may hide.
    std::string python;
    for (const char* candidate : {"/usr/bin/python3", "python3"})
        if (std::system((std::string(candidate) + " -c 'import ezdxf' >/dev/null 2>&1").c_str()) == 0) {
            python = candidate;
            break;
        }
    if (python.empty()) GTEST_SKIP() << "python3-ezdxf is not installed";
    auto [patches, flats] = two_rectangles();
    auto pieces = build_pieces(patches, flats);
    const auto extra = long_piece();
    pieces.push_back(extra[0]);
    pieces.back().patch = 2;
    const Layout layout = layout_pieces(pieces);
    const std::string path = temp_path("pattern.dxf");
    write_pattern_dxf(path, make_sheets(pieces, layout));
    const std::string script =
        "import ezdxf,sys\n"
        "d=ezdxf.readfile(sys.argv[1])\n"
        "print('units', d.header.get('$INSUNITS', 0))\n"
        "print('layers', ' '.join(sorted(l.dxf.name for l in d.layers)))\n"
        "for e in d.modelspace():\n"
        "  if e.dxftype()=='POLYLINE':\n"
        "    p=[v.dxf.location for v in e.vertices]\n"
        "    print('poly', e.dxf.layer, e.dxf.color, int(e.is_closed), len(p), ' '.join('%.4f %.4f'%(q[0],q[1]) for q in p))\n"
        "  else:\n"
        "    print('entity', e.dxftype(), e.dxf.layer)\n";
    const std::string script_path = temp_path("read_dxf.py");
    std::ofstream(script_path) << script;
    const std::string out = run(python + " " + script_path + " " + path + " 2>&1");
    std::filesystem::remove(path);
    std::filesystem::remove(script_path);
    EXPECT_NE(out.find("units 4"), std::string::npos) << out;
    for (const char* layer : {" P0_Piece_1", " P1_Piece_2", " P2_Long"}) EXPECT_NE(out.find(layer), std::string::npos) << out;
    std::istringstream lines(out);
    std::string line;
    int polylines = 0, notch_lines = 0, texts = 0;
    bool long_checked = false;
    while (std::getline(lines, line)) {
        std::istringstream f(line);
        std::string kind, layer;
        f >> kind >> layer;
        if (kind == "poly") {
            int color, closed;
            std::size_t n;
            f >> color >> closed >> n;
            ++polylines;
            EXPECT_EQ(closed, 1) << line;
            std::vector<Vec2> pts(n);
            for (Vec2& p : pts) f >> p.x >> p.y;
            if (layer == "P2_Long" && color == 7) {
                EXPECT_NEAR(polygon_perimeter(pts), 1200, 0.2);
                EXPECT_NEAR(std::abs(polygon_area(pts)), 50000, 1);
                long_checked = true;
            }
        } else if (kind == "entity") {
            notch_lines += line.find("LINE") != std::string::npos;
            texts += line.find("TEXT") != std::string::npos;
        }
    }
    EXPECT_EQ(polylines, 6);  // sewing + cutting per piece
    EXPECT_TRUE(long_checked) << out;
    // Notches: 5 on each side of seam A, plus 3 grain strokes per piece.
    EXPECT_GE(notch_lines, 10 + 9);
    EXPECT_GT(texts, 6);
}

TEST(Export, PdfPageSizeAndTestSquare) {
    if (!have("pdfinfo") || !have("pdftoppm")) GTEST_SKIP() << "poppler-utils (pdfinfo, pdftoppm) is not installed";
    auto [patches, flats] = two_rectangles();
    const auto pieces = build_pieces(patches, flats);
    const Layout layout = layout_pieces(pieces, {.fabric_width_mm = 600});
    for (const Paper paper : {Paper::A4, Paper::Letter}) {
        PdfOptions o;
        o.paper = paper;
        o.nest = false;  // the layout's sheet, tiled (the nested pages: nest_test.cpp)
        const std::string path = temp_path("pattern.pdf");
        write_pattern_pdf(path, pieces, layout, o);
        const std::string info = run("pdfinfo " + path);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(info, m, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)"))) << info;
        const Vec2 mm = paper == Paper::A4 ? Vec2{210, 297} : Vec2{215.9, 279.4};
        EXPECT_NEAR(std::stod(m[1]) * 25.4 / 72, mm.x, 0.01);
        EXPECT_NEAR(std::stod(m[2]) * 25.4 / 72, mm.y, 0.01);
        ASSERT_TRUE(std::regex_search(info, m, std::regex(R"(Pages:\s+([0-9]+))")));
        EXPECT_EQ(std::stoi(m[1]), pdf_page_count(make_sheets(pieces, layout), o));
        EXPECT_EQ(std::stoi(m[1]), 6);  // 444 mm used of the 600 mm width, 395 mm tall: 3 × 2 tiles
        // Page 1 at 254 dpi (10 px/mm): the test square is the only solid black area (lines and
        // letters are under 1 mm thick); its pixels whose 15 × 15 neighbourhood is all dark span
        // 50 mm − 14 px.
        run("pdftoppm -r 254 -gray -f 1 -l 1 -singlefile " + path + " " + path);
        const Gray g = read_pgm(path + ".pgm");
        ASSERT_GT(g.w, 2000);
        EXPECT_NEAR(g.w / 10.0, mm.x, 0.2);
        int x0 = g.w, x1 = -1, y0 = g.h, y1 = -1;
        for (int y = 7; y + 7 < g.h; ++y)
            for (int x = 7; x + 7 < g.w; ++x) {
                bool solid = true;
                for (int dy = -7; dy <= 7 && solid; ++dy)
                    for (int dx = -7; dx <= 7 && solid; ++dx) solid = g.dark(x + dx, y + dy);
                if (solid) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
        EXPECT_NEAR((x1 - x0 + 1 + 14) / 10.0, 50, 0.2);
        EXPECT_NEAR((y1 - y0 + 1 + 14) / 10.0, 50, 0.2);
        std::filesystem::remove(path);
        std::filesystem::remove(path + ".pgm");
    }
}

TEST(Export, PdfPrintsFiveHundredMillimetresExactly) {
    if (!have("pdftoppm")) GTEST_SKIP() << "poppler-utils (pdftoppm) is not installed";
    const auto pieces = long_piece();
    PdfOptions o;
    o.paper = Paper::Custom;
    o.width_mm = 600;
    o.height_mm = 300;
    o.nest = false;  // the layout's sheet, with the test square's band above it
    const Layout layout = layout_pieces(pieces, {.fabric_width_mm = 580});
    ASSERT_EQ(pdf_page_count(make_sheets(pieces, layout), o), 1);
    const std::string path = temp_path("long.pdf");
    write_pattern_pdf(path, pieces, layout, o);
    // A one-pixel row at 20 px/mm through the piece, 14 mm above its sewing line's bottom edge:
    // page y = margin + test-square band (70) + (sheet height − sheet y).
    const Vec2 bottom = layout.placements[0].apply({0, 0});
    const double page_y = o.margin_mm + 70 + (layout.length_mm - (bottom.y + 14));
    const int y = static_cast<int>(std::lround(page_y * 20));
    run("pdftoppm -r 508 -gray -singlefile -x 0 -y " + std::to_string(y) + " -W 12000 -H 1 " + path + " " + path);
    const Gray g = read_pgm(path + ".pgm");
    ASSERT_EQ(g.h, 1);
    std::vector<double> centres;
    for (int x = 0; x < g.w;) {
        if (!g.dark(x, 0)) {
            ++x;
            continue;
        }
        int e = x;
        while (e < g.w && g.dark(e, 0)) ++e;
        centres.push_back((x + e - 1) / 2.0);
        x = e;
    }
    // Cutting, sewing, sewing, cutting (the frame's sides outside them).
    ASSERT_GE(centres.size(), 4u);
    std::vector<double> inner;
    for (double c : centres)
        if (c / 20 > o.margin_mm + 0.5 && c / 20 < 600 - o.margin_mm - 0.5) inner.push_back(c);
    ASSERT_EQ(inner.size(), 4u);
    EXPECT_NEAR((inner[2] - inner[1]) / 20, 500, 0.2);
    EXPECT_NEAR((inner[3] - inner[0]) / 20, 512, 0.2);
    std::filesystem::remove(path);
    std::filesystem::remove(path + ".pgm");
}

TEST(Export, PdfOnePiecePerPage) {
    auto [patches, flats] = two_rectangles();
    const auto pieces = build_pieces(patches, flats);
    PdfOptions o;
    o.paper = Paper::A3;
    o.one_piece_per_page = true;
    const std::string pdf = pattern_pdf(pieces, layout_pieces(pieces), o);
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
    // Each 212 × 312 (+ 20 mm margins) piece fits an A3 tile of 277 × 400 only when not preceded
    // by the 70 mm test-square band: 2 pages for the first, 1 for the second.
    EXPECT_EQ(pdf_page_count(piece_sheets(pieces), o), 3);
    o.paper = Paper::Custom;
    o.width_mm = 30;
    o.height_mm = 30;
    EXPECT_THROW(pattern_pdf(pieces, layout_pieces(pieces), o), InvalidInput);
}

TEST(Export, PngPreviewSize) {
    const auto pieces = long_piece();
    const Layout layout = layout_pieces(pieces, {.fabric_width_mm = 600});
    const std::string png = pattern_png(make_sheets(pieces, layout), 2);
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    auto be32 = [&](std::size_t at) {
        return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) | (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
               (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) | static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
    };
    EXPECT_EQ(be32(16), 1200u);
    EXPECT_EQ(be32(20), static_cast<unsigned>(std::ceil(layout.length_mm * 2)));
    EXPECT_THROW(pattern_png(make_sheets(pieces, layout), 0), InvalidInput);
}

// ---------------------------------------------------------------------------------------------
// Report

TEST(Report, AreasStrainsAndSeamSides) {
    auto [patches, flats] = two_rectangles();
    const auto pieces = build_pieces(patches, flats);
    const auto report = pattern_report(patches, flats, pieces);
    ASSERT_EQ(report["pieces"].size(), 2u);
    EXPECT_NEAR(report["pieces"][0]["area_mm2"].get<double>(), 200 * 300, 1e-6);
    EXPECT_NEAR(report["pieces"][1]["area_mm2"].get<double>(), 200 * 303, 1e-6);
    EXPECT_DOUBLE_EQ(report["pieces"][0]["mean_edge_strain"].get<double>(), 0.01);
    EXPECT_DOUBLE_EQ(report["pieces"][1]["max_edge_strain"].get<double>(), 0.01);
    const auto& seams = report["seams"];
    const auto a = std::find_if(seams.begin(), seams.end(), [](const auto& s) { return s["label"] == "A"; });
    ASSERT_NE(a, seams.end());
    ASSERT_EQ((*a)["sides"].size(), 2u);
    EXPECT_NEAR((*a)["sides"][0]["length_mm"].get<double>(), 300, 1e-9);
    EXPECT_NEAR((*a)["sides"][1]["length_mm"].get<double>(), 303, 1e-9);
    EXPECT_NEAR((*a)["sides"][1]["length_3d_mm"].get<double>(), 300, 1e-9);
    EXPECT_NEAR((*a)["length_difference_mm"].get<double>(), 3, 1e-9);
    // One stretch of seam A is shared (x = 200, 300 mm on the model); seams 1 and 2 have no
    // second side, so they pair with nothing. B is stretched 1 % along y: 303 mm flat.
    const auto& pairs = report["pairs"];
    ASSERT_EQ(pairs.size(), 1u) << pairs.dump();
    EXPECT_EQ(pairs[0]["seam"], "A");
    EXPECT_EQ(pairs[0]["pieces"][0], pieces[0].name);
    EXPECT_EQ(pairs[0]["pieces"][1], pieces[1].name);
    EXPECT_NEAR(pairs[0]["lengths_mm"][0].get<double>(), 300, 1e-9);
    EXPECT_NEAR(pairs[0]["lengths_mm"][1].get<double>(), 303, 1e-9);
    EXPECT_NEAR(pairs[0]["length_3d_mm"].get<double>(), 300, 1e-9);
    EXPECT_NEAR(pairs[0]["difference_pct"].get<double>(), 100.0 * 3 / 301.5, 1e-9);
    EXPECT_THROW(pattern_report(patches, flats, {}), InvalidInput);
}
