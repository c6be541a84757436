// src/core/pattern/sim_mesh.h — the stuffed preview's own simulation mesh (issue 20): the flat
// pieces re-meshed at the preview's resolution and sewn back together, so that the simulation
// neither inherits the design's degenerate triangles nor pays for its resolution.
//
// Contract: sim_mesh(patches, flats, options) with the patches of one cut (pattern/seam_cut: disks,
// each with one boundary loop whose edges name their seam, `source_vertex` shared by the two
// sides of a seam) and their flat layouts (pattern/flatten_patches):
//  - Seams are split into stretches between corners: a cut-mesh vertex where the seams meet,
//    change, or end (a dart's tip). A closed stretch without a corner (a sphere's equator) starts
//    at its lowest vertex. Each stretch is resampled at equal 3D arc length with
//    ceil(length / edge_mm) segments; both sides take the same samples, so they are sewn point
//    for point, each side's flat point at the same place along its own flat edge.
//  - Inside each piece, points of an equilateral lattice of spacing edge_mm, at least half an
//    edge from the outline, and a constrained Delaunay triangulation (CGAL) of them with the
//    outline: no point is added on the outline.
//  - A flat point's 3D position is the design's: located in the flat piece's triangles, its
//    barycentric weights applied to their 3D corners. The rest shape of every triangle is its
//    flat corners, so the fabric is the pattern's.
//  - An outline that crosses itself once resampled (chords across a narrow notch) has the
//    stretches there resampled twice as finely, a few times, then at the pattern's own vertices.
//    A piece whose own flat outline crosses itself (its flattening folded) is re-meshed in 3D
//    instead (CGAL isotropic re-meshing inside its outline, kept at full resolution), each new
//    vertex's flat point read under its nearest design point; where such a rest triangle is
//    degenerate or turned over, usable_rest lays the design triangle flat.
// The result is closed and 2-manifold (validate_sewn_shell accepts it).
// Cost: O(patch size) to locate points through a uniform grid, plus the CDT of about
// area / (0.43 edge²) points per piece. A merged teddy at 4 mm: ~2,600 triangles from 30,000.
// \throw InvalidInput for mismatched patches and flats, a non-positive edge_mm or one that would
//        make more than 400,000 triangles, an open border, or a piece whose
//        resampled outline crosses itself (naming the piece: the preview then needs the
//        pattern's own triangles)
#pragma once
#include <array>
#include <vector>

#include "core/pattern/patch.h"
#include "core/pattern/simulate.h"

namespace easytoy {

struct SimMeshOptions {
    double edge_mm = 4;  //!< target edge length of the simulation mesh, mm
    //! A piece re-meshed in 3D (its flattening folded) gets its outline at the samples' spacing
    //! too, where that re-mesh keeps no other outline vertex and sews; else (and by default) it
    //! keeps the outline at full resolution, and so do the pieces sewn to it there. The rough
    //! preview sets it, and the full one where the full outlines make over twice the triangles
    //! asked for (doc/preview_build; the corpus elephant: 3,224 triangles instead of 6,792).
    bool coarse_folded_outlines = false;
};

SewnShell sim_mesh(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                   const SimMeshOptions& options = {});

//! A triangle's rest shape: its flat corners, or, where the flat triangle has under 1e-3 of its
//! design area or is turned over (a fold the flattening left), the design triangle laid flat,
//! so the fabric there is as designed rather than no shape at all. Where the design triangle is
//! a needle or a point too, a needle as long as its longest edge (at least 1 µm) with a height
//! of 2e-4 of that: never a rest shape validate_sewn_shell refuses.
std::array<Vec2, 3> usable_rest(const std::array<Vec3, 3>& design, const std::array<Vec2, 3>& flat);

//! The 3D area of the patches, mm² (what sim_edge_for divides into triangles).
double fabric_area_mm2(const std::vector<Patch>& patches);

//! The preview's edge length for a surface of `area_mm2`: about `triangles` equilateral
//! triangles, never finer than `min_edge_mm`.
double sim_edge_for(double area_mm2, double triangles = 2500, double min_edge_mm = 1.5);

}  // namespace easytoy
