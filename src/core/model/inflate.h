// src/core/model/inflate.h — a closed planar curve becomes a round solid (the paper's
// "Creating 3D Shapes from Planar Sketching Curves").
//
// The region inside the outline (minus the holes) is triangulated with a quality constrained
// Delaunay mesh (CGAL Mesh_2). The surface is z = ±r·√H, H the round section's squared height
// (model/round_section.h: the union of the medial balls, so every part is round across its local
// width): for a disc of radius R, H = R² − ρ², so r = 1 gives a sphere and other r an ellipsoid
// with radii (1, r) in the paper's sense: wide parts come out fat, narrow ones thin. Front and
// back share the silhouette vertices, so there is no gap; the band along the silhouette, steep in
// z, is remeshed isotropically (CGAL) and put back on the surface, so there are no slivers.
// Phases: model/inflate_phases.h.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

struct InflateRegion {
    std::vector<Vec2> outer;               //!< closed polyline (first point not repeated), any orientation
    std::vector<std::vector<Vec2>> holes;  //!< closed polylines inside `outer`
};

struct InflateOptions {
    double thickness = 1.0;  //!< the paper's r: depth over half-width of the elliptic cross-section
    //! Target edge length in mm; 0 chooses √(area)/28, about 10k triangles for any region.
    double edge_mm = 0;
    std::size_t max_faces = 2'000'000;  //!< refuse hostile resolutions
    //! A draft for a live preview (the sketch tool while a control point is dragged): the band
    //! along the silhouette is not remeshed (inflate_phases.h phase 4), so its triangles keep the
    //! plane triangulation's spacing and are long and steep in 3D there; the same surface, the
    //! same silhouette, a closed valid solid, in about half the time (bench/inflate_bench). The
    //! command that ends the drag inflates in full.
    bool draft = false;
};

//! The solid in view-plane coordinates: x = u, y = v, z towards the viewer; the curve is the
//! silhouette at z = 0. Closed, outward-oriented 2-manifold (genus = number of holes).
//! \throw InvalidInput: fewer than 3 points, a degenerate or tiny region, non-finite numbers, curves
//!        that cross each other or themselves, a hole outside the outline or inside another hole,
//!        a non-positive thickness, too many faces for the edge length
//! \throw TopologyError: the remeshing keeps giving a zero-area triangle (tried with edges 3, 6
//!        and 9 % shorter before giving up); no face of the result is degenerate
Mesh inflate(const InflateRegion& region, const InflateOptions& options = {});

//! Changes the thickness of a mesh made by inflate() from r_old to r_new without re-meshing:
//! z = r·√h, so every z scales by r_new / r_old. O(vertices).
//! \throw InvalidInput if either thickness is not positive
void rescale_thickness(Mesh& mesh, double r_old, double r_new);

//! The default edge length inflate() uses for a region (√area / 28).
double default_inflate_edge(const InflateRegion& region);

}  // namespace easytoy
