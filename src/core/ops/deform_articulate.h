// src/core/ops/deform_articulate.h — the paper's articulate deformation (its Figure 6b).
//
// Everything happens on the projection plane: a vertex v = (x, y, z) in view coordinates
// (x, y on the screen, z the depth) moves to (R(x, y), z), R the rotation about the joint J by the
// angle the drag of the bone end B makes about J. The selected part is the side beyond the joint
// — the half-plane beyond the line through J perpendicular to the bone, restricted to the
// connected piece of the surface that the bone end lies on — or an explicit vertex selection.
// Across a band around that line the rotation angle is blended with smooth weights (vertex
// blending: w(s)·θ with a C² smoothstep w of the position s along the bone), so the surface bends
// without a crease or a tear; beyond the band the part turns rigidly.
#pragma once
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/ops/deform_normals.h"

namespace easytoy {

struct ArticulateOptions {
    //! Full width (mm, along the bone) of the blending band centred on the joint; 0 means the
    //! larger of 0.4 × the bone's length and the part's width across the bone at the joint (a
    //! narrower band folds the inner side of a thick limb).
    double band_mm = 0;
};

//! The rotation angle (radians, counter-clockwise on the screen) that moving the bone end from
//! `bone_end` to `to` makes about `joint`. 0 if either point is on the joint.
double articulate_angle(Vec2 joint, Vec2 bone_end, Vec2 to);

//! The blending weight at position s (mm along the bone from the joint) for a band of full width
//! `band`: 0 for s ≤ −band/2, 1 for s ≥ band/2, C² smoothstep between.
double articulate_weight(double s, double band);

class ArticulateSelection {
public:
    //! Precomputes the part to turn. `to_view` maps the mesh's local coordinates to view
    //! coordinates (u, v, depth); it must be invertible. `seed` is a vertex on the part beyond the
    //! joint (the one under the bone end); without it the vertex nearest to the bone end on the
    //! screen among those beyond the joint is taken. `selection`, when given, replaces the
    //! half-plane-and-connected-part rule: only its vertices move, blended across the band and
    //! faded in over one band width (geodesic) from the selection's rim, so no fold forms there.
    //! Cost: O(n) for the projection plus a breadth-first walk of the part.
    //! \throw InvalidInput when the bone is shorter than 1e-6 mm, the band is negative, no vertex
    //!        lies beyond the joint, or the selection names vertices not in the mesh
    ArticulateSelection(const Mesh& mesh, const Affine& to_view, Vec2 joint, Vec2 bone_end,
                        std::optional<VertexId> seed = std::nullopt,
                        const std::vector<VertexId>* selection = nullptr, const ArticulateOptions& options = {});

    Vec2 joint() const { return joint_; }
    Vec2 bone_end() const { return bone_end_; }
    double band() const { return band_; }
    //! The vertices that move (weight > 0), and their weights.
    const std::vector<VertexId>& vertices() const { return vertices_; }
    const std::vector<double>& weights() const { return weights_; }

    //! Rotates the part by `angle` radians about the joint (blended), starting from the original
    //! positions each time; other vertices are not written. Cost: O(k).
    void apply(Mesh& mesh, double angle) const;
    //! After apply(mesh, angle): the unit vertex normals (local coordinates, indexed by idx()) of
    //! every vertex whose normal the turn changed. Where a vertex and all its neighbours turn
    //! rigidly its normal is the original one turned (no face is visited); the others — the band
    //! and its rim — are recomputed from their faces. `normals` must hold the normals of the
    //! unmoved mesh (vertex_normals()) the first time. Cost: O(band) plus O(1) a rigid vertex.
    void update_normals(const Mesh& mesh, double angle, std::vector<Vec3>& normals) const;

private:
    // The constructor's last two phases: the weights of the part (and its fade from the rim, when
    // not empty), then which normals turn rigidly and which are recomputed.
    void weigh(const Mesh& mesh, const std::vector<VertexId>& part, Vec2 dir, const std::vector<double>& fade);
    void split_normals(const Mesh& mesh);

    Vec2 joint_, bone_end_;
    double band_ = 0;
    Affine to_view_, from_view_;
    std::vector<VertexId> vertices_;
    std::vector<double> weights_;
    std::vector<Vec3> original_view_;
    std::vector<VertexId> rigid_;          //!< weight 1 with every neighbour of weight 1
    std::vector<Vec3> rigid_normals_;      //!< their original normals (local)
    NormalPatch blended_normals_;          //!< the rest of the moving part and its one-ring
};

}  // namespace easytoy
