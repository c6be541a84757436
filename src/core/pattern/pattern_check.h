// src/core/pattern/pattern_check.h — the check functions of the pattern pipeline's stages, as
// validate() is for meshes (issue 19: "each stage's output passes a check function that the tests
// call after every stage ... names what failed and where").
//
// The stages (doc/pattern_build.cpp runs them): seams on the surface → cut (cut_along_seams:
// patches) → flatten (flatten_patches: one FlatPatch per patch) → pieces (build_pieces) → layout
// (layout_pieces: sheets). Each check takes one stage's output and says what is wrong with it, by
// the rules of a pattern that can be cut out and sewn (the corpus rules of docs/performance.md,
// the same as ../shared/tools/patcheck.py):
//   - check_patches (cut): every patch is a disk (one boundary loop, Euler characteristic 1);
//     none is a sliver: under limits.min_piece_mm2, or under limits.min_piece_fraction of all the
//     patches' area together (the object's surface).
//   - check_flats (flatten): one uv per patch vertex; no flat triangle turned over or degenerate
//     (flat area at most limits.min_flat_area_ratio of its 3D area); no edge whose flat length
//     differs from its 3D length by more than limits.max_edge_strain of it; no outline that
//     crosses itself (check_layout's sweep).
//   - check_pairs (flatten, across pieces): the two sides of every stretch of seam shared by two
//     pieces (sewing_pairs.h) have flat lengths within limits.max_pair_pct % of their mean.
//   - check_sheets (layout): every piece to print is placed once, inside its sheet's width, and
//     no two placed cutting lines (allowance outlines) overlap.
// Each problem is one line naming the piece as printed ("<object> 2", or "piece 2" without an
// object name; 1-based patch order, as PatternSet names them) and where:
// object-local 3D mm for the cut and flatten stages ("around x=…, y=…, z=… mm", util/geometry.h
// location(); `where`, when given, words a place instead: the doc layer names it on the toy, "at
// the bottom front left (around x=…)"), the seam index for pairs, the sheet for the layout. A check never throws for bad geometry (that is what it reports); it throws
// InvalidInput only when its arguments do not belong together (flats and patches of different
// counts). Cost: O(n) per stage plus O(B log B) for the outline sweep and O(P²·B) for the layout
// (P pieces, B outline points).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/pattern/layout.h"
#include "core/pattern/patch.h"
#include "core/pattern/piece.h"

namespace easytoy {

struct PatternLimits {
    double min_piece_mm2 = 100;         //!< a smaller piece is a sliver (10 × 10 mm)
    double min_piece_fraction = 0.01;   //!< … and so is one under this share of the object's area
    double max_edge_strain = 0.5;       //!< |flat − 3D| / 3D of any edge (50 %)
    double max_pair_pct = 0.5;          //!< the two sides of a stretch of seam, % of their mean
    double min_flat_area_ratio = 1e-3;  //!< a flat triangle this much smaller than in 3D is degenerate
};

struct StageCheck {
    std::string stage;                  //!< "cut", "flatten", "pairs" or "layout"
    std::vector<std::string> problems;  //!< one line each; empty when the stage's output is good
    bool ok() const { return problems.empty(); }
    //! "<stage>: <problem>; <problem>…", or "" when ok.
    std::string message() const;
};

//! Words for a place on an object (object-local mm), as the problems print it.
using PlaceText = std::function<std::string(Vec3)>;

StageCheck check_patches(const std::vector<Patch>& patches, const PatternLimits& limits = {},
                         const std::string& object = {}, const PlaceText& where = {});
StageCheck check_flats(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                       const PatternLimits& limits = {}, const std::string& object = {},
                       const PlaceText& where = {});
//! Seams are named by `seam_names` (by seam index), else default_seam_name ("A", "B"…).
StageCheck check_pairs(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                       const PatternLimits& limits = {}, const std::string& object = {},
                       const std::map<int, std::string>& seam_names = {});
StageCheck check_sheets(const std::vector<PatternPiece>& pieces, const Layout& layout);

}  // namespace easytoy
