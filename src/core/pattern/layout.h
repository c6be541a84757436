// src/core/pattern/layout.h — placing pattern pieces on fabric or pages without overlap.
//
// Contract: layout_pieces(pieces, options) places every piece to print (duplicate_of < 0, or all
// with include_duplicates) by the bounding box of its cutting line (allowance outline) plus
// `gap_mm` on every side, skyline bottom-left packing (stb_rect_pack), tallest first.
//   - Roll mode (page_length_mm == 0): one sheet `fabric_width_mm` wide and as long as needed.
//   - Page mode (page_length_mm > 0): sheets of fabric_width_mm × page_length_mm, as many as
//     needed; a piece larger than a page is refused (tile it with the PDF export instead).
// A piece is rotated by 0° or, if allow_180, by 180° — both keep the grain line parallel to the
// sheet's length; with allow_90 a piece wider than the fabric may also turn by 90°. The bounding
// box of a 180°-rotated piece has the same size, so the packer only ever uses 0° or 90°; the
// placement keeps the rotation field for callers that turn pieces themselves.
// Sheet coordinates are mm, x across the width, y along the length, y up (as the pieces).
// Throws InvalidInput naming the piece if it does not fit the width (or the page).
#pragma once
#include <vector>

#include "core/pattern/piece.h"

namespace easytoy {

//! p -> R(rotation) p + offset on sheet `sheet`.
struct Placement {
    int piece = -1;           //!< index into the pieces
    int sheet = 0;
    double rotation_deg = 0;  //!< 0, 90, 180 or 270
    Vec2 offset;
    Vec2 apply(Vec2 p) const;
    //! Rotates a direction (no offset).
    Vec2 apply_linear(Vec2 d) const;
};

struct LayoutOptions {
    double fabric_width_mm = 1500;
    double page_length_mm = 0;  //!< 0: one roll of fabric; > 0: pages of this length
    double gap_mm = 5;          //!< free space kept around every piece's cutting line
    bool allow_180 = true;
    bool allow_90 = false;
    bool include_duplicates = false;
};

struct Layout {
    std::vector<Placement> placements;  //!< one per placed piece
    double width_mm = 0;                //!< the sheet width (fabric_width_mm)
    double length_mm = 0;               //!< roll: the used length; pages: page_length_mm
    int sheets = 1;
};

Layout layout_pieces(const std::vector<PatternPiece>& pieces, const LayoutOptions& options = {});

//! Bounding box (min, max) of a point list.
std::pair<Vec2, Vec2> bounds(const std::vector<Vec2>& points);

}  // namespace easytoy
