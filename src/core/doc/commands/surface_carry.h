// src/core/doc/commands/surface_carry.h — keeps paint layers, seams and joins on an object when its
// geometry changes (architecture: "layers re-anchor (closest point) and re-bake").
//
// ReplaceObjectsCommand calls carry_surface for every object whose mesh it replaces, so any
// operation (smooth, refine, simplify, deform, curve edits…) keeps the paint without knowing it
// exists. Operations that join or mirror objects do more, with the functions below, and tell
// ReplaceObjectsCommand not to carry again.
#pragma once
#include "core/doc/document.h"

namespace easytoy {

//! How far an anchor may be from the new surface and still count as on it: farther ones were
//! cut away (1.5 % of the mesh's diagonal, at least 0.5 mm).
double carry_tolerance(const Mesh& mesh);

//! Re-anchors `after`'s paint and seams (copied from `before`, anchored on before.mesh) on
//! after.mesh, in the same local frame. Layers and seams that lose their surface are dropped.
//! O(anchors log faces) plus an AABB tree over after.mesh when the connectivity changed.
void carry_surface(const SceneObject& before, SceneObject& after);

//! Merge: `merged` (the kept object's id, frame and mesh) receives the kept object's layers and
//! seams and the other object's, brought into the kept frame by `other_to_kept`, all re-anchored
//! on merged.mesh. Clashing ids of the other's layers are renamed.
void carry_merged(const SceneObject& kept, const SceneObject& other, const Affine& other_to_kept, SceneObject& merged);

//! Symmetrize: layers and seams wholly on the kept side (signed distance ≥ 0 from the local plane
//! through `point` with normal `normal`) stay and get mirrored copies; those wholly on the other
//! side are dropped; those crossing keep their kept part. Joins on the kept side stay and get
//! mirrored copies; one across the plane becomes its kept arc closed by that arc's mirror image.
//! Returns how many joins were lost (across the plane more than twice, or off the new surface).
std::size_t carry_mirrored(const SceneObject& before, Vec3 point, Vec3 normal, SceneObject& after);

//! Merge: adds the merge's intersection loops (MergeResult::curves, in merged's local frame) to
//! merged.joins, resampled every spacing_mm and anchored on merged.mesh by closest point: the
//! blend filled the sharp crease in, by up to about half its radius, so a loop with a point
//! farther than max(blend_radius_mm, carry_tolerance) from the surface is left out. Call after
//! carry_merged. Returns how many loops were left out. O(points log faces).
std::size_t add_merge_joins(SceneObject& merged, const std::vector<std::vector<Vec3>>& curves, double blend_radius_mm,
                            double spacing_mm = 1.0);

}  // namespace easytoy
