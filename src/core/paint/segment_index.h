// src/core/paint/segment_index.h — the nearest of a set of 3D segments to a point, for the paint
// field's per-texel distances (paint_field.h) where one face holds many segments of a path.
//
// A bounding-box tree over the segments (median splits along the longest axis, leaves of a few
// segments), searched branch and bound, nearer child first. The answer is exactly the one a scan
// of all the segments in id order gives with point_segment_distance (face_table.h): the same
// distance, the same parameter, and on a tie the lowest id; a box is skipped only when it is
// farther than the best distance found by more than the rounding of the coordinates.
#pragma once
#include <cstdint>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

class SegmentIndex {
public:
    struct Segment {
        std::uint32_t id;  //!< the caller's name for it; ties go to the lowest
        Vec3 a, b;         //!< end points, mm
    };
    struct Nearest {
        std::uint32_t id = 0;
        double distance = 1e300;  //!< mm
        double t = 0;             //!< closest point a + t (b − a), t in [0, 1]
    };

    SegmentIndex() = default;
    //! O(n log n). Any n (none: every query answers distance 1e300).
    explicit SegmentIndex(std::vector<Segment> segments);

    //! O(log n) for a point near few of them; at worst O(n) (a point at the centre of a circle of
    //! segments is about as far from all of them).
    Nearest nearest(Vec3 p) const;

    std::size_t size() const { return segments_.size(); }

private:
    struct Node {
        Vec3 lo, hi;                 // bounding box of the node's segments
        std::uint32_t first, count;  // leaf: segments_[first, first + count); inner: count = 0
        std::uint32_t left, right;   // inner: the children
    };
    std::uint32_t build(std::uint32_t first, std::uint32_t count);

    std::vector<Segment> segments_;  // in leaf order
    std::vector<Node> nodes_;        // nodes_[0] is the root
    double slack_ = 0;               // the rounding allowed when skipping a box, mm
};

}  // namespace easytoy
