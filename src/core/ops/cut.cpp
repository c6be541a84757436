#include "core/ops/cut.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/curve/stroke_loops.h"
#include "core/mesh/validate.h"
#include "core/ops/band.h"
#include "core/ops/boolean.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"

namespace easytoy {

CutKeep parse_cut_keep(const std::string& text) {
    if (text == "right") return CutKeep::Right;
    if (text == "left") return CutKeep::Left;
    if (text == "larger") return CutKeep::Larger;
    if (text == "both") return CutKeep::Both;
    throw InvalidInput("keep must be \"right\", \"left\", \"larger\" or \"both\", not \"" + text + "\"");
}

std::string to_string(CutKeep keep) {
    switch (keep) {
        case CutKeep::Right: return "right";
        case CutKeep::Left: return "left";
        case CutKeep::Larger: return "larger";
        case CutKeep::Both: return "both";
    }
    return "right";
}

namespace {

struct Rect {
    double x0, y0, x1, y1;
    bool contains(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// Where the segment from p (inside r) to q (outside) leaves r.
Vec2 exit_point(const Rect& r, Vec2 p, Vec2 q) {
    double t = 1;
    const Vec2 d = q - p;
    if (d.x > 0) t = std::min(t, (r.x1 - p.x) / d.x);
    if (d.x < 0) t = std::min(t, (r.x0 - p.x) / d.x);
    if (d.y > 0) t = std::min(t, (r.y1 - p.y) / d.y);
    if (d.y < 0) t = std::min(t, (r.y0 - p.y) / d.y);
    Vec2 x = p + t * d;
    // Put it exactly on the side it reached, so the boundary walk below classifies it.
    auto snap = [](double& v, double a, double b) {
        if (std::abs(v - a) < 1e-9 * (1 + std::abs(a))) v = a;
        if (std::abs(v - b) < 1e-9 * (1 + std::abs(b))) v = b;
    };
    snap(x.x, r.x0, r.x1);
    snap(x.y, r.y0, r.y1);
    return x;
}

// Perimeter coordinate of a point on the rectangle's boundary, walking clockwise from the
// top-left corner: top edge, right edge, bottom edge, left edge.
double perimeter_coordinate(const Rect& r, Vec2 p) {
    const double w = r.x1 - r.x0, h = r.y1 - r.y0;
    if (p.y == r.y1) return p.x - r.x0;
    if (p.x == r.x1) return w + (r.y1 - p.y);
    if (p.y == r.y0) return w + h + (r.x1 - p.x);
    return 2 * w + h + (p.y - r.y0);
}

// Drops vertices where the polygon goes straight on (or back), so no ear is degenerate.
std::vector<Vec2> drop_collinear(std::vector<Vec2> poly, double scale) {
    bool changed = true;
    while (changed && poly.size() > 3) {
        changed = false;
        for (std::size_t i = 0; i < poly.size() && poly.size() > 3; ++i) {
            const Vec2 a = poly[(i + poly.size() - 1) % poly.size()], b = poly[i], c = poly[(i + 1) % poly.size()];
            if (std::abs(cross(b - a, c - b)) <= 1e-12 * scale * scale || norm(b - a) <= 1e-9 * scale) {
                poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
            }
        }
    }
    return poly;
}

// Ear clipping of a simple counter-clockwise polygon. O(n²), n is a stroke's points plus four.
std::vector<std::array<std::uint32_t, 3>> triangulate(const std::vector<Vec2>& poly) {
    std::vector<std::uint32_t> ring(poly.size());
    for (std::uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
    std::vector<std::array<std::uint32_t, 3>> out;
    auto inside = [](Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
        return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
    };
    while (ring.size() > 3) {
        bool clipped = false;
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const std::uint32_t ia = ring[(i + ring.size() - 1) % ring.size()], ib = ring[i],
                                ic = ring[(i + 1) % ring.size()];
            const Vec2 a = poly[ia], b = poly[ib], c = poly[ic];
            if (!(cross(b - a, c - b) > 0)) continue;
            bool blocked = false;
            for (std::uint32_t j : ring)
                if (j != ia && j != ib && j != ic && inside(poly[j], a, b, c)) {
                    blocked = true;
                    break;
                }
            if (blocked) continue;
            out.push_back({ia, ib, ic});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
            break;
        }
        if (!clipped) throw InvalidInput("the cut stroke turns too sharply to make a cutting surface: draw it smoother");
    }
    out.push_back({ring[0], ring[1], ring[2]});
    return out;
}

// The region right of the stroke, inside `r` (which contains the object's silhouette and the
// stroke), as a clockwise polygon; the stroke's end segments are extended to r's border.
std::vector<Vec2> right_region(const std::vector<Vec2>& stroke, const Rect& r) {
    const double diag = std::hypot(r.x1 - r.x0, r.y1 - r.y0);
    const Vec2 d0 = stroke[1] - stroke[0], d1 = stroke.back() - stroke[stroke.size() - 2];
    const Vec2 far0 = stroke[0] - (2 * diag / norm(d0)) * d0;
    const Vec2 far1 = stroke.back() + (2 * diag / norm(d1)) * d1;
    const Vec2 x0 = exit_point(r, stroke[0], far0), x1 = exit_point(r, stroke.back(), far1);
    std::vector<Vec2> poly;
    poly.push_back(x0);
    for (Vec2 p : stroke)
        if (norm(p - poly.back()) > 1e-9 * diag) poly.push_back(p);
    if (norm(x1 - poly.back()) > 1e-9 * diag) poly.push_back(x1);
    // Walk the border clockwise from x1 back to x0, taking the corners passed.
    const double w = r.x1 - r.x0, h = r.y1 - r.y0, perimeter = 2 * (w + h);
    const Vec2 corners[4] = {{r.x1, r.y1}, {r.x1, r.y0}, {r.x0, r.y0}, {r.x0, r.y1}};
    const double corner_s[4] = {w, w + h, 2 * w + h, 0};
    const double s1 = perimeter_coordinate(r, x1);
    double s0 = perimeter_coordinate(r, x0);
    if (s0 <= s1) s0 += perimeter;
    if (s0 - s1 >= perimeter - 1e-9 * diag)
        throw InvalidInput("the cut stroke starts and ends at the same place: draw it across the object");
    std::vector<std::pair<double, Vec2>> passed;
    for (int k = 0; k < 4; ++k)
        for (double s : {corner_s[k], corner_s[k] + perimeter})
            if (s > s1 && s < s0) passed.emplace_back(s, corners[k]);
    std::sort(passed.begin(), passed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [s, c] : passed) poly.push_back(c);
    return poly;
}

// The prism over `region` (clockwise, view plane) from depth w0 to w1, as a closed outward solid.
Mesh prism(std::vector<Vec2> region, double w0, double w1) {
    std::reverse(region.begin(), region.end());  // counter-clockwise
    const auto n = static_cast<std::uint32_t>(region.size());
    TriangleSoup s;
    for (Vec2 p : region) s.vertices.push_back({p.x, p.y, w0});
    for (Vec2 p : region) s.vertices.push_back({p.x, p.y, w1});
    for (const auto& t : triangulate(region)) {
        s.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});  // front, facing +w
        s.triangles.push_back({t[0], t[2], t[1]});              // back
    }
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t j = (k + 1) % n;
        s.triangles.push_back({k, j, j + n});
        s.triangles.push_back({k, j + n, k + n});
    }
    return Mesh::from_soup(s);
}

// Re-meshes the cap faces (flag "f:cap") of a side to the object's edge length.
// `progress` (may be null or empty) is polled after the re-meshing and during the check of its
// result (with 1.0: done, for the caller to scale): on a 250k-face side they take seconds.
void finish_side(Mesh& side, double edge, const Progress* progress) {
    if (side.empty()) return;
    SurfaceMesh& sm = side.surface();
    auto [cap, found] = sm.property_map<FaceId, bool>("f:cap");
    if (!found) return;
    // The cap and the ring of faces around it: the corefinement leaves slivers on both sides of
    // the curve where the cap meets the surface.
    std::vector<VertexId> cap_vertices;
    std::vector<char> seen(sm.num_vertices(), 0);
    for (FaceId f : sm.faces())
        if (cap[f])
            for (VertexId v : side.corners(f))
                if (!seen[v.idx()]) {
                    seen[v.idx()] = 1;
                    cap_vertices.push_back(v);
                }
    const std::vector<FaceId> faces = faces_around(side, cap_vertices);
    // First keeping the creases (where the cap meets the surface, and the stroke's corners)
    // sharp, so no volume is shaved off; where the slivers along the crease cannot be mended
    // that way, without (the crease is then re-meshed too, and rounded by a fraction of an edge).
    for (double crease_deg : {25.0, 0.0}) {
        Mesh remeshed = side;
        const bool swapped = remesh_patch(remeshed, faces, edge, 3, nullptr, crease_deg);
        if (progress && *progress && !(*progress)(1.0)) throw OperationCancelled();
        remeshed.compact();
        if (auto [c, has] = remeshed.surface().property_map<FaceId, bool>("f:cap"); has)
            remeshed.surface().remove_property_map(c);
        ValidateOptions vo;
        if (progress) vo.progress = *progress;
        if (swapped && validate(remeshed, vo).ok) {
            side = std::move(remeshed);
            return;
        }
    }
    sm.remove_property_map(cap);
}

}  // namespace

