// src/core/doc/applique_build.h — appliqué pieces and embroidery lines from an object's paint
// (issue 24, deliverable 3), built with its pattern pieces (doc/pattern_build.h).
//
// Contract: kit_paint(object, cut, flats, pieces) reads every visible paint layer flagged for the
// kit (paint/kit_use.h) and
//   - for an appliqué fill: maps its surface loop (PaintLayer::path, object-local) through the
//     host piece's flattening: each anchor is found in the cut face it lies in (SeamCut's
//     original_face), and its barycentric weights there carry it to the flat patch's uv, then
//     PatternPiece::from_flat into the piece's coordinates. The host is the piece holding most of
//     the loop. Of the loop, the longest stretch that lands on the host in one go is kept: a
//     step between neighbours that is more than 2 × its 3D length + 1 mm long flat crosses a
//     seam inside the piece (a dart, a tube's side seam), whose sides are far apart flat. The
//     rest (on other pieces, or beyond such a seam) is put on the host's nearest border point,
//     the side next to where the loop left the host: the appliqué is cut off at the seam, with
//     a warning. The flat loop is the appliqué piece's
//     sewing line, CCW; its cutting line is the same (felt) or offset by
//     kAppliqueFabricAllowanceMm (fabric); it is printed in the layer's colour, no grain line.
//     The same loop is added to the host piece as a dashed placement guide.
//   - for an embroidery curve or stroke: maps its path the same way, split into runs per piece,
//     each added to its piece as a stitch guide.
// Host and appliqué indices are the object's own (patch order), re-indexed by build_patterns.
// Cost: O(anchors · faces per original face) plus, per anchor off the host, O(border vertices).
// check_kit_paint is the stage's check: every appliqué outline a simple loop of positive area,
// and inside its host piece's sewing line (within 0.05 mm).
#pragma once
#include <string>
#include <vector>

#include "core/doc/document.h"
#include "core/pattern/flatten.h"
#include "core/pattern/piece.h"
#include "core/pattern/seam_cut.h"

namespace easytoy {

struct KitApplique {
    std::string object, layer;
    KitUse use = KitUse::AppliqueFelt;
    Color color;
    int host = -1;              //!< the piece it is sewn onto (object's patch index; PatternSet: global)
    double flat_area_mm2 = 0;   //!< inside its flattened outline
    double allowance_mm = 0;    //!< 0 (felt) or kAppliqueFabricAllowanceMm
    PatternPiece piece;         //!< what is printed: outline, cutting line, colour, name, count
};

struct KitEmbroidery {
    std::string object, layer;
    Color color;
    double width_mm = 0;        //!< the painted width (for the thread: a satin or a back stitch)
    double length_mm = 0;       //!< along the surface path
    std::vector<int> hosts;     //!< the pieces it is stitched on (object's patch indices; PatternSet: global)
};

struct KitPaint {
    std::vector<KitApplique> appliques;
    std::vector<KitEmbroidery> embroidery;
    std::vector<std::string> warnings;
};

//! Adds the guides to `pieces` (PatternPiece::guides) and returns the appliqués and embroidery.
//! \throw InvalidInput naming the object and layer when an appliqué's loop maps to no piece
KitPaint kit_paint(const SceneObject& object, const SeamCut& cut, const std::vector<FlatPatch>& flats,
                   std::vector<PatternPiece>& pieces);

//! "" when good, else what is wrong and which appliqué.
std::string check_kit_paint(const KitPaint& kit, const std::vector<PatternPiece>& pieces);

}  // namespace easytoy
