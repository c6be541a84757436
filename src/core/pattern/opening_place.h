// src/core/pattern/opening_place.h — the stretch of seam left open to turn a sewn toy right side out and
// stuff it (issue 24, "the opening"): what is saved with an object, and where it lands on the
// pieces.
//
// The model. Every closed sewn object (its pieces have no open border: every boundary edge is a
// seam) gets one opening on one of its seams: the interval [at·L − length/2, at·L + length/2] of
// that seam's sewn length L, measured along the seam's chain of cut-mesh vertices from its first
// vertex (SeamCut::seam_vertices, path order), every edge counted at its flat length on the
// pieces (the mean of its two sides): so `length` is the gap a maker sees on the paper pattern,
// on both pieces (a hemisphere's rim comes out 30 % longer flat than on the model, and so would
// an opening measured in 3D). A closed seam wraps around; on an open seam the interval must lie
// inside [0, L]. Only a seam that joins two different pieces can hold an
// opening (not a dart, whose two legs are in one piece).
//
// The default (no SeamOpening saved, or one whose seam no longer exists): on every seam between
// two pieces an opening of min(60 mm, 25 % of the seam) would fit; of those long enough to turn
// the toy through (at least kMinTurningMm, or as long as the longest seam's when none is), the
// one whose stretch is least visible from the front view wins (the viewer is on +z, world up +y):
// the window of that length, centred at a seam vertex, whose points have the lowest mean score
// s(p) = (p − c)·z / h_z + 0.5 (p − c)·y / h_y, with c the centre and h the half-extents of the
// object's world bounding box — the back first, the bottom second; a window that holds a point
// where another seam meets this one (a dart's mouth, a crossing seam, 1 mm clear of its ends)
// only when every window of the seam does; scores within 0.05 are a tie,
// won by the longer opening. So a ball cut into front and back opens at the bottom of its one
// seam, and the teddy's body in its centre back seam, not on its longest seam, the silhouette
// loop at z ≈ 0 (a published teddy pattern leaves the back open, where it is least seen).
//
// On the pieces: every piece edge on the opening's seam edges is cut at the interval's ends; the
// sewing line inside is drawn as a gap with a bar across the seam at each end, and the notches
// inside it are removed (a notch in an opening matches nothing).
//
// Cost: O(seam vertices + boundary edges) per object after the build. Errors: see the functions.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/opening.h"
#include "core/pattern/patch.h"
#include "core/pattern/seam.h"

namespace easytoy {

struct PatternPiece;  // pattern/piece.h
struct SeamCut;       // pattern/seam_cut.h

//! An opening placed on an object's pieces (the pattern report's `opening` entries).
struct PlacedOpening {
    std::string object;
    int seam = -1;            //!< index into the object's seams
    std::string seam_id;
    double at = 0.5;          //!< as used (the default's, or the saved one)
    double length_mm = 0;     //!< as used
    double seam_length_mm = 0;
    bool is_default = true;   //!< chosen by the default rule
    std::vector<int> patches; //!< the object's patches whose sewing line it opens (local indices)
    Vec3 center{};            //!< object-local, the seam point at `at`
    double width_mm = 0;      //!< the object's world x extent
    //! The warnings to show: too short to turn (under kMinTurningMm on a toy wider than
    //! kWideToyMm), or a saved opening whose seam is gone (the default was used).
    std::vector<std::string> warnings;
};

constexpr double kDefaultOpeningMm = 60;      //!< the default's upper bound
constexpr double kDefaultOpeningShare = 0.25; //!< the default's share of the seam
constexpr double kMinTurningMm = 30;          //!< shorter is hard to turn through…
constexpr double kWideToyMm = 80;             //!< …on a toy wider than this (world x extent)

//! True when no patch of the cut has an open border (every boundary edge is on a seam).
bool is_closed_sewn(const SeamCut& cut);

//! Places the opening of one object (see the contract) and applies it to its pieces: sets
//! PatternPiece::opening and removes the notches inside. `saved` is the object's SeamOpening
//! (empty seam: the default). `to_world` places object-local points in the world (the front
//! view, and the object's width for the warning: its world x extent).
//! Returns seam -1 (no opening) for an object that is not closed and has no saved opening, or
//! whose seams join no two pieces.
//! \throw InvalidInput naming the object, the seam and the field when a saved opening does not
//!        fit (at outside 0..1, length <= 0 or longer than the seam, or off an open seam's end,
//!        or on a seam that joins no two pieces)
PlacedOpening place_opening(const std::string& object, const SeamCut& cut, const std::vector<Seam>& seams,
                            const std::vector<FlatPatch>& flats, std::vector<PatternPiece>& pieces,
                            const SeamOpening& saved, const Affine& to_world);

//! Checks an opening the `opening` op is given against the object's seams before anything is
//! built (names the step's field): seam exists, at in [0, 1], length finite and > 0.
//! \throw InvalidInput "opening: …" naming the field
void check_opening_fields(const std::string& object, const std::vector<Seam>& seams, const SeamOpening& o);

}  // namespace easytoy
