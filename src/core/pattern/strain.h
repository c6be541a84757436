// src/core/pattern/strain.h — how much a flat layout stretches its patch: edge strain, per-vertex
// strain energy (the field "Suggest cut" descends) and the heat map shown on the model and on the
// pieces (issue 9).
//
// Strain of an edge: |l2D − l3D| / l3D, as a fraction. The energy of a face is the mean of its
// edges' squared strains (a spring energy normalised by rest length, so it does not depend on
// the size of the mesh); a vertex's energy is the area-weighted mean over its faces.
#pragma once
#include <array>
#include <vector>

#include "core/pattern/patch.h"

namespace easytoy {

//! Fills flat.face_strain, mean_edge_strain (weighted by the edges' 3D lengths: how much the
//! fabric stretches, not how many µm slivers a seam cut left) and max_edge_strain from patch and
//! flat.uv.
//! Cost: O(F + V), no sort (the edges are put in buckets by their lower vertex); the per-face
//! strains and the per-edge lengths are split over the cores (util/parallel.h, ranges of 4096
//! faces / 2048 vertices at least), the sums run on one thread in the order of (lower, higher)
//! vertex, so every result is the same bits whatever the thread count. ~0.9 ms on one core for
//! 30k faces, ~0.8 ms on two (bench/strain_bench.cpp).
//! Throws InvalidInput if uv does not have one point per patch vertex.
void measure_strain(const Patch& patch, FlatPatch& flat);

//! Per patch vertex: the strain energy described above (dimensionless, >= 0).
std::vector<double> vertex_strain_energy(const Patch& patch, const FlatPatch& flat);

//! The heat colour of a strain: blue (0) → green → yellow → red (>= full_scale), linear RGB in
//! 0..1.
std::array<float, 3> strain_color(double strain, double full_scale = 0.03);

//! Per face, 3 floats (RGB 0..1) from flat.face_strain through strain_color: ready for a
//! per-face colour buffer of the model (patch.source_face) or of the piece. One thread: ~0.08 ms
//! for 30k faces, not worth a thread's start.
std::vector<float> strain_heat(const FlatPatch& flat, double full_scale = 0.03);

}  // namespace easytoy
