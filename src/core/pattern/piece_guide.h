// src/core/pattern/piece_guide.h — a line printed inside a pattern piece that is not cut or sewn
// along (issue 24, deliverable 3): where an appliqué goes (its outline on the host piece, dashed)
// and an embroidery line (a stitch guide). In the piece's coordinates (PatternPiece::outline's),
// mm, y up; on a sheet, in sheet mm. Built by doc/applique_build.h; drawn by every writer.
#pragma once
#include <string>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

struct PieceGuide {
    enum class Kind {
        Placement,  //!< an appliqué's outline on its host: a dashed line in the appliqué's colour
        Stitch      //!< an embroidery line: a running stitch (short dashes) with a dot at each end
    };
    Kind kind = Kind::Placement;
    std::vector<Vec2> points;
    bool closed = false;  //!< Placement: a loop (no repeated point)
    Color color{0, 0, 0};
    std::string label;    //!< the paint layer's id, written beside it
};

}  // namespace easytoy
