#include "core/mesh/validate.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "core/mesh/polling_points.h"

#include <nlohmann/json.hpp>

#include <iterator>
#include <map>

namespace easytoy {
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

// A vertex is manifold when walking around it from one halfedge visits all its halfedges; in a
// Surface_mesh a "pinched" vertex shared by two fans shows up as an incomplete umbrella.
std::size_t count_non_manifold_vertices(const SurfaceMesh& sm) {
    std::vector<std::size_t> incident(sm.num_vertices(), 0);
    for (HalfedgeId h : sm.halfedges()) ++incident[sm.target(h).idx()];
    std::size_t bad = 0;
    for (VertexId v : sm.vertices()) {
        std::size_t around = 0;
        for (HalfedgeId h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) {
            (void)h;
            ++around;
        }
        if (around != incident[v.idx()]) ++bad;
    }
    return bad;
}

// Labels faces by edge-connected component (BFS); returns the number of components.
std::size_t label_components(const SurfaceMesh& sm, std::vector<std::size_t>& label) {
    const std::size_t none = static_cast<std::size_t>(-1);
    std::fill(label.begin(), label.end(), none);
    std::size_t count = 0;
    std::vector<FaceId> stack;
    for (FaceId seed : sm.faces()) {
        if (label[seed.idx()] != none) continue;
        label[seed.idx()] = count;
        stack.push_back(seed);
        while (!stack.empty()) {
            FaceId f = stack.back();
            stack.pop_back();
            for (HalfedgeId h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
                FaceId g = sm.face(sm.opposite(h));
                if (g != SurfaceMesh::null_face() && label[g.idx()] == none) {
                    label[g.idx()] = count;
                    stack.push_back(g);
                }
            }
        }
        ++count;
    }
    return count;
}

}  // namespace

MeshReport validate(const Mesh& mesh, const ValidateOptions& options) {
    const SurfaceMesh& sm = mesh.surface();
    MeshReport r;
    r.vertices = sm.number_of_vertices();
    r.edges = sm.number_of_edges();
    r.faces = sm.number_of_faces();

    std::vector<bool> visited(sm.num_halfedges(), false);
    for (HalfedgeId h : sm.halfedges()) {
        if (!sm.is_border(h)) continue;
        ++r.border_edges;
        if (visited[h.idx()]) continue;
        ++r.boundary_loops;
        HalfedgeId g = h;
        do {
            visited[g.idx()] = true;
            g = sm.next(g);
        } while (g != h && !visited[g.idx()]);
    }
    r.closed = r.faces > 0 && r.border_edges == 0;
    r.non_manifold_vertices = count_non_manifold_vertices(sm);
    r.manifold = r.non_manifold_vertices == 0;

    // Components, area and signed volume per component (outward means every volume is positive).
    std::vector<std::size_t> fcc(sm.num_faces(), 0);
    r.components = label_components(sm, fcc);
    std::vector<double> volume(r.components, 0.0);
    for (FaceId f : sm.faces()) {
        auto c = mesh.corners(f);
        const Vec3 a = mesh.position(c[0]), b = mesh.position(c[1]), d = mesh.position(c[2]);
        const double area2 = norm(cross(b - a, d - a));
        r.area += 0.5 * area2;
        if (!(0.5 * area2 > options.degenerate_area_mm2)) ++r.degenerate_faces;
        volume[fcc[f.idx()]] += dot(a, cross(b, d)) / 6.0;
    }
    r.outward = r.closed;
    for (double v : volume) {
        r.volume += v;
        if (!(v > 0)) r.outward = false;
    }

    // Euler: V - E + F = 2C - 2g - b.
    const long chi = static_cast<long>(r.vertices) - static_cast<long>(r.edges) + static_cast<long>(r.faces);
    r.genus = static_cast<int>((2 * static_cast<long>(r.components) - static_cast<long>(r.boundary_loops) - chi) / 2);

    if (options.check_self_intersections && r.faces > 0 && r.manifold) {
        std::vector<std::pair<FaceId, FaceId>> pairs;
        try {
            PMP::self_intersections(sm, std::back_inserter(pairs),
                                    CGAL::parameters::vertex_point_map(PollingPointMap(sm, &options.progress, 1.0)));
        } catch (const OperationCancelled&) {
            throw;
        } catch (...) {
            pairs.resize(std::max<std::size_t>(pairs.size(), 1));
        }
        // Faces of two different components that cross are two solids overlapping (separate
        // parts not merged yet), not a solid that intersects itself.
        for (const auto& [f, g] : pairs) {
            if (f == SurfaceMesh::null_face() || fcc[f.idx()] == fcc[g.idx()]) ++r.self_intersections;
            else ++r.overlapping_faces;
        }
        r.self_intersections = std::min<std::size_t>(r.self_intersections, 1000);
        r.overlapping_faces = std::min<std::size_t>(r.overlapping_faces, 1000);
    }

    if (r.faces == 0) r.problems.push_back("the mesh has no faces");
    if (r.border_edges) r.problems.push_back("the surface is open: " + std::to_string(r.border_edges) + " border edges in " +
                                             std::to_string(r.boundary_loops) + " holes");
    if (!r.manifold) r.problems.push_back(std::to_string(r.non_manifold_vertices) + " non-manifold vertices");
    if (r.closed && !r.outward) r.problems.push_back("a component is oriented inward (negative volume)");
    if (r.degenerate_faces) r.problems.push_back(std::to_string(r.degenerate_faces) + " degenerate faces");
    if (r.self_intersections)
        r.problems.push_back(std::to_string(r.self_intersections) + " pairs of self-intersecting faces");
    r.ok = r.problems.empty();
    if (r.overlapping_faces)
        r.notes.push_back(std::to_string(r.components) + " components overlap (" + std::to_string(r.overlapping_faces) +
                          " pairs of crossing faces): separate parts, each checked as its own solid");
    return r;
}

nlohmann::json MeshReport::to_json() const {
    return {{"valid", ok},
            {"closed", closed},
            {"manifold", manifold},
            {"outward", outward},
            {"vertices", vertices},
            {"edges", edges},
            {"faces", faces},
            {"border_edges", border_edges},
            {"holes", boundary_loops},
            {"non_manifold_vertices", non_manifold_vertices},
            {"degenerate_faces", degenerate_faces},
            {"self_intersections", self_intersections},
            {"overlapping_faces", overlapping_faces},
            {"components", components},
            {"genus", genus},
            {"area_mm2", area},
            {"volume_mm3", volume},
            {"problems", problems},
            {"notes", notes}};
}

}  // namespace easytoy
