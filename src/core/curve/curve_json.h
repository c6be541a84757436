// src/core/curve/curve_json.h — JSON form of a BSplineCurve (recipes, project files, undo).
//
//   open:   {"degree": 3, "closed": false, "knots": [0,0,0,0, u4, .., 1,1,1,1],
//            "control_points": [[x, y], ..]}          (knots: control point count + 4 values)
//   closed: {"degree": 3, "closed": true, "knots": [0, t1, .., 1],
//            "control_points": [[x, y], ..]}          (knots: the K+1 periodic breakpoints)
//
// Doubles are written in nlohmann's shortest round-trip form, so to_json → dump → parse →
// from_json gives back a bit-identical curve.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include "core/curve/bspline.h"

namespace easytoy {

void to_json(nlohmann::json& j, const BSplineCurve& curve);
//! \throw InvalidInput naming the field if the JSON is not a valid curve (wrong types, degree
//!        other than 3, bad knots, too few points, non-finite numbers)
void from_json(const nlohmann::json& j, BSplineCurve& curve);

}  // namespace easytoy
