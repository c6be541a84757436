// src/core/pattern/pattern_sheet.h — what is drawn for a laid-out pattern, in sheet millimetres,
// shared by the SVG, PDF, PNG and DXF writers so that all four draw the same marks.
//
// Contract: make_sheets(pieces, layout) returns layout.sheets sheets of layout.width_mm ×
// layout.length_mm, y up, each with the pieces placed on it; piece_sheets(pieces, margin) one
// sheet per printed piece (duplicate_of < 0), just large enough for its cutting line plus
// `margin_mm`. Per piece: the sewing line (solid thin), the cutting line (solid bold), a
// light fill in its fabric colour, notches as 4 mm ticks from the sewing line outwards (never
// beyond the cutting line) with their labels just inside, seam labels, name and count text at
// the centroid, and the grain-line arrow (shaft plus a two-stroke head); and the piece's painted
// texture, when it has one (PatternSettings::print_texture), placed with it.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/pattern/layout.h"
#include "core/pattern/piece.h"

namespace easytoy {

struct SheetText {
    Vec2 at;            //!< anchor: the middle of the text's baseline
    double angle = 0;   //!< baseline direction, radians, counter-clockwise (y up)
    double size_mm = 4; //!< cap height
    std::string text;
};

struct SheetPiece {
    int piece = -1;
    std::string name;
    Color color;                 //!< the fabric colour
    std::vector<Vec2> sewing;    //!< closed
    std::vector<Vec2> cutting;   //!< closed
    //! With an opening (PatternPiece::opening): the sewing line without it, as open polylines,
    //! which the writers stroke instead of `sewing`; empty: stroke `sewing` closed.
    std::vector<std::vector<Vec2>> sewing_runs;
    //! The opening's end marks: a bar across the sewing line at each end (drawn like notches).
    std::vector<std::pair<Vec2, Vec2>> opening_marks;
    std::vector<std::pair<Vec2, Vec2>> notches;
    std::vector<std::pair<Vec2, Vec2>> grain;  //!< shaft first, then the head's two strokes
    std::vector<SheetText> texts;
    //! PatternPiece::texture placed on the sheet (empty: not printed): triangles, corner colours.
    std::vector<std::array<Vec2, 3>> texture;
    std::vector<std::array<Color, 3>> texture_colors;
    //! PatternPiece::guides placed on the sheet: appliqué placements and embroidery lines.
    std::vector<PieceGuide> guides;
};

struct Sheet {
    double width_mm = 0, height_mm = 0;
    std::vector<SheetPiece> pieces;
};

std::vector<Sheet> make_sheets(const std::vector<PatternPiece>& pieces, const Layout& layout);
//! `only`: just these pieces (indices into `pieces`), else every printed one.
std::vector<Sheet> piece_sheets(const std::vector<PatternPiece>& pieces, double margin_mm = 10,
                                const std::vector<int>* only = nullptr);

//! Colour mixed with white: t = 0 white, 1 the colour (the fills use 0.35).
Color lighten(Color c, double t);

//! Text made safe for XML.
std::string xml_escape(const std::string& text);

}  // namespace easytoy
