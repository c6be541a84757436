#include "core/ops/deform_check.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/box_intersection_d.h>

#include <cstdint>

namespace easytoy {

std::vector<FaceId> faces_around(const Mesh& mesh, const std::vector<VertexId>& vertices) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<std::uint8_t> seen(sm.num_faces(), 0);
    std::vector<FaceId> out;
    for (VertexId v : vertices) {
        if (sm.is_isolated(v)) continue;
        for (FaceId f : CGAL::faces_around_target(sm.halfedge(v), sm))
            if (f != SurfaceMesh::null_face() && !seen[f.idx()]) {
                seen[f.idx()] = 1;
                out.push_back(f);
            }
    }
    return out;
}

namespace {
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, FaceId, CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;

struct Stop {};
}  // namespace

std::size_t count_moved_self_intersections(const Mesh& mesh, const std::vector<FaceId>& moved,
                                           const MovedCrossingOptions& options) {
    const std::size_t cap = options.cap;
    const Progress* progress = &options.progress;
    if (moved.empty() || cap == 0) return 0;
    const SurfaceMesh& sm = mesh.surface();
    auto box_of = [&](FaceId f) {
        const auto c = mesh.corners(f);
        return Box(sm.point(c[0]).bbox() + sm.point(c[1]).bbox() + sm.point(c[2]).bbox(), f);
    };
    std::vector<std::uint8_t> is_moved(sm.num_faces(), 0);
    std::vector<Box> moved_boxes, all_boxes;
    moved_boxes.reserve(moved.size());
    for (FaceId f : moved) {
        is_moved[f.idx()] = 1;
        moved_boxes.push_back(box_of(f));
    }
    all_boxes.reserve(sm.number_of_faces());
    for (FaceId f : sm.faces()) all_boxes.push_back(box_of(f));
    std::vector<const Box*> a, b;
    for (const Box& x : moved_boxes) a.push_back(&x);
    for (const Box& x : all_boxes) b.push_back(&x);

    const Kernel gt;
    const auto vpm = get(CGAL::vertex_point, sm);
    const auto seg = gt.construct_segment_3_object();
    const auto tri = gt.construct_triangle_3_object();
    const auto inter = gt.do_intersect_3_object();
    std::size_t count = 0, pairs = 0;
    auto callback = [&](const Box* p, const Box* q) {
        if ((++pairs & 4095) == 0 && progress && *progress && !(*progress)(1.0)) throw OperationCancelled();
        const FaceId f = p->info(), g = q->info();
        if (f == g) return;
        if (is_moved[g.idx()] && !(f < g)) return;  // a pair of moved faces is seen twice
        // CGAL's own test for "crossing, not just sharing a vertex or an edge".
        if (CGAL::Polygon_mesh_processing::internal::do_faces_intersect<Kernel>(sm.halfedge(f), sm.halfedge(g), sm,
                                                                               vpm, seg, tri, inter)) {
            if (++count >= cap) throw Stop{};
        }
    };
    try {
        CGAL::box_intersection_d(a.begin(), a.end(), b.begin(), b.end(), callback);
    } catch (const Stop&) {
    }
    return count;
}

}  // namespace easytoy
