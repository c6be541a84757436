// src/core/doc/pattern_build.h — from a Document's seams to laid-out sewing-pattern pieces (issue
// "2D sewing patterns"): every object with seams is cut along them into patches, each patch is
// flattened, pieces get their allowance, notches, labels, count, grain line and fabric colour
// (the paint's main colour on the patch), and all pieces are laid out on the fabric width.
// The exports (.svg/.pdf/.dxf/.png and the .json report) draw from the result.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/doc/applique_build.h"
#include "core/doc/document.h"
#include "core/util/progress.h"
#include "core/pattern/flatten.h"
#include "core/pattern/layout.h"
#include "core/pattern/opening_place.h"
#include "core/pattern/piece.h"
#include "core/pattern/seam_cut.h"

namespace easytoy {

struct ObjectPattern {
    std::string object;
    Affine transform;                  //!< the object's placement (everything here is object-local)
    SeamCut cut;                       //!< the cut mesh, its patches and their topology
    std::vector<FlatPatch> flats;      //!< per patch
    std::vector<PatternPiece> pieces;  //!< per patch (local indices)
    PieceOptions options;
    //! Where it is left open for turning (pattern/opening.h); seam -1: none (not closed).
    PlacedOpening opening;
};

struct PatternSet {
    std::vector<ObjectPattern> objects;
    //! Every object's pieces in one list (duplicate_of re-indexed), names "<object> <n>".
    std::vector<PatternPiece> pieces;
    //! For pieces[i]: the object (index into objects) and its patch.
    std::vector<std::pair<int, int>> piece_source;
    Layout layout;
    //! Every object's appliqués and embroidery lines (doc/applique_build.h), hosts re-indexed
    //! into `pieces`; their guides are on the host pieces. The appliqué pieces are printed after
    //! the toy's (printed_pieces), not laid out on its fabric.
    KitPaint kit;
};

//! What the pattern exports print: `pieces`, then the appliqué pieces (PatternPiece::applique),
//! and a layout of them all (the fabric's placements first, the appliqués in a band after it).
std::vector<PatternPiece> printed_pieces(const PatternSet& set);
Layout printed_layout(const PatternSet& set, const std::vector<PatternPiece>& printed);

//! Builds the patterns of every visible object that has seams. `progress` gets 0..1 and may
//! cancel (OperationCancelled). O(faces) per object for the cut plus the flattening.
//! \throw InvalidInput when no object has seams
//! \throw TopologyError naming the object and where a seam is needed when a patch is not a disk
PatternSet build_patterns(const Document& doc, const Progress& progress = {});
//! The same from a copy of the scene (the window builds on a worker thread from a snapshot).
PatternSet build_patterns(const std::vector<SceneObject>& objects, const PatternSettings& settings,
                          const Progress& progress = {});

//! Writes the pattern by the path's extension: .svg, .pdf (paper and one-piece-per-page from the
//! settings), .dxf, .png (preview, 4 px/mm) or .json (the pattern report).
//! \throw InvalidInput for another extension, IoError when writing fails
void write_pattern_file(const PatternSet& set, const PatternSettings& settings, const std::filesystem::path& path);

//! What write_pattern_file would write for this extension (".pdf", ".svg", ".dxf", ".png",
//! ".json"), in a sentence for the export dialog, before anything is written: for a PDF, its
//! pages and paper, that it prints at 1:1, and whether the paint is printed ("3 A4 pages at 1:1
//! (print at actual size, 100 %), 5 pieces to cut (4 printed), with the paint."). Cost: a
//! page count, no drawing. An unknown extension gets what write_pattern_file would refuse.
std::string describe_pattern_file(const PatternSet& set, const PatternSettings& settings, const std::string& extension);

//! The report of docs/recipes.md: pieces (area mm², mean and max edge strain), seams (the lengths
//! of their two sides in mm), settings, `opening` (pattern/opening_place.h) and `assembly`, the
//! sewing order (doc/sewing_order.h), and `materials`: fabric, thread, stuffing and time
//! (doc/materials.h).
nlohmann::json pattern_set_report(const PatternSet& set, const PatternSettings& settings);

}  // namespace easytoy
