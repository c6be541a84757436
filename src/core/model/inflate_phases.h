// src/core/model/inflate_phases.h — the phases of inflate() (inflate.h), one function each, so a
// test can run one and check what it promises. Internal: only inflate.cpp and the tests include
// it; the CGAL triangulation stays inside inflate.cpp.
//
// inflate_once() is, in order:
//   0. inflate_edge_length   check the region and the options, choose the edge length
//   1. RegionTriangulation   quality constrained Delaunay mesh of the region
//   2. section_heights       the round section's squared height at its vertices
//   3. front_and_back        the two halves as one closed mesh sharing the silhouette
//   4. remesh_silhouette_band isotropic remeshing of the steep band along the silhouette
//   5. lift_onto_section     every vertex back on z = ±r·√H
//   6. unfold_halves         free corners of faces folded over in (u, v) moved until none is
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/model/inflate.h"
#include "core/model/round_section.h"

namespace easytoy::inflate_detail {

//! Phase 0. Checks the region (at least 3 finite points a loop, within the coordinate and size
//! limits, more than 1 mm² inside, every hole inside the outline and not inside another hole) and
//! the options (positive thickness, edge_mm 0 or at least kMinEdgeMm, not more than max_faces
//! triangles expected), and returns the edge length to mesh at (options.edge_mm, or
//! default_inflate_edge). O(holes² + points). \throw InvalidInput naming what is wrong
double inflate_edge_length(const InflateRegion& region, const InflateOptions& options);

//! Phase 1. The region meshed in the (u, v) plane: every loop resampled at `edge` (equal arc
//! length steps, at least 8 a loop) and inserted as a constraint, the region refined to a quality
//! Delaunay mesh (angles ≥ ~20.7°, edges ≤ `edge`; it may split the loops' edges too), and every
//! interior edge joining two boundary vertices split (it would lie at z = 0 on both halves). Deterministic: the same region gives the
//! same triangulation in every run. Cost: O(triangles · log).
//! \throw InvalidInput when a loop encloses no area, crosses itself, or two loops cross or touch
class RegionTriangulation {
public:
    RegionTriangulation(const InflateRegion& region, double edge);
    ~RegionTriangulation();
    RegionTriangulation(const RegionTriangulation&) = delete;
    RegionTriangulation& operator=(const RegionTriangulation&) = delete;

    //! The vertices of the triangles inside the region (outline minus holes), (u, v) mm.
    const std::vector<Vec2>& vertices() const { return vertices_; }
    //! The triangles inside the region, counter-clockwise, indices into vertices().
    const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
    //! Per vertex: true when it lies on an outline or a hole (a constrained edge ends there): the
    //! loops' points, and those the refinement inserted on the loops' edges.
    const std::vector<bool>& on_boundary() const { return on_boundary_; }
    //! The loops as inserted (outline first, then the holes, each resampled; first point not
    //! repeated): the round section is built from these, not from the caller's curves.
    const std::vector<std::vector<Vec2>>& loops() const { return loops_; }
    //! True when q lies in a triangle of the region. Walks from the triangle found last (a hint
    //! kept between calls, so nearby queries are cheap); O(√triangles) worst case.
    bool contains(Vec2 q) const;

private:
    struct Cdt;
    std::unique_ptr<Cdt> cdt_;
    std::vector<Vec2> vertices_;
    std::vector<std::array<int, 3>> triangles_;
    std::vector<bool> on_boundary_;
    std::vector<std::vector<Vec2>> loops_;
};

//! Phase 2. H (the round section's squared height over the region, round_section.h) at every
//! vertex of the triangulation, 0 on the boundary: for a disc of radius R, R² − ρ². O(V · B).
std::vector<double> section_heights(const RegionTriangulation& region, const RoundSection& section);

//! Phase 3. The closed mesh of the two halves: front vertices at z = r·√h, back ones at −r·√h,
//! the boundary vertices shared at z = 0; front faces counter-clockwise seen from +z (outward).
//! O(V + F). \throw InvalidInput when the region is so thin that a triangle has all three corners
//! on the boundary and the two halves would share it (not a 2-manifold)
Mesh front_and_back(const RegionTriangulation& region, const std::vector<double>& h, double r);

//! Phase 4. Isotropic remeshing (3 iterations, target `edge`) of the faces with an edge over
//! 1.4·edge and their one-ring (the steep band along the silhouette), the silhouette edges
//! (both ends at z = 0) kept; the mesh is garbage-collected afterwards. Vertices off the band
//! keep their positions. Cost: O(band faces).
void remesh_silhouette_band(Mesh& mesh, double edge);

//! The surface z = ±r·√H over the region, that phases 5 and 6 put vertices back on.
class SectionSurface {
public:
    //! Keeps references: `region` and `section` must outlive this.
    SectionSurface(const RegionTriangulation& region, const RoundSection& section, double r)
        : region_(region), section_(section), r_(r) {}
    //! Moves v to (q, ±r·√H(q)) on its own half (the sign of its z) and returns true; a vertex at
    //! z = 0 (the silhouette) stays and gives true; when q is outside the region it stays and
    //! gives false.
    bool lift(Mesh& mesh, VertexId v, Vec2 q) const;

private:
    const RegionTriangulation& region_;
    const RoundSection& section_;
    double r_;
};

//! Phase 5. Every vertex lifted at its own (u, v) (exact, not interpolated, so the remeshed band
//! lies on the same surface as the rest). O(V · B).
void lift_onto_section(Mesh& mesh, const SectionSurface& surface);

//! Phase 6. Each half must be a graph over (u, v): a face off the silhouette whose (u, v)
//! projection is turned over (clockwise on the front, counter-clockwise on the back) gets its free
//! corners moved to the mean (u, v) of their neighbours and lifted, each move kept only when fewer
//! faces around it are folded; up to 20 passes, until none is left or a pass improves nothing.
//! Faces that are not folded are not touched.
void unfold_halves(Mesh& mesh, const SectionSurface& surface);

//! True when face f's (u, v) projection is turned over for its half (see unfold_halves).
bool folded_over(const Mesh& mesh, FaceId f);

}  // namespace easytoy::inflate_detail
