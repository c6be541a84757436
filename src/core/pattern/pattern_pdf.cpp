// src/core/pattern/pattern_pdf.cpp — see pattern_pdf.h for the contract.
#include "core/pattern/pattern_pdf.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "core/pattern/label_fit.h"
#include "core/pattern/nest.h"
#include "core/pattern/pattern_cairo.h"
#include "core/pattern/pattern_pdf_pages.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr double kPtPerMm = 72.0 / 25.4;
constexpr double kBandMm = 70;     // above the first sheet, for the test square (or a box of this side, nested)
constexpr double kSquareMm = 50;
constexpr double kTrimMarginMm = 5;  // kept right of the rightmost cutting line

struct Tiling {
    double tile_w, tile_h, step_x, step_y;
};

Tiling tiling(const PdfOptions& o) {
    const Vec2 paper = paper_size_mm(o);
    const double tw = paper.x - 2 * o.margin_mm, th = paper.y - 2 * o.margin_mm;
    if (!(o.margin_mm >= 0) || !(o.overlap_mm >= 0) || tw <= o.overlap_mm || th <= o.overlap_mm)
        throw InvalidInput("pdf: paper " + std::to_string(paper.x) + " × " + std::to_string(paper.y) + " mm leaves no room with margin " +
                           std::to_string(o.margin_mm) + " mm and overlap " + std::to_string(o.overlap_mm) + " mm");
    return {tw, th, tw - o.overlap_mm, th - o.overlap_mm};
}

int tiles(double extent, double tile, double step) {
    return extent <= tile ? 1 : 1 + static_cast<int>(std::ceil((extent - tile) / step - 1e-9));
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

double content_height(const std::vector<Sheet>& sheets, std::size_t i, bool band) {
    return sheets[i].height_mm + (i == 0 && band ? kBandMm : 0);
}

// The test square (filled, 50 mm) with its label, in a kBandMm box whose top-left corner is at
// (x, y) in the page's y-down millimetres.
void draw_test_square(cairo_t* cr, double x, double y) {
    cairo_rectangle(cr, x + 10, y + 10, kSquareMm, kSquareMm);
    cairo_fill(cr);
    draw_text(cr, x + 10 + kSquareMm / 2, y + 10 + kSquareMm + 5, 0, 3, "50 mm test square");
}

}  // namespace

Paper parse_paper(const std::string& text) {
    std::string t;
    for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (t == "a4") return Paper::A4;
    if (t == "letter") return Paper::Letter;
    if (t == "a3") return Paper::A3;
    throw InvalidInput("paper \"" + text + "\": expected A4, Letter or A3");
}

Vec2 paper_size_mm(const PdfOptions& o) {
    switch (o.paper) {
        case Paper::A4: return {210, 297};
        case Paper::Letter: return {215.9, 279.4};
        case Paper::A3: return {297, 420};
        case Paper::Custom: break;
    }
    if (!(o.width_mm > 0) || !(o.height_mm > 0))
        throw InvalidInput("pdf: custom paper " + std::to_string(o.width_mm) + " × " + std::to_string(o.height_mm) + " mm");
    return {o.width_mm, o.height_mm};
}

void trim_to_pieces(std::vector<Sheet>& sheets) {
    for (Sheet& s : sheets) {
        double right = 0;
        for (const SheetPiece& p : s.pieces)
            for (Vec2 q : p.cutting) right = std::max(right, q.x);
        if (!s.pieces.empty()) s.width_mm = std::min(s.width_mm, right + kTrimMarginMm);
    }
}

namespace {
int page_count(const std::vector<Sheet>& sheets_in, const PdfOptions& o, bool band) {
    std::vector<Sheet> sheets = sheets_in;
    trim_to_pieces(sheets);
    const Tiling t = tiling(o);
    int n = 0;
    for (std::size_t i = 0; i < sheets.size(); ++i)
        n += tiles(sheets[i].width_mm, t.tile_w, t.step_x) * tiles(content_height(sheets, i, band), t.tile_h, t.step_y);
    return std::max(n, 1);
}
}  // namespace

int pdf_page_count(const std::vector<Sheet>& sheets, const PdfOptions& o) { return page_count(sheets, o, o.test_square); }

