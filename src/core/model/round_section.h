// src/core/model/round_section.h — the height of the paper's round cross-section over a planar
// region: across its local width, every part of an inflated shape is an ellipse of radii (1, r).
//
// Every boundary point p has a medial ball: the largest disc inside the region that touches the
// boundary at p (its centre c on the inward normal at p, its radius R the local half-width there).
// The solid is the union of these balls turned into spheres (radius R about c, in 3D), scaled by r
// in depth:
//
//     z(q) = r · √H(q),   H(q) = max over the medial balls (c, R) of R² − |q − c|²
//
// For a disc of radius R this is the sphere (r = 1) or the ellipsoid of the paper's Figure 3; for a
// strip or a long ellipse of half-width b it is a round section of depth 2·r·b (the Poisson height
// used before made it √2 times deeper); at the medial axis the slope across is zero, and where the
// half-width changes along the axis the neighbouring balls blend smoothly, so long parts have no
// ridge along their spine and round ones no dent where the axis branches.
//
// The balls are taken at every boundary vertex along its inward bisector, at every segment's
// midpoint along its normal, and at a reflex (concave) vertex along directions 10° apart across
// its cone of normals; each radius is the shrinking-ball radius (the largest disc on that ray that
// holds no other boundary vertex). So that no point is left between the discrete balls, H is at
// least d·(2R' − d), the ball of q's nearest boundary point (d its distance, R' the radius
// interpolated along the segment). Construction O(B²) for B boundary vertices; a query O(B).
#pragma once
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

class RoundSection {
public:
    //! `loops`: the region's closed boundary polylines (first point not repeated), the outline and
    //! its holes, each with at least 3 points; any orientation. The region is what lies inside the
    //! outline and outside the holes; the caller has checked that the loops are simple and nested.
    explicit RoundSection(std::vector<std::vector<Vec2>> loops);

    //! (z / r)² at q: H(q) above, ≥ 0; 0 on the boundary. q must lie in the region.
    double height_squared(Vec2 q) const;

    //! The local half-width R at boundary vertex `index` of loop `loop` (tests).
    double vertex_radius(std::size_t loop, std::size_t index) const { return radius_[loop][index]; }

private:
    struct Ball {
        Vec2 centre;
        double radius2 = 0;
    };
    std::vector<std::vector<Vec2>> loops_;
    std::vector<std::vector<double>> radius_;  //!< R at every boundary vertex, along its bisector
    std::vector<Ball> balls_;
    double extent_ = 0;  //!< the largest |coordinate| of the boundary (tolerances, "no limit")
    double shrinking_ball(Vec2 p, Vec2 n, std::size_t skip_loop, std::size_t skip_index) const;
};

}  // namespace easytoy
