// src/core/ops/geodesic.h — geodesic distances on a triangle mesh, bounded to a radius.
//
// The disk deformation needs, for every click and every Up/Down press, the vertices within a
// geodesic radius r of a vertex. A global solver (CGAL's Heat_method_3 factorises a Laplacian of
// the whole mesh: 2.8 s of CPU at 100k vertices, bench/deform_bench BM_HeatMethodReference, and
// again after every deformation) costs the same for a 5 mm disk as for the whole toy; this one is a fast-marching front (Dijkstra order, with the classic triangle-unfolding
// update of Kimmel–Sethian / Novotni–Klein) that stops at r, so it only touches the disk and its
// border ring.
#pragma once
#include <span>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

//! The vertices within a geodesic radius, nearest first.
struct GeodesicDisk {
    std::vector<VertexId> vertices;  //!< distance ≤ radius, in increasing distance
    std::vector<double> distances;   //!< parallel to vertices, in mm of the world metric
};

//! Geodesic distances from `sources` (distance 0) over the surface of `mesh` placed in the world
//! by `to_world` (distances are measured in world millimetres, so a scaled object measures what
//! the user sees), for every vertex not farther than `radius` (infinity: the whole connected part).
//!
//! Accuracy: exact on flat parts of the surface when the triangles are not obtuse (the unfolded
//! virtual source is the true source there); on curved surfaces a first-order approximation of
//! the polyhedral geodesic, within a few per cent of the smooth one at the primitives' edge
//! lengths (the tests compare a sphere with the great-circle distance).
//! Cost: O(k log k) for the k vertices within the radius plus their border ring, and O(n) memory
//! for a distance array (n = vertex slots of the mesh), so a small disk on a large mesh is cheap.
//! \pre  sources are vertices of mesh; radius ≥ 0
//! \throw InvalidInput for a source that is not a vertex of the mesh or a negative/NaN radius
GeodesicDisk geodesic_disk(const Mesh& mesh, std::span<const VertexId> sources, double radius,
                           const Affine& to_world = {});
GeodesicDisk geodesic_disk(const Mesh& mesh, VertexId source, double radius, const Affine& to_world = {});

}  // namespace easytoy
