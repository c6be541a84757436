// src/core/ops/cut.h — the Teddy-style cut: a stroke drawn across an object's silhouette cuts it
// with the surface the stroke sweeps along the view direction. Both sides are closed with a cap on
// that surface, so each stays a closed solid (the paper's Figure 4 cuts clothes out of a copied
// body this way).
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

//! Which side survives. Left and right are as seen walking along the stroke from its first point
//! to its last on the screen (u right, v up).
enum class CutKeep { Right, Left, Larger, Both };

//! "right", "left", "larger", "both"; throws InvalidInput naming the text otherwise.
CutKeep parse_cut_keep(const std::string& text);
std::string to_string(CutKeep keep);

struct CutOptions {
    //! Target edge length of the caps in mm; 0 uses the object's mean edge length.
    double cap_edge_mm = 0;
    //! Name used in messages ("the body").
    std::string name = "the object";
    //! Called with the fraction done (also from inside the corefinement); false cancels the cut
    //! (OperationCancelled).
    Progress progress = {};
};

//! Both sides of the cut, in the mesh's coordinates; each is a closed, outward 2-manifold (it may
//! have several components when the stroke cuts several lobes off). The caps lie exactly on the
//! swept surface and are re-meshed to the object's edge length.
struct CutResult {
    Mesh left, right;
    double volume_left = 0, volume_right = 0;
};

//! Cuts `mesh` along `stroke` (view-plane points, at least 2; the first and last segments are
//! extended straight until they leave the object's silhouette, so a stroke ending inside it still
//! cuts through). `to_view` maps the mesh's coordinates to the view frame (u, v, w) with w towards
//! the viewer (inverse of view_plane_frame ∘ the object's transform).
//! Cost: one corefinement with the swept prism, O(n log n), plus re-meshing the caps.
//! \pre  mesh passes check_solid()
//! \post both sides closed solids; vol(left) + vol(right) = vol(mesh) up to the caps' re-meshing
//! \throw InvalidInput for a stroke with fewer than 2 distinct points or one that crosses itself
//! \throw TopologyError if the stroke does not cross the object (one side would be empty), only
//!        grazes it, or the object is not a solid
CutResult cut(const Mesh& mesh, const Affine& to_view, const std::vector<Vec2>& stroke, const CutOptions& options = {});

}  // namespace easytoy
