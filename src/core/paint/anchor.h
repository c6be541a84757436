// src/core/paint/anchor.h — paint paths on the surface: projecting what the user drew onto the
// object, rebuilding a layer's path from its source, and re-anchoring paths after the geometry
// changes (paper: "3D Painting"; the paint survives every modelling operation).
//
// Anchors are object-local: `to_world` places the mesh in the world where the camera looks.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/pick.h"
#include "core/mesh/surface_anchor.h"
#include "core/paint/paint_layer.h"
#include "core/view/camera.h"

namespace easytoy {

//! Resamples the view-plane polyline `points` (closed: the last point joins the first) at about
//! `spacing_mm` and casts every sample along the view direction. Samples that miss the surface
//! are dropped (a stroke running off the silhouette is trimmed). A closed loop is oriented so
//! that the inside is on the left seen from outside (counter-clockwise in the view). Anchors are
//! object-local with the face's unit normal. `picker` must be built on (mesh, to_world).
//! Cost: O(samples · log F).
//! \throw InvalidInput if spacing_mm is not positive, the polyline has too few points, or fewer
//!        than 2 (closed: 3) samples touch the surface ("the stroke does not touch the surface")
std::vector<SurfaceAnchor> project_to_surface(const Mesh& mesh, const MeshPicker& picker, const Affine& to_world,
                                              const Camera& view, std::span<const Vec2> points, double spacing_mm,
                                              bool closed);
//! Same, building the picker over the faces under the polyline only (mesh/faces_under.h): O(F)
//! to find them plus O(k log k) for the k faces under it.
std::vector<SurfaceAnchor> project_to_surface(const Mesh& mesh, const Affine& to_world, const Camera& view,
                                              std::span<const Vec2> points, double spacing_mm, bool closed);

//! The view-plane polyline of a layer's source: a Curve's spline sampled finely (0.05 mm chord
//! tolerance), a Stroke's or Fill's points. Closed for Fill (and for a closed Curve).
std::vector<Vec2> layer_source_polyline(const PaintLayer& layer, bool* closed = nullptr);

//! Recomputes layer.path from its source with its own `view` camera (O(samples · log F) with a
//! picker on (mesh, to_world); without one, a picker over the faces under the source, as
//! project_to_surface). \throw InvalidInput as project_to_surface, naming the layer id
void rebuild_path(PaintLayer& layer, const Mesh& mesh, const MeshPicker& picker, const Affine& to_world,
                  double spacing_mm);
void rebuild_path(PaintLayer& layer, const Mesh& mesh, const Affine& to_world, double spacing_mm);

//! True if `after` has the connectivity of `before`: same counts and the same corners per face
//! (smoothing, deformation). O(F).
bool same_connectivity(const Mesh& before, const Mesh& after);

//! Re-anchors a path after `before` became `after`: with the same connectivity the face and
//! barycentric weights stay and point/normal are recomputed; otherwise every anchor moves to the
//! closest point of `after` from its stored point, and anchors that end farther than
//! max_distance_mm from where they were (cut away) are dropped. Returns how many were dropped.
//! O(n) with the same connectivity, else O(F) to find the faces within max_distance_mm of an
//! anchor (mesh/near_faces.h) and a closest-point tree over only those: an anchor farther than
//! that from every face is dropped whatever the face.
std::size_t reanchor(std::vector<SurfaceAnchor>& path, const Mesh& before, const Mesh& after, double max_distance_mm);

//! reanchor() for several paths with one tree (a merge carries all the seams of a part at once).
std::size_t reanchor_paths(std::span<std::vector<SurfaceAnchor>* const> paths, const Mesh& before, const Mesh& after,
                           double max_distance_mm);

//! Re-anchors every layer (one tree for all) and removes the layers left with fewer than 2
//! (Fill: 3) anchors. Returns how many layers were removed.
std::size_t reanchor_layers(std::vector<PaintLayer>& layers, const Mesh& before, const Mesh& after,
                            double max_distance_mm);

//! Maps every layer's path by `a` (points by a, normals by its inverse transpose), e.g. to bring
//! another object's paint into a merged object's frame, or for a mirror. A map with negative
//! determinant reverses the paths (Mesh::transform flips the faces the same way) so fill loops
//! keep the inside on their left. Faces/barycentrics are kept as they were: re-anchor afterwards
//! (reanchor with the merged or mirrored mesh) to bind the anchors to the new faces.
void transform_layers(std::vector<PaintLayer>& layers, const Affine& a);

}  // namespace easytoy
