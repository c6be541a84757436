// src/core/mesh/soup_repair.h — from a triangle soup read from a file to a closed, outward Mesh.
//
// Files hold all sorts of soups: split vertices along texture seams, duplicated or degenerate
// triangles, inconsistent orientation, edges shared by three triangles, small holes, inside-out
// surfaces. repair_soup() fixes what can be fixed without guessing, says what it did in one
// warning per kind of change, and refuses the rest with TopologyError saying why.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

struct SoupRepairOptions {
    //! false: build the mesh exactly as given (Mesh::from_soup), open or not.
    bool repair = true;
    //! Fill a hole when L²/4π (L its boundary length: the largest area a minimal surface with
    //! that boundary can have) is at most this fraction of the surface area; refuse a larger one.
    double max_hole_fill_fraction = 0.05;
};

//! Builds a mesh from `soup`. With repair on, in this order, each step only when needed:
//!  1. drops triangles that use a vertex twice;
//!  2. if the triangles do not form an oriented 2-manifold as they are: merges vertices at
//!     identical positions, drops triangles that became degenerate and duplicate triangles,
//!     orients the triangles consistently and splits non-manifold vertices and edges
//!     (CGAL orient_polygon_soup);
//!  3. stitches border edges that coincide geometrically (CGAL stitch_borders) and splits any
//!     non-manifold vertex that leaves;
//!  4. fills the holes that are small enough (see max_hole_fill_fraction; at most 200 boundary
//!     edges each) with triangles of the surrounding size (CGAL triangulate_hole, exhaustive
//!     search, then refine);
//!  5. turns every closed component with negative volume outward.
//! Warnings read like "stitched 12 border edges", "reoriented 40 faces", "filled 2 holes (18
//! triangles)", "turned the surface outward". Vertices no triangle uses are dropped silently.
//! Cost: O(n) for a good mesh; O(n log n) plus hole filling (cubic in each hole's boundary size,
//! at most 200 edges) otherwise.
//! \post with repair: the mesh is closed, 2-manifold and every component has positive volume
//!       (self-intersections and geometrically degenerate triangles are not repaired)
//! \throw TopologyError with the reason: no triangles, an index out of range, a hole too large to
//!        fill safely ("the mesh has a hole too large to fill safely (boundary 230 mm, ...)"), a
//!        hole of more than 200 edges, a hole whose boundary passes twice through one position
//!        (CGAL's hole filling misreads those), a hole that cannot be filled; without repair,
//!        whatever Mesh::from_soup refuses
Mesh repair_soup(TriangleSoup soup, const SoupRepairOptions& options, std::vector<std::string>& warnings);

}  // namespace easytoy
