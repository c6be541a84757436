// src/core/curve/stroke_loops.h — self-intersections of polylines, and the outer loop of a
// closed stroke that crosses itself.
#pragma once
#include <optional>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

//! A proper crossing of segments i (p_i -> p_i+1) and j (p_j -> p_j+1), i < j, at `point`.
struct SegmentCrossing {
    int i = 0, j = 0;
    Vec2 point;
};

//! Some proper crossing of two non-adjacent segments of the polyline (closed: with the segment
//! from the last point back to the first), or nothing. Segments that only touch (collinear
//! overlap, an end exactly on the other segment) do not count. Uniform grid: O(n) for the
//! polylines of strokes (O(n^2) only if all segments pile up in a few cells).
std::optional<SegmentCrossing> find_crossing(const std::vector<Vec2>& polyline, bool closed);

//! Splits a closed polygon at its crossings until none is left and returns the loop with the
//! largest |area| — the outer boundary of a stroke that overshoots its start, curls or loops.
//! The crossing points become vertices. O(n * crossings).
//! \throw InvalidInput if more than 1000 crossings are found
std::vector<Vec2> outer_loop(std::vector<Vec2> polygon);

}  // namespace easytoy
