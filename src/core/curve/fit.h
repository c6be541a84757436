// src/core/curve/fit.h — a mouse stroke (noisy, unevenly spaced samples) becomes an editable
// cubic B-spline that interpolates a few well-chosen points of it (the paper's sketching curve).
#pragma once
#include <vector>

#include "core/curve/bspline.h"
#include "core/curve/interpolate.h"  // interpolate(), for callers that already have their points
#include "core/util/geometry.h"

namespace easytoy {

//! What fit_stroke does with a closed stroke that crosses itself.
enum class SelfIntersectionPolicy {
    keep_outer,  //!< split it at its crossings and keep the loop of largest |area| (the outline)
    refuse,      //!< throw InvalidInput
};

//! Options of fit_stroke(). Lengths in mm on the sketch plane. The defaults suit mouse strokes
//! of 10–500 mm drawn with pixel jitter.
struct FitOptions {
    double min_length_mm = 5.0;        //!< shorter strokes are refused
    double min_size_mm = 2.0;          //!< strokes whose bounding box is smaller than this both ways are refused
    double min_area_mm2 = 4.0;         //!< closed strokes enclosing less area than this are refused
    double merge_distance_mm = 0.05;   //!< a sample this close to the previous kept one is dropped
    double resample_spacing_mm = 0.5;  //!< arc-length resampling step (at least 64, at most 4096 steps)
    double smoothing_mm = 0.8;         //!< Gaussian scale of the jitter filter (capped at 2% of the length)
    double max_span_mm = 25.0;         //!< on straight parts, interpolation points are about this far apart
    double max_turn_deg = 30.0;        //!< and the stroke turns about this much between two points at most
    double turn_window_mm = 8.0;       //!< turning is measured over this length, so jitter below it is ignored
    int min_points = 8;                //!< interpolation points of a densely sampled stroke: at least
    int max_points = 40;               //!< and at most (closed: also the control point count)
    double direct_spacing_mm = 4.0;    //!< see fit_stroke: sparse input is interpolated as given
    SelfIntersectionPolicy self_intersection = SelfIntersectionPolicy::keep_outer;
};

//! Fits a cubic B-spline to a stroke. O(samples), well under 1 ms for 2,000 samples.
//!
//! 1. Samples closer than merge_distance_mm to the previous kept one are dropped (closed: also a
//!    last sample that closes onto the first).
//! 2. Sparse input — at most max_points samples, on average at least direct_spacing_mm and
//!    everywhere at least a tenth of that apart (typed points, a recipe), and for a closed stroke
//!    a polygon that does not cross itself — is interpolated as given: chord-length parameters, Bessel end
//!    tangents (open) or periodic (closed). The curve passes through every sample.
//! 3. Otherwise the stroke is resampled by arc length and a Gaussian filter of scale
//!    smoothing_mm removes jitter. A closed stroke that ends past its start has the overshoot cut
//!    off (where head and tail run closest; this is not a refusal case) before its ends are
//!    joined; if it then still crosses itself (a curl, a figure eight) it is resolved per
//!    options.self_intersection (the crossing points become vertices of the kept outline, which
//!    is smoothed again). Interpolation points are
//!    placed by equidistributing  1/max_span_mm + |turning per mm| / max_turn_deg  along the
//!    stroke (turning measured over turn_window_mm), clamped to [min_points, max_points]: few on
//!    straight parts, many at corners.
//! 4. Open: the clamped interpolant {0,0,0,0,u4,..,1,1,1,1} through the points with the paper's
//!    two end-tangent conditions, C'(0) and C'(1) along the stroke's end directions with length
//!    equal to the total chord length. Closed: the periodic interpolant (C2 at the join). u = 0
//!    is at (or near, after an overshoot is cut) the first sample, or at a crossing point after
//!    crossings are resolved. The orientation is the stroke's.
//!
//! \throw InvalidInput, with the measured value and the threshold in the message, if a sample is
//!        NaN or infinite, there are fewer than 2 (open) / 3 (closed) distinct samples, the stroke
//!        is shorter than min_length_mm, its bounding box is below min_size_mm both ways, a closed
//!        stroke encloses less than min_area_mm2 (after resolving crossings), it crosses itself
//!        and the policy is refuse, or the fitted closed curve crosses itself (a stroke that
//!        nearly touches itself)
BSplineCurve fit_stroke(const std::vector<Vec2>& samples, bool closed, const FitOptions& options = {});

}  // namespace easytoy
