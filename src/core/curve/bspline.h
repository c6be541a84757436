// src/core/curve/bspline.h — the editable cubic B-spline of a sketched curve (paper: "Creating 3D
// Shapes from Planar Sketching Curves"). Units are millimetres on the sketch plane; the parameter
// domain is [0, 1] for open and closed curves alike.
//
// Open curves are clamped: knots {0,0,0,0, u4, .., un, 1,1,1,1}, control points P0..Pn, the curve
// starts at P0 and ends at Pn.
//
// Closed curves are periodic with K control points P0..P(K-1) and K spans whose breakpoints are
// 0 = t0 < t1 < .. < t(K-1) < tK = 1. Internally they are stored unclamped: K+3 control points
// P0..P(K-1), P0, P1, P2 and K+7 knots t(K-3)-1, t(K-2)-1, t(K-1)-1, t0, .., tK, 1+t1, 1+t2, 1+t3,
// which is the same infinite periodic spline seen through one period. So a closed curve is C2 at
// its join (u = 0 ~ u = 1) by construction, and stays so under every edit in this module.
//
// Interior knots are simple (strictly increasing): every curve here is C2 everywhere.
#pragma once
#include <array>
#include <span>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

//! Closest point on a curve: parameter, point and distance (mm).
struct ClosestPoint {
    double u = 0;
    Vec2 point;
    double distance = 0;
};

//! Axis-aligned bounds of a curve (exact, not of the control polygon).
struct CurveBounds {
    Vec2 min, max;
    double width() const { return max.x - min.x; }
    double height() const { return max.y - min.y; }
    //! The larger of width and height.
    double size() const { return width() > height() ? width() : height(); }
};

class BSplineCurve {
public:
    static constexpr int kDegree = 3;

    //! An empty curve (no control points). Only empty(), is_closed() and assignment are valid.
    BSplineCurve() = default;

    //! An open clamped curve. knots.size() == control_points.size() + 4, the first four knots 0,
    //! the last four 1, interior knots strictly increasing in (0, 1). O(n).
    //! \throw InvalidInput naming the problem (too few points, bad knots, non-finite values)
    static BSplineCurve open(std::vector<Vec2> control_points, std::vector<double> knots);

    //! A closed periodic curve from its K >= 3 distinct control points and K+1 breakpoints
    //! 0 = t0 < t1 < .. < tK = 1 (span i is [t_i, t_i+1]). O(K).
    //! \throw InvalidInput naming the problem
    static BSplineCurve closed(std::vector<Vec2> control_points, std::vector<double> breakpoints);

    bool empty() const { return points_.empty(); }
    bool is_closed() const { return closed_; }
    //! Number of distinct control points (K for a closed curve, n+1 for an open one).
    int control_point_count() const;
    //! \pre 0 <= i < control_point_count()
    Vec2 control_point(int i) const { return points_[static_cast<std::size_t>(i)]; }
    //! The distinct control points (a copy).
    std::vector<Vec2> control_points() const;
    //! Number of (non-empty) knot spans in [0, 1].
    int span_count() const { return empty() ? 0 : static_cast<int>(knots_.size()) - 7; }
    //! The distinct knots in [0, 1], in order: 0, interior knots, 1.
    std::vector<double> breakpoints() const;
    //! The full knot vector used for evaluation (the unclamped periodic one for closed curves).
    std::span<const double> knots() const { return knots_; }
    //! The control points matching knots() (closed: with the three wrapped ones at the end).
    std::span<const Vec2> expanded_points() const { return points_; }

    //! Moves control point i to p; the curve changes only on the 4 spans i influences and stays
    //! C2 (for a closed curve its wrapped copy moves with it). O(1).
    //! \throw InvalidInput if i is out of range or p is not finite
    void move_control_point(int i, Vec2 p);

    //! C(u). Open curves clamp u to [0, 1]; closed curves wrap u periodically, except that u = 1
    //! is evaluated on the last span (the limit from the left). O(log spans).
    //! \pre !empty()
    Vec2 point(double u) const;
    //! {C, C', C'', C'''}(u) with respect to u; entries above `order` (<= 3) are zero.
    std::array<Vec2, 4> derivatives(double u, int order = 2) const;
    //! Signed curvature cross(C', C'') / |C'|^3 (positive turning left); 0 where C' = 0.
    double curvature(double u) const;

    //! n >= 2 points at uniform parameters: open curves u = i/(n-1) (both ends included); closed
    //! curves u = i/n (the polyline closes back to the first point, which is not repeated). O(n).
    std::vector<Vec2> sample(int n) const;
    //! Points at (nearly) equal arc-length spacing, with the same end convention as sample(). O(n + spans).
    std::vector<Vec2> sample_by_length(int n) const;
    //! A polyline for drawing whose chords stay within tolerance_mm of the curve (each span is cut
    //! into at least 4 pieces, then bisected where the mid point is farther than the tolerance;
    //! at most 4096 pieces per span). Closed curves do not repeat the first point. If `params` is
    //! given it receives the parameter of every point.
    //! \pre tolerance_mm > 0
    std::vector<Vec2> polyline(double tolerance_mm = 0.05, std::vector<double>* params = nullptr) const;

    //! Arc length of the whole curve (mm), adaptive Gauss–Legendre per span, relative error ~1e-12.
    double length() const;
    //! Arc length between parameters u0 <= u1 in [0, 1].
    double length(double u0, double u1) const;
    //! The parameter at arc length s from u = 0 (s clamped to [0, length()]). O(spans) + a few
    //! Newton steps.
    double parameter_at_length(double s) const;

    //! The point of the curve closest to p: coarse sampling of every span, then Newton (NURBS Book
    //! 6.1) from the best few candidates. O(spans).
    ClosestPoint closest_point(Vec2 p) const;

    //! Exact bounds: span ends and the zeros of x'(u), y'(u) on every span. O(spans).
    CurveBounds bounds() const;

private:
    bool closed_ = false;
    std::vector<double> knots_;  // evaluation knots; closed: unclamped periodic, see above
    std::vector<Vec2> points_;   // evaluation control points; closed: K distinct + 3 wrapped

    int last_index() const { return static_cast<int>(points_.size()) - 1; }
    double wrap(double u) const;
    std::array<Vec2, 4> derivatives_in_span(int span, double u, int order) const;
    double span_length(int span, double a, double b) const;
};

//! The K+7 evaluation knots of a closed curve with breakpoints t0 = 0 < .. < tK = 1, and more
//! generally knot(i) = t_((i-3) mod K) + floor((i-3) / K) for any integer i.
double periodic_knot(std::span<const double> breakpoints, int i);

}  // namespace easytoy