int pdf_page_count(const PdfSheets& s, const PdfOptions& o) {
    return page_count(s.sheets, o, o.test_square && s.square_box.x < 0);
}

PdfSheets pdf_sheets(const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& o) {
    if (o.one_piece_per_page) return {piece_sheets(pieces)};
    if (!o.nest) return {make_sheets(pieces, layout)};
    const Tiling t = tiling(o);
    NestOptions no;
    no.page_w_mm = t.tile_w;
    no.page_h_mm = t.tile_h;
    no.first_page_box_mm = o.test_square ? kBandMm : 0;
    // An appliqué is nested by the room it and its name under it take (label_fit.h), a square
    // that holds both at any quarter turn: its name never runs over a neighbour.
    std::vector<PatternPiece> rooms = pieces;
    for (PatternPiece& p : rooms) {
        if (!p.applique || p.allowance.empty()) continue;
        const auto [lo, hi] = bounds(p.allowance);
        const LabelBox r = applique_room(lo, hi, applique_label(p.name, p.count_text), true);
        p.allowance = {r.lo, {r.hi.x, r.lo.y}, r.hi, {r.lo.x, r.hi.y}};
    }
    Nesting nested;
    try {
        nested = nest_on_pages(rooms, no);
    } catch (const SolverError&) {
        // The nester failed (or its result did not pass check_nest): the layout's sheets, tiled,
        // print the same pieces on more paper. An export never fails for want of nesting.
        return {make_sheets(pieces, layout)};
    }
    PdfSheets out;
    if (!nested.layout.placements.empty()) {
        out.sheets = make_sheets(pieces, nested.layout);
        out.square_box = nested.box_at;
    }
    for (Sheet& s : piece_sheets(pieces, 10, &nested.too_large)) out.sheets.push_back(std::move(s));
    // Pieces larger than a page are tiled each on its own, which for a toy of a few large pieces
    // takes more paper than tiling the layout's one sheet (the star: 6 pages against 3): the
    // fewer pages win, the nested ones at equal count (each piece whole on a page).
    PdfSheets tiled{make_sheets(pieces, layout)};
    if (pdf_page_count(tiled, o) < pdf_page_count(out, o)) return tiled;
    return out;
}

