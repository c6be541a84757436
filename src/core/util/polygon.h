// src/core/util/polygon.h — plane polygons and polylines: signed area and containment (the
// sketch, inflate, cut, region, round sections, pattern pieces and label placement use them), arc
// length and resampling (the curve fit, inflate, piece shapes, seams and paint strokes), the one
// home of each.
//
// Three resamplings, because the callers need three different things:
// - resample_equal_arc: a given number of points at equal arc-length steps, the curve's own
//   vertices not kept. For a fixed count of evenly spaced samples: the stroke fit's smoothing,
//   inflate's boundary (every boundary edge the same length), comparing two piece outlines point
//   by point.
// - resample_every: a point every `spacing` of arc length from the start, the last step shorter.
//   For samples at known arc lengths along a path (seams projected onto the surface).
// - subdivide_segments: every segment cut into equal parts no longer than the spacing, the
//   polyline's own vertices kept, so its corners stay sharp (paint strokes and fills).
#pragma once
#include <span>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

//! Signed area of the closed polygon (the last point joins the first; shoelace formula):
//! positive when counter-clockwise, 0 for fewer than 3 points. O(n).
double signed_area(const std::vector<Vec2>& polygon);

//! True if `p` lies inside the closed polygon by the even-odd rule (a ray crossing count), so a
//! point in a loop that a self-crossing outline winds twice is outside; a point exactly on an
//! edge may go either way. False for an empty polygon. O(n).
bool polygon_contains(const std::vector<Vec2>& polygon, Vec2 p);

//! Cumulative arc length at every vertex of the polyline (0 at the first); a closed one (the last
//! point joins the first) gets one more entry, the length back to the start, so back() is the
//! whole length either way. Empty for no points. O(n).
std::vector<double> arc_lengths(std::span<const Vec2> polyline, bool closed);

//! `count` equal arc-length steps along the polyline from its first point: an open polyline gives
//! count + 1 points, both ends included (the last is exactly its end); a closed one gives count
//! points, the start not repeated. Sample k is at arc length (length / count) · k, on the segment
//! where that falls (the earlier one at a vertex).
//! \pre count ≥ 1 and at least 2 points (a closed polyline: 3). O(n + count).
std::vector<Vec2> resample_equal_arc(std::span<const Vec2> polyline, bool closed, int count);

//! A point every `spacing` of arc length from the first point, so the last step (to an open
//! polyline's end, which is added, or back to a closed one's start) may be shorter; a closed
//! loop's last sample within 1e-3 · spacing of the start is dropped.
//! \pre spacing > 0 and at least one point. O(n + length / spacing).
std::vector<Vec2> resample_every(std::span<const Vec2> polyline, bool closed, double spacing);

//! The polyline's own vertices, and between each two every segment cut into ceil(length /
//! spacing) equal parts (zero-length segments are skipped); closed: back to, not repeating, the
//! start. \pre spacing > 0 and at least one point. O(n + length / spacing).
std::vector<Vec2> subdivide_segments(std::span<const Vec2> polyline, bool closed, double spacing);

}  // namespace easytoy
