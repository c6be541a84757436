#include "core/ops/band.h"

#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <numbers>

#include "core/util/errors.h"

namespace easytoy {
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

struct CellKey {
    long long x, y, z;
    friend bool operator==(const CellKey&, const CellKey&) = default;
};
struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
};

}  // namespace

std::vector<VertexId> band_vertices(const Mesh& mesh, const std::vector<Vec3>& points, double radius,
                                    const std::vector<VertexId>& seeds) {
    std::vector<VertexId> out;
    if (points.empty() || !(radius > 0)) return out;
    auto key = [radius](Vec3 p) {
        return CellKey{static_cast<long long>(std::floor(p.x / radius)), static_cast<long long>(std::floor(p.y / radius)),
                       static_cast<long long>(std::floor(p.z / radius))};
    };
    std::unordered_map<CellKey, std::vector<Vec3>, CellHash> grid;
    for (Vec3 p : points) grid[key(p)].push_back(p);
    const double r2 = radius * radius;
    auto near = [&](Vec3 p) {
        const CellKey k = key(p);
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -1; dz <= 1; ++dz) {
                    auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
                    if (it == grid.end()) continue;
                    for (Vec3 q : it->second)
                        if (dot(p - q, p - q) <= r2) return true;
                }
        return false;
    };
    const SurfaceMesh& sm = mesh.surface();
    std::vector<char> seen(sm.num_vertices(), 0);
    for (VertexId v : seeds)
        if (!seen[v.idx()]) {
            seen[v.idx()] = 1;
            if (near(mesh.position(v))) out.push_back(v);
        }
    for (std::size_t i = 0; i < out.size(); ++i)
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(out[i]), sm))
            if (!seen[w.idx()]) {
                seen[w.idx()] = 1;
                if (near(mesh.position(w))) out.push_back(w);
            }
    return out;
}

double mean_edge_length(const Mesh& mesh, const std::vector<VertexId>& vertices) {
    const SurfaceMesh& sm = mesh.surface();
    double sum = 0;
    std::size_t n = 0;
    auto add = [&](EdgeId e) {
        sum += norm(mesh.position(sm.vertex(e, 0)) - mesh.position(sm.vertex(e, 1)));
        ++n;
    };
    if (vertices.empty()) {
        for (EdgeId e : sm.edges()) add(e);
    } else {
        for (VertexId v : vertices)
            for (HalfedgeId h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) add(sm.edge(h));
    }
    return n ? sum / static_cast<double>(n) : 0.0;
}

bool remesh_patch(Mesh& mesh, const std::vector<FaceId>& faces, double edge, unsigned iterations,
                  std::vector<VertexId>* patch_vertices, double keep_creases_deg) {
    if (faces.empty() || !(edge > 0)) return true;
    // The patch is re-meshed on its own (CGAL's remeshing of a face range costs O(whole mesh)),
    // with its border fixed, and put back in place of the faces it replaces.
    const SurfaceMesh& sm = mesh.surface();
    std::vector<char> in_patch(sm.num_faces(), 0);
    for (FaceId f : faces) in_patch[f.idx()] = 1;
    SurfaceMesh sub;
    auto orig = sub.add_property_map<VertexId, std::uint32_t>("v:orig", UINT32_MAX).first;
    std::vector<VertexId> sub_of(sm.num_vertices(), SurfaceMesh::null_vertex());
    for (FaceId f : faces) {
        std::array<VertexId, 3> c = mesh.corners(f);
        for (VertexId& v : c) {
            if (sub_of[v.idx()] == SurfaceMesh::null_vertex()) {
                sub_of[v.idx()] = sub.add_vertex(sm.point(v));
                orig[sub_of[v.idx()]] = static_cast<std::uint32_t>(v.idx());
            }
            v = sub_of[v.idx()];
        }
        if (sub.add_face(c[0], c[1], c[2]) == SurfaceMesh::null_face()) return true;  // a pinched patch: leave it
    }
    auto border = sub.add_property_map<EdgeId, bool>("e:_border", false).first;
    auto pinned = sub.add_property_map<VertexId, bool>("v:_pinned", false).first;
    auto normal = [&](FaceId f) {
        const HalfedgeId h = sub.halfedge(f);
        const Vec3 a = to_vec3(sub.point(sub.source(h))), b = to_vec3(sub.point(sub.target(h))),
                   c = to_vec3(sub.point(sub.target(sub.next(h))));
        return normalized(cross(b - a, c - a));
    };
    const double crease_cos = std::cos(keep_creases_deg * std::numbers::pi / 180);
    for (EdgeId e : sub.edges()) {
        bool keep = sub.is_border(e);
        if (!keep && keep_creases_deg > 0) {
            const HalfedgeId h = sub.halfedge(e);
            keep = dot(normal(sub.face(h)), normal(sub.face(sub.opposite(h)))) < crease_cos;
        }
        if (keep) {
            border[e] = true;
            pinned[sub.vertex(e, 0)] = pinned[sub.vertex(e, 1)] = true;
        }
    }
    PMP::isotropic_remeshing(CGAL::faces(sub), edge, sub,
                             CGAL::parameters::number_of_iterations(iterations)
                                 .edge_is_constrained_map(border)
                                 .vertex_is_constrained_map(pinned)
                                 .protect_constraints(true));
    // Swap the patch in place: remove its faces (and the inner vertices and edges they leave),
    // then add the new faces on the untouched border, growing from it so each new face meets the
    // surface along an edge.
    std::vector<FaceId> order;
    {
        std::vector<char> queued(sub.num_faces(), 0);
        for (HalfedgeId h : sub.halfedges())
            if (sub.is_border(sub.opposite(h)) && !queued[sub.face(h).idx()]) {
                queued[sub.face(h).idx()] = 1;
                order.push_back(sub.face(h));
            }
        for (std::size_t i = 0; i < order.size(); ++i)
            for (HalfedgeId h : CGAL::halfedges_around_face(sub.halfedge(order[i]), sub)) {
                const FaceId g = sub.face(sub.opposite(h));
                if (g != SurfaceMesh::null_face() && !queued[g.idx()]) {
                    queued[g.idx()] = 1;
                    order.push_back(g);
                }
            }
        for (FaceId f : sub.faces())
            if (!queued[f.idx()]) order.push_back(f);
    }
    SurfaceMesh& m = mesh.surface();
    for (FaceId f : faces) CGAL::Euler::remove_face(m.halfedge(f), m);
    std::vector<VertexId> target(sub.num_vertices(), SurfaceMesh::null_vertex());
    for (VertexId v : sub.vertices())
        if (orig[v] != UINT32_MAX && !m.is_removed(VertexId(orig[v]))) target[v.idx()] = VertexId(orig[v]);
    for (VertexId v : sub.vertices())
        if (target[v.idx()] == SurfaceMesh::null_vertex()) target[v.idx()] = m.add_vertex(sub.point(v));
    for (FaceId f : order) {
        const HalfedgeId h = sub.halfedge(f);
        if (m.add_face(target[sub.target(h).idx()], target[sub.target(sub.next(h)).idx()],
                       target[sub.source(h).idx()]) == SurfaceMesh::null_face())
            return false;
    }
    if (patch_vertices) {
        patch_vertices->clear();
        for (VertexId v : target)
            if (v != SurfaceMesh::null_vertex()) patch_vertices->push_back(v);
    }
    return true;
}

bool fair_vertices(Mesh& mesh, const std::vector<VertexId>& vertices) {
    if (vertices.empty()) return true;
    return PMP::fair(mesh.surface(), vertices);
}

}  // namespace easytoy
