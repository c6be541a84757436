// src/core/ops/corefine_nodes.h — the corefinement's new vertices at positions that depend on
// the geometry only, so that merging or cutting the same parts gives the same bytes in every run.
//
// Why: CGAL's corefinement (merge, cut) computes each point where an edge of one surface crosses
// a face (or an edge) of the other with lazy exact arithmetic and rounds it from its interval
// approximation, whose low bits depend on the order in which the crossing was found (which end of
// the edge, which corner of the face come first), and that order follows memory addresses (ASLR).
// The same two parts then gave a union whose curve vertices differed in the last bits from run to
// run, and everything after it (the blend, the seams, the darts of the merged bunny) drifted:
// 1 run in 4 of the bunny wrote other patterns. canonical_order.h fixes the numbering; this fixes
// the positions.
//
// How: CorefineNodes records, for every crossing the corefinement reports, a point computed from
// the edge's and the face's corners sorted by position (x, then y, then z), in plain double
// arithmetic with a fixed formula, so the same crossing always gives the same bits. After the
// corefinement, snap() moves every output vertex that sits at one of CGAL's rounded crossing
// points to its recomputed point (within rounding of CGAL's: the move is ~1e-15 of the size).
// Cost: O(1) per crossing, O(V log C) for snap. No errors: a crossing whose recomputed point is
// not finite (a segment parallel to the face, which CGAL reports as coplanar) keeps CGAL's point.
#pragma once
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/geometry.h"

namespace easytoy {

//! The point where segment pq crosses the plane of triangle abc, independent of the order of p, q
//! and of a, b, c. The parameter along the segment is clamped to [0, 1]; nullopt when the segment
//! is parallel to the plane.
std::optional<Vec3> canonical_edge_face_point(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c);

//! The point where segments p1q1 and p2q2 (coplanar, crossing) meet: the midpoint of their closest
//! points, independent of the order of the segments and of their ends; nullopt when parallel.
std::optional<Vec3> canonical_edge_edge_point(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2);

//! The crossings of one corefinement and where their vertices go (see the header comment).
class CorefineNodes {
public:
    //! A crossing `node` was found: its recomputed point, if any.
    void set_point(std::size_t node, std::optional<Vec3> point);
    //! The corefinement put crossing `node` at `cgal_point` (a new vertex of either surface).
    void vertex_added(std::size_t node, Vec3 cgal_point);
    //! Moves every vertex of `mesh` at one of CGAL's crossing points to its recomputed point.
    //! Returns how many moved.
    std::size_t snap(Mesh& mesh) const;
    std::size_t crossings() const { return points_.size(); }

private:
    struct Less {
        bool operator()(const Vec3& a, const Vec3& b) const {
            return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
        }
    };
    std::vector<std::optional<Vec3>> points_;  //!< per crossing
    std::map<Vec3, Vec3, Less> moves_;         //!< CGAL's point -> recomputed point
};

}  // namespace easytoy
