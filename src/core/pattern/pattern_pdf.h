// src/core/pattern/pattern_pdf.h — the pattern as a PDF at exactly 1:1, tiled on paper.
//
// Contract: user space is scaled by 72/25.4 pt per mm, so 1 mm on the sheet is 1 mm printed
// (at "actual size"). A sheet is printed only up to 5 mm right of its rightmost cutting line
// (the unused fabric width needs no paper). Each sheet (the layout's, or with one_piece_per_page one sheet per
// printed piece) is cut into tiles of (paper − 2·margin) that overlap their neighbours by
// overlap_mm; a page shows one tile inside a thin frame, with its label ("sheet s · row r ·
// column c · page n of N") in the top margin, and alignment marks: a cross and a dashed glue
// line at the middle of every overlap strip, at the same sheet position on both pages.
// The first page starts with a 50 mm test square (solid black, top left of the first tile,
// 10 mm from the tile's corner) in a 70 mm band above the first sheet, labelled "50 mm".
// Paper sizes (portrait): A4 210 × 297, Letter 215.9 × 279.4, A3 297 × 420, or custom.
// Throws InvalidInput if the margins and overlap leave no room; IoError naming the path.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/layout.h"
#include "core/pattern/pattern_sheet.h"

namespace easytoy {

enum class Paper { A4, Letter, A3, Custom };

//! "A4", "Letter", "A3" (case-insensitive) -> Paper; throws InvalidInput naming the text.
Paper parse_paper(const std::string& text);

struct PdfOptions {
    Paper paper = Paper::A4;
    double width_mm = 0, height_mm = 0;  //!< for Paper::Custom
    double margin_mm = 10;               //!< unprinted border of each page
    double overlap_mm = 10;              //!< shared strip between neighbouring tiles
    bool one_piece_per_page = false;
    bool test_square = true;
};

//! Portrait paper size (width, height) in mm.
Vec2 paper_size_mm(const PdfOptions& options);

//! Narrows every sheet with pieces to 5 mm right of its rightmost cutting line.
void trim_to_pieces(std::vector<Sheet>& sheets);

//! Pages the sheets need under `options` (after trim_to_pieces).
int pdf_page_count(const std::vector<Sheet>& sheets, const PdfOptions& options);

std::string pattern_pdf(const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& options = {});
void write_pattern_pdf(const std::string& path, const std::vector<PatternPiece>& pieces, const Layout& layout,
                       const PdfOptions& options = {});

}  // namespace easytoy
