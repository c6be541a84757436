// src/core/util/polygon.h — closed plane polygons: signed area and containment, the one home of
// both (the sketch, inflate, cut, region, round sections, pattern pieces and label placement
// use them).
#pragma once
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

}  // namespace easytoy
