#include "core/paint/segment_index.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/paint/face_table.h"

namespace easytoy {
namespace {

constexpr std::uint32_t kLeafSize = 8;
// Relative rounding of a coordinate-sized quantity, with a wide margin (doubles round at 1e-16).
constexpr double kRounding = 1e-9;

// How far x lies outside [lo, hi].
double gap(double lo, double hi, double x) { return lo > x ? lo - x : (x > hi ? x - hi : 0.0); }

// The squared distance from p to the box [lo, hi].
double box_distance2(Vec3 p, Vec3 lo, Vec3 hi) {
    const double dx = gap(lo.x, hi.x, p.x), dy = gap(lo.y, hi.y, p.y), dz = gap(lo.z, hi.z, p.z);
    return dx * dx + dy * dy + dz * dz;
}

double largest_coordinate(Vec3 p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

}  // namespace

SegmentIndex::SegmentIndex(std::vector<Segment> segments) : segments_(std::move(segments)) {
    double largest = 1;
    for (const Segment& s : segments_) largest = std::max({largest, largest_coordinate(s.a), largest_coordinate(s.b)});
    slack_ = kRounding * largest;
    if (segments_.empty()) return;
    nodes_.reserve(2 * segments_.size() / kLeafSize + 2);
    build(0, static_cast<std::uint32_t>(segments_.size()));
}

std::uint32_t SegmentIndex::build(std::uint32_t first, std::uint32_t count) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::uint32_t i = first; i < first + count; ++i)
        for (const Vec3& p : {segments_[i].a, segments_[i].b})
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    Node node{lo, hi, first, count, 0, 0};
    if (count > kLeafSize) {
        // Median split of the midpoints along the box's longest axis.
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
        const std::uint32_t half = count / 2;
        const auto begin = segments_.begin() + first;
        std::nth_element(begin, begin + half, begin + count, [axis](const Segment& x, const Segment& y) {
            const double mx = x.a[axis] + x.b[axis], my = y.a[axis] + y.b[axis];
            return mx < my || (mx == my && x.id < y.id);
        });
        node.count = 0;
        node.left = build(first, half);
        node.right = build(first + half, count - half);
    }
    nodes_[index] = node;
    return index;
}

SegmentIndex::Nearest SegmentIndex::nearest(Vec3 p) const {
    Nearest best;
    if (nodes_.empty()) return best;
    const double slack = slack_ + kRounding * largest_coordinate(p);
    // Depth-first; the median splits keep the depth under 33, and each level leaves at most one
    // node waiting.
    std::array<std::pair<std::uint32_t, double>, 64> stack;
    std::size_t top = 0;
    stack[top++] = {0, 0.0};
    while (top > 0) {
        const auto [i, bound2] = stack[--top];
        if (best.distance < 1e300 && bound2 > (best.distance + slack) * (best.distance + slack)) continue;
        const Node& n = nodes_[i];
        if (n.count > 0) {
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
                const Segment& s = segments_[k];
                double t = 0;
                const double d = point_segment_distance(p, s.a, s.b, &t);
                if (d < best.distance || (d == best.distance && s.id < best.id)) best = {s.id, d, t};
            }
            continue;
        }
        const double bl = box_distance2(p, nodes_[n.left].lo, nodes_[n.left].hi);
        const double br = box_distance2(p, nodes_[n.right].lo, nodes_[n.right].hi);
        // The nearer child on top, so it is searched first.
        if (bl <= br) {
            stack[top++] = {n.right, br};
            stack[top++] = {n.left, bl};
        } else {
            stack[top++] = {n.left, bl};
            stack[top++] = {n.right, br};
        }
    }
    return best;
}

}  // namespace easytoy
