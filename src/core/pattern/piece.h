// src/core/pattern/piece.h — sewing-pattern pieces built from flattened patches: the sewing
// line, the seam allowance (cutting line), notches, seam labels, cut count and grain line.
//
// Contract: build_pieces(patches, flats, options) returns one PatternPiece per patch, in patch
// order (so a piece maps 1:1 to its patch for selection). Coordinates are the flat uv in mm,
// y up. Requirements, each refused with an exception naming the patch:
//   - flats.size() == patches.size(), flats[i].uv.size() == patches[i].positions.size();
//   - every patch has exactly one boundary loop (disk topology, darts and slits included —
//     their two sides are both on that loop), with boundary_seam sized like it.
// If a flat patch is laid out clockwise (seen from the fabric's wrong side), the piece is
// mirrored (x -> -x) so that every outline is CCW and shows the fabric's right side up.
//
// Seam allowance: every boundary edge gets a width — options.seam_allowance_mm[seam] if set,
// else options.piece_allowance_mm[patch], else options.allowance_mm. The cutting line is the
// outer boundary of the union of the piece with, for every run of equal width, the run's
// offset as an open path with round ends (Clipper), so a uniform width gives exactly the
// round-join offset, and per-seam widths blend at run ends by the wider run's round cap.
//
// Notches: the two sides of a seam (two boundary runs carrying the same seam index, found in
// one or two patches, or the two halves of a dart folded at its tip) are aligned through
// Patch::source_vertex so that both are measured from the same seam end (for a closed seam
// loop: from the common source vertex of smallest id). Notches sit at the same flat arc length t
// on both sides: t = k·notch_spacing_mm (k ≥ 1, not closer than spacing/2 to the far end) and
// t = L/2 with L the mean of the two sides' lengths. Labels: seam label + number ("A1", "A2"…),
// numbered by t, identical on both sides.
//
// Cut count: a piece congruent to an earlier one (areas within 0.5 %, same shape within max(1 mm,
// 0.5 % of its bounding-box diagonal), same colour) is marked duplicate_of that piece, which then says "cut 2" (congruent by a rotation)
// or "cut 2, one mirrored" (congruent only by a reflection: a symmetric pair). Duplicates are
// kept in the list (1:1 with patches) but layout and exports skip them by default.
//
// Grain line: the flat image of the model's up direction (options.up, default +y): the
// area-weighted mean gradient of the height up·p over the flat piece, so the fabric's straight
// grain runs vertically on the toy. When the piece lies nearly flat to up (|mean gradient| <
// 0.3, e.g. a top cap), the grain follows the piece's main axis (largest second moment). The
// piece is then turned so that its grain line points up (+y), the way a layout on fabric and the
// pages print it: the straight grain of every piece runs along the fabric's length.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/pattern/patch.h"
#include "core/pattern/piece_guide.h"
#include "core/util/geometry.h"

namespace easytoy {

//! A match mark: a short tick on the sewing line pointing out into the allowance.
struct Notch {
    Vec2 position;    //!< on the sewing line
    Vec2 normal;      //!< unit, outward
    std::string label;
    int seam = -1;
    double arc_mm = 0;  //!< arc length from the seam end shared by both sides
};

//! Where a seam's name is written: one per boundary run of the seam.
struct SeamLabel {
    Vec2 position;    //!< inside the piece, a few mm from the sewing line
    Vec2 direction;   //!< unit tangent of the sewing line there (text baseline)
    std::string label;
    int seam = -1;
};

struct GrainLine {
    Vec2 from, to;  //!< the arrow points from `from` to `to`
};

struct PatternPiece {
    std::string name;
    int patch = 0;                          //!< Patch::index of its patch
    std::vector<Vec2> outline;              //!< sewing line, closed (no repeated point), CCW, mm
    std::vector<int> outline_seam;          //!< per edge outline[i] -> outline[i+1]: seam or -1
    std::vector<Vec2> allowance;            //!< cutting line, closed, CCW, encloses the outline
    std::vector<double> edge_allowance_mm;  //!< per outline edge, the width used
    std::vector<Notch> notches;
    std::vector<SeamLabel> seam_labels;
    int count = 1;                          //!< how many to cut
    bool mirrored_pair = false;             //!< count 2 with one of them mirrored
    int duplicate_of = -1;                  //!< index of the piece that stands for this one
    std::string count_text = "cut 1";
    GrainLine grain;
    Color color{255, 255, 255};
    bool flipped = false;                   //!< the flat patch was CW and has been mirrored
    //! Then turned by this angle (counter-clockwise, about the flat origin) so that the grain
    //! line points along +y: laid out at 0° or 180°, every piece's grain runs along the fabric.
    double turn_rad = 0;
    double area_mm2 = 0;                    //!< inside the sewing line
    //! The painted texture printed inside the piece (PatternSettings::print_texture; empty when
    //! off): per flat triangle its corners, in the outline's coordinates, and their paint colours.
    std::vector<std::array<Vec2, 3>> texture;
    std::vector<std::array<Color, 3>> texture_colors;
    //! The stretches of the sewing line left open for turning and stuffing (pattern/opening.h):
    //! each a polyline along the outline, in the outline's coordinates, from one end to the
    //! other; empty when this piece has none.
    std::vector<std::vector<Vec2>> opening;
    //! Appliqué placements and embroidery lines on this piece (pattern/piece_guide.h), in the
    //! outline's coordinates; empty when the paint has none here.
    std::vector<PieceGuide> guides;
    //! An appliqué piece (doc/applique_build.h): cut from felt or fabric in its colour, with no
    //! seams, notches or grain line; not one of the toy's patches (`patch` is -1).
    bool applique = false;

    //! A point of the flat patch (FlatPatch::uv) in the piece's coordinates: mirrored if
    //! `flipped`, then turned by `turn_rad`.
    Vec2 from_flat(Vec2 uv) const;
};

struct PieceOptions {
    double allowance_mm = 6;
    std::map<int, double> piece_allowance_mm;  //!< by patch index
    std::map<int, double> seam_allowance_mm;   //!< by seam index, wins over the piece's
    double notch_spacing_mm = 50;              //!< 0: only the midpoint notch
    std::map<int, std::string> seam_names;     //!< by seam index; default "A", "B", … "Z", "AA"…
    std::map<int, std::string> piece_names;    //!< by patch index; default "Piece N" (N from 1)
    std::map<int, Color> colors;               //!< by patch index; default white
    Vec3 up{0, 1, 0};                          //!< the model's up, for the grain line
    bool detect_duplicates = true;
};

//! Default seam label: 0 -> "A", 25 -> "Z", 26 -> "AA"…; -1 -> "".
std::string default_seam_name(int seam);

std::vector<PatternPiece> build_pieces(const std::vector<Patch>& patches,
                                       const std::vector<FlatPatch>& flats,
                                       const PieceOptions& options = {});

//! The lengths of every side of every seam (for the pattern report): per seam, one entry per
//! boundary run (a dart's single run counts as its two halves), flat and 3D lengths in mm.
struct SeamSide {
    int patch = 0;
    double flat_mm = 0, space_mm = 0;
};
struct SeamSides {
    int seam = -1;
    std::vector<SeamSide> sides;
};
std::vector<SeamSides> seam_sides(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats);

//! The label a seam gets under `options`.
std::string seam_name(const PieceOptions& options, int seam);

//! Signed area (positive when CCW) and perimeter of a closed polygon.
double polygon_area(const std::vector<Vec2>& polygon);
double polygon_perimeter(const std::vector<Vec2>& polygon);

}  // namespace easytoy
