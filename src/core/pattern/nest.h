// src/core/pattern/nest.h — pattern pieces nested by their outlines onto pages of paper (issue 21:
// "the PDF nests the pieces on as few pages as the paper allows").
//
// Contract: nest_on_pages places every printed piece (duplicate_of < 0) by its cutting line onto
// pages of page_w × page_h mm (the printable tile of the paper), at 0, 90, 180 or 270 degrees
// (a paper piece is pinned on the fabric by its grain line, which turns with it), gap_mm apart
// and inside the page, and with first_page_box_mm > 0 a free square of that side on the first page
// (the PDF's test square: nested like a piece, its page then made the first).
// The nester is libnest2d's no-fit-polygon placer (nest_backend.h). Its NFPs are those of convex
// shapes, so a concave piece is placed by its convex hull: pieces fit together by their convex
// outlines (two triangles share a page their bounding boxes cannot), but an L does not take
// another into its corner. A piece too large for a page at every quarter turn is left out and
// listed in `too_large` (the PDF tiles it over several pages). Output: a page-mode Layout
// (width page_w, length page_h, one sheet per page, placements on their sheet) checked by
// check_nest. Cost: ~0.1-0.5 s for 10-20 pieces. Throws InvalidInput for sizes that are not
// positive; SolverError when libnest2d fails or its result does not pass check_nest.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/layout.h"
#include "core/pattern/piece.h"

namespace easytoy {

struct NestOptions {
    double page_w_mm = 190, page_h_mm = 277;  //!< A4 less 10 mm margins
    double first_page_box_mm = 0;             //!< a free square of this side on page 1 (0: none)
    double gap_mm = 3;                        //!< between cutting lines, and to the page's edge
};

struct Nesting {
    Layout layout;               //!< page mode; sheets = pages (at least 1)
    std::vector<int> too_large;  //!< printed pieces left out: larger than a page
    Vec2 box_at{-1, -1};         //!< lower-left corner of the free square on page 1 (x < 0: none)
};

Nesting nest_on_pages(const std::vector<PatternPiece>& pieces, const NestOptions& options = {});

//! The check of this stage: every placed piece's cutting line inside its page and off the free
//! square, no two on a page overlapping, every printed piece placed or too large.
//! Returns "" when good, else what is wrong and which pieces.
std::string check_nest(const std::vector<PatternPiece>& pieces, const Nesting& nesting, const NestOptions& options = {});

}  // namespace easytoy
