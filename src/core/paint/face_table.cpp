#include "core/paint/face_table.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/util/parallel.h"

namespace easytoy {

namespace {
// Below this a range of faces is not worth a thread (util/parallel.h): ~60 ns a face.
constexpr std::size_t kMinFaces = 4096;
}  // namespace

Vec3 FaceTable::point(std::uint32_t f, Vec3 w) const {
    const auto& c = corner_[f];
    return w.x * c[0] + w.y * c[1] + w.z * c[2];
}

FaceTable::FaceTable(const Mesh& mesh) {
    const SurfaceMesh& sm = mesh.surface();
    const std::size_t n = sm.num_faces();  // includes removed faces: indices stay FaceId::idx()
    corner_.resize(n);
    vid_.resize(n);
    adjacent_.assign(n, {kNone, kNone, kNone});
    normal_.resize(n);
    centre_.resize(n);
    area_.assign(n, 0);
    radius_.assign(n, 0);
    valid_.assign(n, 0);
    vertex_count_ = sm.num_vertices();
    // Phase 1, faces split over the cores (each range writes only its faces' rows; a FaceId's
    // index is the row): geometry, neighbours, edge lengths, and each range's bounds.
    std::vector<FaceId> faces(sm.faces().begin(), sm.faces().end());
    std::vector<std::array<double, 3>> edge_length(faces.size());
    struct Bounds {
        Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    };
    std::vector<Bounds> range_bounds;
    std::mutex bounds_lock;
    parallel_ranges(faces.size(), kMinFaces, [&](std::size_t begin, std::size_t end) {
        Bounds b;
        for (std::size_t j = begin; j < end; ++j) {
            const FaceId f = faces[j];
            const std::uint32_t i = static_cast<std::uint32_t>(f.idx());
            const auto c = mesh.corners(f);
            for (int k = 0; k < 3; ++k) {
                corner_[i][static_cast<std::size_t>(k)] = mesh.position(c[static_cast<std::size_t>(k)]);
                vid_[i][static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(c[static_cast<std::size_t>(k)].idx());
            }
            const auto& p = corner_[i];
            const Vec3 cr = cross(p[1] - p[0], p[2] - p[0]);
            area_[i] = 0.5 * norm(cr);
            normal_[i] = normalized(cr);
            centre_[i] = (1.0 / 3) * (p[0] + p[1] + p[2]);
            radius_[i] = std::max({norm(p[0] - centre_[i]), norm(p[1] - centre_[i]), norm(p[2] - centre_[i])});
            valid_[i] = 1;
            for (HalfedgeId h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
                const std::uint32_t s = static_cast<std::uint32_t>(sm.source(h).idx());
                const FaceId g = sm.face(sm.opposite(h));
                for (int k = 0; k < 3; ++k)
                    if (vid_[i][static_cast<std::size_t>(k)] == s)
                        adjacent_[i][static_cast<std::size_t>(k)] = g == SurfaceMesh::null_face() ? kNone : static_cast<std::uint32_t>(g.idx());
            }
            for (int k = 0; k < 3; ++k) {
                edge_length[j][static_cast<std::size_t>(k)] = norm(p[static_cast<std::size_t>(k)] - p[static_cast<std::size_t>((k + 1) % 3)]);
                for (int a = 0; a < 3; ++a) {
                    b.lo[a] = std::min(b.lo[a], p[static_cast<std::size_t>(k)][a]);
                    b.hi[a] = std::max(b.hi[a], p[static_cast<std::size_t>(k)][a]);
                }
            }
        }
        const std::lock_guard guard(bounds_lock);
        range_bounds.push_back(b);
    });
    // Phase 2, one thread: the mean edge length summed in face order (the same bits whatever the
    // thread count; min and max do not depend on the order).
    double edge_sum = 0;
    std::size_t edge_count = 0;
    for (const auto& l : edge_length)
        for (double x : l) edge_sum += x, ++edge_count;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Bounds& b : range_bounds)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], b.lo[a]), hi[a] = std::max(hi[a], b.hi[a]);
    visits_.stamp.assign(n, 0);
    if (edge_count == 0) {
        cell_start_.assign(2, 0);
        return;
    }
    cell_ = std::max(2 * edge_sum / static_cast<double>(edge_count), 1e-6);
    // Keep the grid at most ~4 cells per face.
    for (;;) {
        for (int a = 0; a < 3; ++a) dims_[static_cast<std::size_t>(a)] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_)));
        const double cells = double(dims_[0]) * dims_[1] * dims_[2];
        if (cells <= 4.0 * static_cast<double>(n) + 64) break;
        cell_ *= 1.5;
    }
    origin_ = lo;
    auto cell_range = [&](Vec3 a, Vec3 b, std::array<int, 3>& i0, std::array<int, 3>& i1) {
        for (int k = 0; k < 3; ++k) {
            const std::size_t kk = static_cast<std::size_t>(k);
            i0[kk] = std::clamp(static_cast<int>(std::floor((a[k] - origin_[k]) / cell_)), 0, dims_[kk] - 1);
            i1[kk] = std::clamp(static_cast<int>(std::floor((b[k] - origin_[k]) / cell_)), 0, dims_[kk] - 1);
        }
    };
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(dims_[2]);
    // Phase 3, faces split over the cores: the cells each face's bounding box meets.
    std::vector<std::array<int, 6>> range(n);
    parallel_ranges(n, kMinFaces, [&](std::size_t begin, std::size_t end) {
        for (std::size_t f = begin; f < end; ++f) {
            if (!valid_[f]) continue;
            Vec3 a = corner_[f][0], b = corner_[f][0];
            for (const Vec3& p : corner_[f])
                for (int k = 0; k < 3; ++k) a[k] = std::min(a[k], p[k]), b[k] = std::max(b[k], p[k]);
            std::array<int, 3> i0, i1;
            cell_range(a, b, i0, i1);
            range[f] = {i0[0], i0[1], i0[2], i1[0], i1[1], i1[2]};
        }
    });
    // Phase 4, one thread: the grid's lists (CSR), faces ascending in each cell.
    std::vector<std::uint32_t> count(cells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t f = 0; f < n; ++f) {
            if (!valid_[f]) continue;
            const std::array<int, 6>& r = range[f];
            for (int x = r[0]; x <= r[3]; ++x)
                for (int y = r[1]; y <= r[4]; ++y)
                    for (int z = r[2]; z <= r[5]; ++z) {
                        const std::size_t c = (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(dims_[0]) + static_cast<std::size_t>(x);
                        if (pass == 0) ++count[c + 1];
                        else cell_faces_[count[c]++] = f;
                    }
        }
        if (pass == 0) {
            for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
            cell_start_ = count;
            cell_faces_.resize(count[cells]);
        }
    }
}

