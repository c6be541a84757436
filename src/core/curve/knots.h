// src/core/curve/knots.h — editing a curve's control points: knot insertion (adds a control point,
// shape unchanged), knot removal (deletes a chosen control point with the least change).
// Moving a control point is BSplineCurve::move_control_point. Every edit keeps the curve C2
// everywhere, closed curves at their join too (see bspline.h for the periodic form).
#pragma once
#include "core/curve/bspline.h"

namespace easytoy {

//! Inserts the knot u once (Boehm; NURBS Book A5.1): one more control point, three neighbours
//! move, the curve is unchanged (to rounding, ~1e-15 of its size) and keeps its parameterization.
//! Closed curves take u modulo 1. Returns the index of the new control point (the middle one of
//! the three recomputed). O(control points) for the copy, O(1) arithmetic.
//! \throw InvalidInput if the curve is empty, u is not finite, u is 0 or 1 on an open curve, or a
//!        knot already lies within 1e-9 of u (inserting it would lower the continuity below C2)
int insert_knot(BSplineCurve& curve, double u);

//! Removes control point i by removing one adjacent knot (NURBS Book A5.8's equations, solved in
//! the least-squares sense over the affected spans instead of from one side): of the (up to)
//! three knots whose removal takes out P_i, the one with the least L2 change is removed, the
//! two new control points minimise the L2 distance between the old and the new curve, and the
//! return value is the maximum distance |C_old(u) - C_new(u)| over u in mm (32 samples per
//! affected span refined by golden section: exact to rounding, not a loose bound). The other
//! control points and the parameterization stay. A point that was added by insert_knot comes out
//! again exactly (deviation ~1e-15). O(control points) for the copy, O(1) arithmetic.
//! Closed curves never lose their knot at u = 0 (so parameters keep their origin).
//! \throw InvalidInput if i is out of range, is an end of an open curve (P_0, P_n: the curve's
//!        ends), or the curve would fall below 4 (open) / 3 (closed) control points
double remove_control_point(BSplineCurve& curve, int i);

//! The deviation remove_control_point(curve, i) would report, without changing the curve.
//! \throw as remove_control_point
double removal_deviation(const BSplineCurve& curve, int i);

}  // namespace easytoy