CutResult cut(const Mesh& mesh, const Affine& to_view, const std::vector<Vec2>& stroke_in, const CutOptions& options) {
    auto poll = [&](double f) {
        if (options.progress && !options.progress(f)) throw OperationCancelled();
    };
    poll(0);
    check_solid(mesh, options.name, {.progress = options.progress});
    poll(0.2);
    // The object in the view frame: its silhouette's box and its depth range.
    Rect r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    double wmin = std::numeric_limits<double>::infinity(), wmax = -wmin;
    for (VertexId v : mesh.surface().vertices()) {
        const Vec3 p = to_view.apply(mesh.position(v));
        r = {std::min(r.x0, p.x), std::min(r.y0, p.y), std::max(r.x1, p.x), std::max(r.y1, p.y)};
        wmin = std::min(wmin, p.z);
        wmax = std::max(wmax, p.z);
    }
    for (Vec2 p : stroke_in) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidInput("the cut stroke has a non-finite point");
        r = {std::min(r.x0, p.x), std::min(r.y0, p.y), std::max(r.x1, p.x), std::max(r.y1, p.y)};
    }
    const double size = std::max({r.x1 - r.x0, r.y1 - r.y0, wmax - wmin});
    const double margin = 1.0 + 0.05 * size;
    r = {r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin};

    std::vector<Vec2> stroke;
    for (Vec2 p : stroke_in)
        if (stroke.empty() || norm(p - stroke.back()) > 1e-6 * size) stroke.push_back(p);
    if (stroke.size() < 2) throw InvalidInput("the cut stroke needs two distinct points");

    std::vector<Vec2> region = right_region(stroke, r);
    region = drop_collinear(std::move(region), size);
    std::vector<Kernel::Point_2> pts;
    for (Vec2 p : region) pts.emplace_back(p.x, p.y);
    if (region.size() < 3 || !CGAL::is_simple_2(pts.begin(), pts.end(), Kernel()) || !(signed_area(region) < 0))
        throw InvalidInput("the cut stroke crosses itself or turns back across the object: draw one stroke across it");

    Mesh cutter = prism(region, wmin - margin, wmax + margin);
    cutter.transform(to_view.inverse());
    poll(0.25);
    SplitOptions split_options;
    split_options.progress = [&](double f) { return !options.progress || options.progress(0.25 + 0.4 * f); };
    SolidSplit split = split_by_solid(mesh, cutter, split_options);
    poll(0.65);
    if (split.inside.empty() || split.outside.empty())
        throw TopologyError("the cut stroke does not cross " + options.name +
                            " — draw it across the object's outline");
    const double edge = options.cap_edge_mm > 0 ? options.cap_edge_mm : mean_edge_length(mesh);
    CutResult result;
    result.right = std::move(split.inside);
    result.left = std::move(split.outside);
    const Progress right_progress = [&](double f) {
        return !options.progress || options.progress(0.65 + 0.05 * f);
    };
    finish_side(result.right, edge, &right_progress);
    poll(0.7);
    const Progress left_progress = [&](double f) {
        return !options.progress || options.progress(0.7 + 0.05 * f);
    };
    finish_side(result.left, edge, &left_progress);
    poll(0.75);
    result.volume_left = mesh_volume(result.left);
    result.volume_right = mesh_volume(result.right);
    for (const Mesh* side : {&result.left, &result.right}) {
        poll(side == &result.left ? 0.8 : 0.9);
        ValidateOptions vo;
        vo.progress = options.progress;
        const MeshReport rep = validate(*side, vo);
        if (!rep.ok)
            throw TopologyError("the cut leaves a side of " + options.name + " that is not a clean solid (" +
                                (rep.problems.empty() ? std::string("invalid") : rep.problems.front()) +
                                ") — draw the stroke clearly across the object");
    }
    return result;
}

}  // namespace easytoy