void FaceTable::faces_near_segment(Vec3 a, Vec3 b, double r, std::vector<std::uint32_t>& out) const {
    faces_near_segment(a, b, r, out, visits_);
}

void FaceTable::faces_near_segment(Vec3 a, Vec3 b, double r, std::vector<std::uint32_t>& out, Visits& visits) const {
    if (cell_faces_.empty()) return;
    std::vector<std::uint32_t>& stamp = visits.stamp;
    std::uint32_t& current = visits.current;
    if (stamp.size() != corner_.size()) stamp.assign(corner_.size(), 0), current = 0;
    if (++current == 0) {
        std::fill(stamp.begin(), stamp.end(), 0);
        current = 1;
    }
    std::array<int, 3> i0, i1;
    for (int k = 0; k < 3; ++k) {
        const std::size_t kk = static_cast<std::size_t>(k);
        const double lo = std::min(a[k], b[k]) - r, hi = std::max(a[k], b[k]) + r;
        i0[kk] = std::clamp(static_cast<int>(std::floor((lo - origin_[k]) / cell_)), 0, dims_[kk] - 1);
        i1[kk] = std::clamp(static_cast<int>(std::floor((hi - origin_[k]) / cell_)), 0, dims_[kk] - 1);
    }
    for (int z = i0[2]; z <= i1[2]; ++z)
        for (int y = i0[1]; y <= i1[1]; ++y)
            for (int x = i0[0]; x <= i1[0]; ++x) {
                const std::size_t c = (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(dims_[0]) + static_cast<std::size_t>(x);
                for (std::uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
                    const std::uint32_t f = cell_faces_[i];
                    if (stamp[f] == current) continue;
                    stamp[f] = current;
                    if (point_segment_distance(centre_[f], a, b) - radius_[f] <= r) out.push_back(f);
                }
            }
}

}  // namespace easytoy

namespace easytoy {
namespace {

Vec3 closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0)) return a;
    return a + (vb / denom) * ab + (vc / denom) * ac;
}

double segment_segment_distance(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2) {
    const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
    double s = 0, t = 0;
    if (a <= 1e-300 && e <= 1e-300) return norm(r);
    if (a <= 1e-300) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = dot(d1, r);
        if (e <= 1e-300) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = dot(d1, d2), denom = a * e - b * b;
            s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
            else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
        }
    }
    return norm((p1 + s * d1) - (p2 + t * d2));
}

}  // namespace

double point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) { return norm(p - closest_on_triangle(p, a, b, c)); }

double segment_triangle_distance(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
    // Crossing: the segment's ends lie on both sides of the plane and the crossing point is inside.
    const Vec3 n = cross(b - a, c - a);
    const double dp = dot(p - a, n), dq = dot(q - a, n);
    if ((dp <= 0 && dq >= 0) || (dp >= 0 && dq <= 0)) {
        if (dp != dq) {
            const Vec3 x = p + (dp / (dp - dq)) * (q - p);
            if (dot(cross(b - a, x - a), n) >= 0 && dot(cross(c - b, x - b), n) >= 0 && dot(cross(a - c, x - c), n) >= 0)
                return 0;
        }
    }
    return std::min({point_triangle_distance(p, a, b, c), point_triangle_distance(q, a, b, c),
                     segment_segment_distance(p, q, a, b), segment_segment_distance(p, q, b, c),
                     segment_segment_distance(p, q, c, a)});
}

}  // namespace easytoy
