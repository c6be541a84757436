// src/core/ops/deform_disk.h — the paper's local disk deformation (its Figure 6a).
//
// The user picks a vertex O; every vertex within geodesic distance r of O moves along O's normal
// by magnitude · c(r'), with c(r') = ((r'/r)² − 1)² for r' ≤ r (1 at O, 0 with zero slope at the
// disk's rim, so the bump joins the surface smoothly). The sign of the magnitude comes from the
// drag on the screen: the line through O perpendicular to O's projected normal splits the screen;
// a drag into the half the normal points to extrudes, into the other half intrudes.
//
// DiskSelection holds everything a drag needs (the disk, the weights, the original positions, the
// vertices whose normals change), so each drag update only writes the disk's vertices.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/ops/deform_normals.h"

namespace easytoy {

//! The paper's falloff c(r') = ((r'/r)² − 1)² for 0 ≤ r' ≤ r; 0 beyond r.
double disk_falloff(double r_prime, double r);

//! A normal whose projection on the screen is shorter than this (it points almost straight at
//! the viewer or away) gives no usable half-plane: dragging up (+v) then extrudes.
inline constexpr double kFacingViewerProjection = 0.1;

//! The signed magnitude of a drag `drag` (view-plane mm) for a normal whose view-plane
//! projection is `normal_uv`: +|drag| when the drag points into the half-plane the normal points
//! to (dot > 0), −|drag| in the other half, 0 on the dividing line. When |normal_uv| <
//! kFacingViewerProjection the dividing line is horizontal (up extrudes).
double disk_drag_magnitude(Vec2 drag, Vec2 normal_uv);

class DiskSelection {
public:
    //! Precomputes the disk of geodesic radius `radius` (world mm) around `center` on `mesh`,
    //! placed in the world by `to_world`. Cost: the bounded geodesic front (O(k log k) for the k
    //! vertices of the disk) plus O(k) for weights and normals; independent of the mesh size.
    //! \pre  mesh is a valid 2-manifold; center is one of its vertices
    //! \throw InvalidInput for a radius that is not positive and finite, or a bad centre vertex
    DiskSelection(const Mesh& mesh, VertexId center, double radius, const Affine& to_world = {});

    VertexId center() const { return center_; }
    double radius() const { return radius_; }
    Vec3 center_world() const { return center_world_; }
    //! Unit outward normal at O, in world coordinates (angle-weighted vertex normal).
    Vec3 normal_world() const { return normal_world_; }
    //! The disk's vertices, nearest to O first; O itself is the first.
    const std::vector<VertexId>& vertices() const { return vertices_; }
    const std::vector<double>& distances() const { return distances_; }
    //! c(r') of each vertex of the disk.
    const std::vector<double>& weights() const { return weights_; }
    //! The disk and its one-ring: the vertices whose normals a drag changes.
    const std::vector<VertexId>& normal_vertices() const { return normals_.vertices(); }

    //! Moves the disk's vertices of `mesh` (the mesh the selection was made on, or a copy with
    //! the same connectivity) to original + magnitude · c(r') · n, with n O's world normal
    //! expressed in the mesh's local coordinates (so the world displacement at O is exactly
    //! `magnitude` mm). Vertices outside the disk are not written. Calling it again with another
    //! magnitude replaces the previous one (it always starts from the original positions).
    //! Cost: O(k).
    void apply(Mesh& mesh, double magnitude) const;
    //! Recomputes the unit vertex normals (local coordinates, indexed by VertexId::idx(), as
    //! vertex_normals() gives them) of normal_vertices() only. Cost: O(k).
    void update_normals(const Mesh& mesh, std::vector<Vec3>& normals) const;

private:
    VertexId center_;
    double radius_;
    Vec3 center_world_, normal_world_, direction_local_;
    std::vector<VertexId> vertices_;
    std::vector<double> distances_, weights_;
    std::vector<Vec3> original_;
    NormalPatch normals_;
};

//! The vertex of `mesh` nearest to a point on face `face` (a pick's hit, in local coordinates).
VertexId nearest_corner(const Mesh& mesh, FaceId face, Vec3 local_point);

//! Unit angle-weighted normal of one vertex (local coordinates). O(degree).
Vec3 vertex_normal(const Mesh& mesh, VertexId v);

}  // namespace easytoy
