// src/core/pattern/seam_project.h — from what the user draws to a seam's path on the surface:
// a stroke on the view plane cast onto the nearest visible surface, its ends snapped onto the
// ends of existing seams (so loops close), and the silhouette seam (the front/back split of a
// plush) found from the vertex normals.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/surface_anchor.h"
#include "core/pattern/seam.h"
#include "core/view/camera.h"

namespace easytoy {

//! The stroke `points` (view-plane mm of `view`) resampled every `spacing_mm` along its length on
//! the view plane (closed: including the closing segment; open: both ends kept), each sample
//! cast along the view onto the nearest visible surface of `mesh` placed by `to_world`. Anchors
//! are object-local (faces of `mesh`, Mesh::corners barycentrics), their normals interpolated
//! from the vertex normals; repeated points are dropped. Where two consecutive surface points
//! are more than 3 spacings apart (a steep flank) the stroke is bisected until they are not; a
//! gap that does not close is a jump onto another surface behind, refused. An open stroke may
//! start and end off the object (those samples are dropped). Cost: O(n log n) for the picker,
//! O(log n) a sample.
//! \throw InvalidInput for no points, a non-positive spacing, a stroke that never touches the
//!        surface, touches it at one point only, leaves it and comes back (an open stroke)
//!        or leaves it at all (a closed one), or jumps from one surface to another, naming where
std::vector<SurfaceAnchor> project_seam(const Mesh& mesh, const Affine& to_world, const Camera& view,
                                        std::span<const Vec2> points, bool closed, double spacing_mm);

//! The existing seam ends a new stroke's ends were snapped to.
struct SeamEndSnap {
    std::optional<SurfaceAnchor> start, end;  //!< the exact anchor to use, when snapped
    int start_seam = -1, end_seam = -1;       //!< index in the seam list, or -1
};

//! Moves the first and last of `points` (view-plane mm of `view`) onto the nearest end of an
//! existing open seam whose end, projected on the view plane, lies within `snap_mm` of it (a few
//! pixels: pass pixels / pixels-per-mm). Returns the anchors of those ends: put them as the first
//! and last anchor of the projected path (attach_snapped_ends) so that the new seam starts and
//! ends exactly there even when the end is not the visible surface point. O(seams).
SeamEndSnap snap_to_seam_ends(std::vector<Vec2>& points, const std::vector<Seam>& seams, const Camera& view,
                              const Affine& to_world, double snap_mm);

//! Puts the snapped anchors at the ends of `path` (replacing the projected first/last anchor).
void attach_snapped_ends(std::vector<SurfaceAnchor>& path, const SeamEndSnap& snap);

//! The object's silhouette seen from `view` as a closed seam path: the zero set of
//! dot(vertex normal, view w axis) interpolated linearly along the edges (one anchor per crossed
//! edge, barycentric weight 0 on the face corner off that edge), the longest such loop. The loop
//! runs counter-clockwise as seen from the view. O(n).
//! \throw TopologyError if the mesh is open or has no silhouette loop from this view
std::vector<SurfaceAnchor> outline_seam(const Mesh& mesh, const Affine& to_world, const Camera& view);

}  // namespace easytoy
