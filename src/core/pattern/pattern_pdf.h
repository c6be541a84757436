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
// By default (PdfOptions::nest) the pieces are first nested by their outlines onto pages of the
// tile's size (nest.h: libnest2d), so that each piece is printed whole on one page and as few
// pages as the paper allows are used; the test square is nested with them, in a 70 mm box, on
// page 1. Pieces larger than a page are then tiled as above, each on a sheet of its own.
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
    //! Nest the pieces by their outlines onto the pages (nest.h), each whole on one page; a piece
    //! larger than a page gets a sheet of its own, tiled. Used when it takes no more pages than
    //! the layout's sheets tiled (false: always those).
    bool nest = true;
};

//! Portrait paper size (width, height) in mm.
Vec2 paper_size_mm(const PdfOptions& options);

//! Narrows every sheet with pieces to 5 mm right of its rightmost cutting line.
void trim_to_pieces(std::vector<Sheet>& sheets);

//! What pattern_pdf prints: its sheets, and where the test square goes.
struct PdfSheets {
    std::vector<Sheet> sheets;  //!< one per piece (one_piece_per_page), nested pages (nest), or the layout's
    //! Nested: the lower-left corner of the test square's 70 mm box on the first sheet (sheet
    //! mm). x < 0: the square is in a 70 mm band above the first sheet.
    Vec2 square_box{-1, -1};
};
PdfSheets pdf_sheets(const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& options);
//! Pages the sheets need under `options` (after trim_to_pieces), the test square's band above
//! the first sheet counted (it has one when test_square is on).
int pdf_page_count(const std::vector<Sheet>& sheets, const PdfOptions& options);
//! The same for pdf_sheets' result (its band only where the square is not nested).
int pdf_page_count(const PdfSheets& sheets, const PdfOptions& options);

std::string pattern_pdf(const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& options = {});
void write_pattern_pdf(const std::string& path, const std::vector<PatternPiece>& pieces, const Layout& layout,
                       const PdfOptions& options = {});

}  // namespace easytoy
