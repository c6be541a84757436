// src/core/pattern/label_fit.h — where a piece's name and cut count go on the sheet, so that
// they stay inside the piece and clear of its other marks (issue 19: "the labels do not fit").
//
// Contract: fit_label(outline, avoid, width, height, min_scale) looks for the largest scale s in
// [min_scale, 1] (tried in steps of 15 %) and a centre at which a width·s × height·s box, axis
// aligned (or, when that fits nowhere at that scale, turned a quarter: text up the page, which
// keeps a long narrow piece's name large), lies inside the closed polygon `outline` (its corners and edge midpoints inside, no
// outline edge crossing it) and overlaps none of the boxes in `avoid` (seam and notch labels,
// the grain text) nor the segments in `avoid_lines` (the grain arrow). Among the centres of a
// 24 × 24 grid over the outline's bounds that fit, the one farthest from the outline wins (ties:
// the nearest to the bounds' middle). When no centre fits even at min_scale, `fits` is false and
// the result is min_scale at the grid point deepest inside the piece (or the bounds' middle):
// the caller draws it there smaller than it would like, but never elsewhere. Units: sheet mm.
// Cost: O(grid · scales · (outline + avoid)), well under a millisecond for a 500-point outline.
#pragma once
#include <utility>
#include <string>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

//! Mean character width over cap height of the sans face the sheets are written in.
constexpr double kTextAdvancePerCap = 0.71;

//! An axis-aligned box on the sheet, mm.
struct LabelBox {
    Vec2 lo, hi;
};

struct LabelFit {
    Vec2 center;        //!< the box's centre
    double scale = 1;   //!< of the requested size
    bool fits = false;  //!< inside the outline and clear of everything to avoid
    bool vertical = false;  //!< written up the page (turned 90°): the box is height × width
};

LabelFit fit_label(const std::vector<Vec2>& outline, const std::vector<LabelBox>& avoid,
                   const std::vector<std::pair<Vec2, Vec2>>& avoid_lines, double width_mm, double height_mm,
                   double min_scale);

//! The part [t0, t1] (0..1 from p to q) of segment p–q inside the box; t0 > t1 when it misses.
std::pair<double, double> segment_in_box(Vec2 p, Vec2 q, const LabelBox& b);

//! The first of `spots` (baseline middles) where a text fits inside `outline` clear of `avoid`,
//! else the first spot. O(spots · (outline + avoid)).
Vec2 free_spot(const std::vector<Vec2>& outline, const std::vector<LabelBox>& avoid, const std::vector<Vec2>& spots,
               double angle, double size_mm, std::size_t chars);

//! Whether two boxes overlap (touching edges do not).
bool overlap(const LabelBox& a, const LabelBox& b);

//! The box a text of `chars` characters at cap height `size_mm` covers around the middle of its
//! baseline `at`, written horizontally or (`angle` != 0) its bounding box when turned.
LabelBox text_box(Vec2 at, double angle, double size_mm, std::size_t chars);

//! An appliqué (an eye: 6 mm) is too small to write in: its name and count go under it, on one
//! line of this cap height (mm), with its baseline this far under the lowest point of its cutting
//! line (pattern_sheet draws it there; the band of appliqués keeps room for it).
constexpr double kAppliqueLabelMm = 1.6;
constexpr double kAppliqueLabelDrop = 2.5;
//! The baseline middle of that line, for a cutting line with bounds (lo, hi).
inline Vec2 applique_label_at(Vec2 lo, Vec2 hi) { return {0.5 * (lo.x + hi.x), lo.y - kAppliqueLabelDrop}; }
//! Its text: "eye_left, cut 1 in felt".
inline std::string applique_label(const std::string& name, const std::string& count_text) {
    return name + ", " + count_text;
}
//! The box that line covers (text_box).
inline LabelBox applique_label_box(Vec2 lo, Vec2 hi, const std::string& text) {
    return text_box(applique_label_at(lo, hi), 0, kAppliqueLabelMm, text.size());
}
//! The room an appliqué with cutting-line bounds (lo, hi) and label `text` takes on a sheet: the
//! box of both. With `turns`, a square about the middle of (lo, hi) that holds both at every
//! quarter turn of the piece (the label is always written level, under it): for a nester that
//! may turn pieces.
LabelBox applique_room(Vec2 lo, Vec2 hi, const std::string& text, bool turns);

}  // namespace easytoy
