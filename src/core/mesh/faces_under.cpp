#include "core/mesh/faces_under.h"

#include <algorithm>
#include <cmath>

namespace easytoy {

std::vector<FaceId> faces_under_points(const Mesh& mesh, const Affine& to_world, const Camera& view,
                                       std::span<const Vec2> points, double margin_mm) {
    std::vector<FaceId> out;
    if (points.empty()) return out;
    double lo_u = points[0].x, hi_u = lo_u, lo_v = points[0].y, hi_v = lo_v;
    for (Vec2 p : points) lo_u = std::min(lo_u, p.x), hi_u = std::max(hi_u, p.x), lo_v = std::min(lo_v, p.y), hi_v = std::max(hi_v, p.y);
    const double margin = std::max(0.0, margin_mm);
    lo_u -= margin, hi_u += margin, lo_v -= margin, hi_v += margin;
    // The view's axes and target once (Camera::to_view rebuilds its frame every call); a world
    // point p projects to ((p − target) · u, (p − target) · v).
    const Vec3 u = view.u_axis(), v = view.v_axis(), t = view.target;
    const SurfaceMesh& sm = mesh.surface();
    std::vector<Vec2> projected(sm.num_vertices());
    for (VertexId w : sm.vertices()) {
        const Vec3 d = to_world.apply(mesh.position(w)) - t;
        projected[w.idx()] = {dot(d, u), dot(d, v)};
    }
    for (FaceId f : sm.faces()) {
        const auto c = mesh.corners(f);
        const Vec2 a = projected[c[0].idx()], b = projected[c[1].idx()], e = projected[c[2].idx()];
        if (std::max({a.x, b.x, e.x}) < lo_u || std::min({a.x, b.x, e.x}) > hi_u || std::max({a.y, b.y, e.y}) < lo_v ||
            std::min({a.y, b.y, e.y}) > hi_v)
            continue;
        out.push_back(f);
    }
    return out;
}

}  // namespace easytoy
