// src/core/ops/deform_box.h — the paper's bounding-box deformation (its Figure 6c): a 2D
// free-form deformation on the projection plane.
//
// Two points give an axis; the object's bounding box on the screen, oriented along that axis,
// carries a Bernstein (Bézier) lattice of nu × nv control points, nu along the axis. The default
// lattice has 4 points on each long side and 2 on each short one (degree 3 × 1), so every control
// point lies on the box's boundary as in the paper. A vertex at box coordinates (s, t) ∈ [0, 1]²
// moves on the screen by Σ B_i(s) B_j(t) (P_ij − P⁰_ij); its depth does not change. Unmoved
// control points give the identity exactly (the displacement form adds nothing). Adding a control
// point on a side is a degree elevation (the shape does not change); deleting one is a degree
// reduction (least-squares closest lower-degree lattice).
#pragma once
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

class BoxLattice {
public:
    static constexpr int kMaxPoints = 16;  //!< per direction: higher Bernstein degrees are ill-conditioned

    BoxLattice() = default;
    //! A rest lattice on the rectangle origin + s·length_u·axis_u + t·length_v·axis_v.
    //! \throw InvalidInput for sizes that are not positive, or counts outside 2..kMaxPoints
    BoxLattice(Vec2 origin, Vec2 axis_u, double length_u, double length_v, int nu, int nv);

    int nu() const { return nu_; }
    int nv() const { return nv_; }
    Vec2 origin() const { return origin_; }
    Vec2 axis_u() const { return axis_u_; }
    Vec2 axis_v() const { return {-axis_u_.y, axis_u_.x}; }
    double length_u() const { return length_u_; }
    double length_v() const { return length_v_; }

    //! Rest position of control point (i, j): on the grid i/(nu−1), j/(nv−1) of the box.
    Vec2 rest(int i, int j) const;
    //! Current position (rest + displacement).
    Vec2 point(int i, int j) const { return rest(i, j) + displacement(i, j); }
    Vec2 displacement(int i, int j) const { return d_[index(i, j)]; }
    void set_point(int i, int j, Vec2 p) { d_[index(i, j)] = p - rest(i, j); }
    bool moved() const;
    //! Index (i·nv + j) of the current control point nearest to p, and its distance.
    std::pair<int, double> nearest(Vec2 p) const;
    //! Smallest distance between two rest control points (for matching tolerances).
    double spacing() const;

    //! Box coordinates (s, t) of a screen point (not clamped).
    Vec2 box_coordinates(Vec2 p) const;
    //! Displacement at box coordinates (s, t).
    Vec2 displacement_at(Vec2 st) const;
    //! The deformed position of screen point p (p itself if the lattice has not moved).
    Vec2 map(Vec2 p) const { return p + displacement_at(box_coordinates(p)); }

    //! One more control point along u (u_direction) or v: degree elevation, the map is unchanged.
    //! \throw InvalidInput beyond kMaxPoints
    void elevate(bool u_direction);
    //! One fewer: the closest lattice of lower degree in the least-squares sense.
    //! \throw InvalidInput below 2
    void reduce(bool u_direction);

private:
    int index(int i, int j) const { return i * nv_ + j; }
    Vec2 origin_{}, axis_u_{1, 0};
    double length_u_ = 1, length_v_ = 1;
    int nu_ = 2, nv_ = 2;
    std::vector<Vec2> d_ = std::vector<Vec2>(4);
};

//! The Bernstein basis B_i^n(x), i = 0..n, into out (size n + 1).
void bernstein(int n, double x, double* out);

//! The box around the screen projection of `mesh` (via `to_view`, local → view coordinates)
//! oriented along axis_from → axis_to, enlarged by 4% of its longer side (at least 1 mm) on each
//! side so that the control points sit just outside the surface. nu, nv = 0 choose the default
//! (4 along the longer side, 2 along the shorter).
//! \throw InvalidInput for an axis shorter than 1e-6 mm or an empty mesh
BoxLattice make_box_lattice(const Mesh& mesh, const Affine& to_view, Vec2 axis_from, Vec2 axis_to, int nu = 0,
                            int nv = 0);

class BoxSelection {
public:
    //! Precomputes the box coordinates of every vertex of `mesh` inside the lattice's box, and
    //! their Bernstein weights for a lattice of rest's size (the vertices keep their box
    //! coordinates through a drag: only the control points move). O(n · (nu + nv)).
    BoxSelection(const Mesh& mesh, const Affine& to_view, const BoxLattice& rest);
    //! Moves every enclosed vertex by the lattice's displacement (from the original positions);
    //! an unmoved lattice writes back the original positions bit for bit. Cost: O(n · nu · nv)
    //! multiply-adds from the stored weights, split over the cores (util/parallel.h); a lattice of
    //! another size than the rest one evaluates the basis again for every vertex.
    void apply(Mesh& mesh, const BoxLattice& lattice) const;
    const std::vector<VertexId>& vertices() const { return vertices_; }

private:
    Vec3 along_u_{}, along_v_{};  //!< local-coordinate moves for one mm along the view's x and y
    int nu_ = 0, nv_ = 0;
    std::vector<VertexId> vertices_;
    std::vector<Vec3> original_local_;
    std::vector<Vec2> st_;
    std::vector<double> basis_;  //!< per vertex: B_i(s), i < nu, then B_j(t), j < nv
};

}  // namespace easytoy
