// src/core/pattern/patch.h — one patch of a surface cut along its seams: the unit that is
// flattened into a sewing-pattern piece (paper: "2D Pattern Generation").
//
// Produced by pattern/seam_cut (cutting the mesh along seam curves), consumed by
// pattern/flatten and pattern/piece. A patch is an indexed triangle list of its own: vertices on
// a seam are duplicated per side, so the patch's boundary runs along the seams (and around slits
// and darts, whose two sides are both in the same patch).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

struct Patch {
    int index = 0;                                      //!< position in the patch list
    std::vector<Vec3> positions;                        //!< 3D, object-local, mm
    std::vector<std::array<std::uint32_t, 3>> triangles;  //!< outward oriented
    //! For every patch vertex, its vertex in the cut mesh (the two sides of a seam share it).
    std::vector<std::uint32_t> source_vertex;
    //! For every triangle, its face in the cut mesh.
    std::vector<std::uint32_t> source_face;
    //! Boundary loops of patch vertex indices, each oriented with the patch on its left (seen
    //! from outside). A disk has exactly one.
    std::vector<std::vector<std::uint32_t>> boundary_loops;
    //! For every boundary edge loops[l][i] -> loops[l][(i+1) % n], the seam it lies on
    //! (index into the seam list), or -1 for an open border of the surface.
    std::vector<std::vector<int>> boundary_seam;
    friend bool operator==(const Patch&, const Patch&) = default;
};

//! A patch laid flat: the sewing pattern piece's triangles (pattern/flatten).
struct FlatPatch {
    std::vector<Vec2> uv;            //!< per patch vertex, mm, in the plane of the fabric
    std::vector<double> face_strain; //!< per triangle: mean |l2D − l3D| / l3D of its edges
    double mean_edge_strain = 0;     //!< over all edges, length-weighted, as a fraction (0.013 = 1.3 %)
    double max_edge_strain = 0;
    // Report of pattern/flatten (added with it):
    bool boundary_overlaps = false;  //!< the outline crosses itself: the piece overlaps itself
    int flips_repaired = 0;          //!< flipped triangles found and repaired on the way
    int iterations = 0;              //!< ARAP iterations run
    int overlap_iterations = 0;      //!< steps of the overlap penalty (flatten_overlap.h), 0: none needed
};

}  // namespace easytoy
