// src/core/ops/deform_articulate_phases.h — the phases of the ArticulateSelection constructor
// (deform_articulate.h), one function each, so a test can run one and check what it promises.
// Internal: only deform_articulate.cpp and the tests include it.
//
// The constructor: the bone and band checked; the part to turn, either part_beyond_joint (the
// connected piece past the band's near edge, the band widened to width_at_joint when it is the
// default) or checked_selection; rim_fade for a selection; the weights; and the split of the
// normals into rigidly turned and recomputed ones (is_similarity decides whether any can turn).
#pragma once
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy::articulate_detail {

//! Every vertex's position along the bone on the screen, s = ((to_view · p).xy − joint) · dir,
//! mm (dir: the bone's unit direction), indexed by idx(); −∞ for removed vertex slots. O(n).
std::vector<double> along_bone(const Mesh& mesh, const Affine& to_view, Vec2 joint, Vec2 dir);

//! The part beyond the joint for a band of full width `band`: the vertices with s > −band/2 that
//! are connected (by mesh edges through such vertices) to the start vertex, the start first. The
//! start is `seed` when it is a vertex of the mesh with s > −band/2, else the one of those nearest
//! to `bone_end` on the screen. Breadth-first: O(part).
//! \throw InvalidInput when no vertex has s > −band/2
std::vector<VertexId> part_beyond_joint(const Mesh& mesh, const Affine& to_view, const std::vector<double>& s,
                                        double band, Vec2 bone_end, std::optional<VertexId> seed);

//! The width, across the bone on the screen, of the part's vertices within the band
//! (|s| ≤ band/2): max − min of ((to_view · p).xy − joint) · dir⊥; −∞ when none is. O(part).
double width_at_joint(const Mesh& mesh, const Affine& to_view, const std::vector<VertexId>& part,
                      const std::vector<double>& s, double band, Vec2 joint, Vec2 dir);

//! The explicit selection, as given. \throw InvalidInput naming the first vertex not in the mesh
std::vector<VertexId> checked_selection(const Mesh& mesh, const std::vector<VertexId>& selection);

//! For an explicit selection: per vertex (indexed by idx()), the fade-in from the selection's rim
//! (its vertices with a neighbour outside it), articulate_weight(d − band/2, band) for d the
//! geodesic distance (view millimetres) from the rim up to `band`, 1 beyond; empty when the
//! selection has no rim. O(geodesic disk of radius band about the rim).
std::vector<double> rim_fade(const Mesh& mesh, const std::vector<VertexId>& part, double band, const Affine& to_view);

//! True when the linear part L of `a` is a similarity (Lᵀ L = k I, to 1e-12 relative): a turn in
//! view coordinates is then a rigid turn in local ones too, and normals can simply be turned.
bool is_similarity(const Affine& a);

}  // namespace easytoy::articulate_detail