void draw_pattern_pages(cairo_t* cr, const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& o) {
    const PdfSheets nested = pdf_sheets(pieces, layout, o);
    std::vector<Sheet> sheets = nested.sheets;
    trim_to_pieces(sheets);
    const Vec2 paper = paper_size_mm(o);
    const Tiling t = tiling(o);
    const int total = pdf_page_count(nested, o);
    int page = 0;
    for (std::size_t si = 0; si < std::max<std::size_t>(sheets.size(), 1); ++si) {
        const Sheet empty{};
        const Sheet& sheet = sheets.empty() ? empty : sheets[si];
        const double band = si == 0 && o.test_square && nested.square_box.x < 0 ? kBandMm : 0;
        const double height = sheet.height_mm + band;
        const int cols = tiles(sheet.width_mm, t.tile_w, t.step_x), rows = tiles(height, t.tile_h, t.step_y);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                ++page;
                cairo_save(cr);
                cairo_scale(cr, kPtPerMm, kPtPerMm);
                // Frame, label.
                cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
                cairo_set_line_width(cr, 0.2);
                cairo_rectangle(cr, o.margin_mm, o.margin_mm, t.tile_w, t.tile_h);
                cairo_stroke(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                const std::string label = "sheet " + std::to_string(si + 1) + " · row " + std::to_string(r + 1) + " · column " +
                                          std::to_string(c + 1) + " · page " + std::to_string(page) + " of " + std::to_string(total);
                draw_text(cr, paper.x / 2, std::max(o.margin_mm - 3, 3.0), 0, 3, label);
                // The tile's content: sheet position (x0, y0) at the tile's corner.
                const double x0 = c * t.step_x, y0 = r * t.step_y;
                cairo_rectangle(cr, o.margin_mm, o.margin_mm, t.tile_w, t.tile_h);
                cairo_clip(cr);
                cairo_translate(cr, o.margin_mm - x0, o.margin_mm - y0);
                if (band > 0) {
                    cairo_rectangle(cr, 10, 10, kSquareMm, kSquareMm);
                    cairo_fill(cr);
                    draw_text(cr, 10 + kSquareMm + 20, 10 + kSquareMm / 2, 0, 4, "50 mm");
                    draw_text(cr, 10 + kSquareMm + 20, 10 + kSquareMm / 2 + 7, 0, 2.5, "test square");
                } else if (si == 0 && o.test_square && nested.square_box.x >= 0) {
                    // Nested with the pieces: its box's top-left corner, y down.
                    draw_test_square(cr, nested.square_box.x, sheet.height_mm - (nested.square_box.y + kBandMm));
                }
                // Only the pieces this tile shows (cheaper pages on a long roll).
                Sheet visible{sheet.width_mm, sheet.height_mm, {}};
                for (const SheetPiece& p : sheet.pieces) {
                    const auto [lo, hi] = bounds(p.cutting);
                    const double top = band + sheet.height_mm - hi.y, bottom = band + sheet.height_mm - lo.y;
                    if (hi.x + 1 >= x0 && lo.x - 1 <= x0 + t.tile_w && bottom + 1 >= y0 && top - 1 <= y0 + t.tile_h)
                        visible.pieces.push_back(p);
                }
                cairo_save(cr);
                cairo_translate(cr, 0, band);
                draw_sheet(cr, visible);
                cairo_restore(cr);
                // Alignment marks in the middle of every overlap strip, the same on both pages.
                cairo_set_line_width(cr, 0.2);
                const double dash[] = {2.0, 2.0};
                for (int k = 1; k < cols; ++k) {
                    const double x = k * t.step_x + o.overlap_mm / 2;
                    cairo_set_dash(cr, dash, 2, 0);
                    cairo_move_to(cr, x, y0);
                    cairo_line_to(cr, x, y0 + t.tile_h);
                    cairo_stroke(cr);
                }
                for (int k = 1; k < rows; ++k) {
                    const double y = k * t.step_y + o.overlap_mm / 2;
                    cairo_set_dash(cr, dash, 2, 0);
                    cairo_move_to(cr, x0, y);
                    cairo_line_to(cr, x0 + t.tile_w, y);
                    cairo_stroke(cr);
                }
                cairo_set_dash(cr, nullptr, 0, 0);
                cairo_set_line_width(cr, 0.3);
                auto cross = [&](double x, double y) {
                    cairo_move_to(cr, x - 4, y);
                    cairo_line_to(cr, x + 4, y);
                    cairo_move_to(cr, x, y - 4);
                    cairo_line_to(cr, x, y + 4);
                    cairo_new_sub_path(cr);
                    cairo_arc(cr, x, y, 2, 0, 2 * std::numbers::pi);
                };
                // Crosses on every glue line at the middle of each tile row (column) it crosses.
                for (int k = 1; k < cols; ++k)
                    for (int j = 0; j < rows; ++j) cross(k * t.step_x + o.overlap_mm / 2, j * t.step_y + t.tile_h / 2);
                for (int k = 1; k < rows; ++k)
                    for (int i = 0; i < cols; ++i) cross(i * t.step_x + t.tile_w / 2, k * t.step_y + o.overlap_mm / 2);
                cairo_stroke(cr);
                cairo_restore(cr);
                cairo_show_page(cr);
            }
    }
}

cairo_surface_t* pdf_surface(std::string& bytes, const PdfOptions& o) {
    const Vec2 paper = paper_size_mm(o);
    cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(append, &bytes, paper.x * kPtPerMm, paper.y * kPtPerMm);
    // A fixed creation date (cairo writes the clock's otherwise), so the same design always gives
    // the same bytes, as the project file's entries do.
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "EasyToy");
    return surface;
}

void finish_pdf(cairo_t* cr, cairo_surface_t* surface) {
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw IoError(std::string("pdf: cairo failed: ") + cairo_status_to_string(status));
}

std::string pattern_pdf(const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& o) {
    std::string bytes;
    cairo_surface_t* surface = pdf_surface(bytes, o);
    cairo_t* cr = cairo_create(surface);
    draw_pattern_pages(cr, pieces, layout, o);
    finish_pdf(cr, surface);
    return bytes;
}

void write_pattern_pdf(const std::string& path, const std::vector<PatternPiece>& pieces, const Layout& layout,
                       const PdfOptions& options) {
    write_file_atomically(path, pattern_pdf(pieces, layout, options));
}

}  // namespace easytoy
