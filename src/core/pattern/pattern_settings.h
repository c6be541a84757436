// src/core/pattern/pattern_settings.h — how a document's sewing patterns are made and printed.
// Set by the `patterns` op (docs/recipes.md) and saved in the project file.
#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "core/pattern/pattern_pdf.h"  // Paper

namespace easytoy {

//! Whether an object's paint is printed inside its pieces (the `print_texture` field: true, false
//! or "when_painted"). By default when the object is painted: a first toy's painted eyes were left
//! off its printed pieces unless a box was ticked (issue 21).
enum class PrintPaint : std::uint8_t { WhenPainted, Always, Never };

struct PatternSettings {
    double seam_allowance_mm = 6;   //!< default width outside every sewing line
    std::map<std::string, double> seam_allowance_by_seam;   //!< seam id -> width (overrides)
    std::map<std::string, double> seam_allowance_by_piece;  //!< piece name -> width (overrides)
    Paper paper = Paper::A4;
    double max_strain = 0.03;       //!< target mean edge strain of a piece (suggestions, darts)
    bool auto_darts = false;        //!< add darts until every piece is under max_strain
    double fabric_width_mm = 1500;  //!< layout width of the fabric
    bool one_piece_per_page = false;
    PrintPaint print_texture = PrintPaint::WhenPainted;  //!< the object's paint printed inside each piece
    //! Whether an object that is `painted` (or not) gets its paint printed inside its pieces.
    bool prints_paint(bool painted) const {
        return print_texture == PrintPaint::Always || (print_texture == PrintPaint::WhenPainted && painted);
    }
    friend bool operator==(const PatternSettings&, const PatternSettings&) = default;
};

inline const char* paper_name(Paper p) { return p == Paper::Letter ? "Letter" : p == Paper::A3 ? "A3" : "A4"; }

}  // namespace easytoy
