#include "core/mesh/mesh.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <limits>

#include "core/util/errors.h"

namespace easytoy {

std::array<VertexId, 3> Mesh::corners(FaceId f) const {
    const HalfedgeId h = sm_.halfedge(f);
    return {sm_.target(h), sm_.target(sm_.next(h)), sm_.source(h)};
}

Mesh Mesh::from_soup(const TriangleSoup& soup) {
    Mesh mesh;
    SurfaceMesh& sm = mesh.sm_;
    sm.reserve(static_cast<SurfaceMesh::size_type>(soup.vertices.size()),
               static_cast<SurfaceMesh::size_type>(soup.triangles.size() * 3 / 2),
               static_cast<SurfaceMesh::size_type>(soup.triangles.size()));
    std::vector<VertexId> ids;
    ids.reserve(soup.vertices.size());
    for (const Vec3& p : soup.vertices) ids.push_back(sm.add_vertex(to_point(p)));
    std::size_t index = 0;
    for (const auto& t : soup.triangles) {
        for (auto i : t)
            if (i >= ids.size())
                throw TopologyError("triangle " + std::to_string(index) + " refers to vertex " + std::to_string(i) +
                                    ", but there are only " + std::to_string(ids.size()));
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            throw TopologyError("triangle " + std::to_string(index) + " uses the same vertex twice");
        if (sm.add_face(ids[t[0]], ids[t[1]], ids[t[2]]) == SurfaceMesh::null_face())
            throw TopologyError("triangle " + std::to_string(index) +
                                " makes the surface non-manifold or inconsistently oriented");
        ++index;
    }
    // Vertices no triangle uses carry nothing: drop them so every vertex is on the surface.
    for (VertexId v : sm.vertices())
        if (sm.is_isolated(v)) sm.remove_vertex(v);
    sm.collect_garbage();
    return mesh;
}

TriangleSoup Mesh::to_soup() const {
    TriangleSoup soup;
    soup.vertices.reserve(sm_.number_of_vertices());
    soup.triangles.reserve(sm_.number_of_faces());
    std::vector<std::uint32_t> index(sm_.num_vertices(), std::numeric_limits<std::uint32_t>::max());
    for (VertexId v : sm_.vertices()) {
        index[v.idx()] = static_cast<std::uint32_t>(soup.vertices.size());
        soup.vertices.push_back(position(v));
    }
    for (FaceId f : sm_.faces()) {
        auto c = corners(f);
        soup.triangles.push_back({index[c[0].idx()], index[c[1].idx()], index[c[2].idx()]});
    }
    return soup;
}

std::pair<Vec3, Vec3> Mesh::bounds() const {
    if (sm_.number_of_vertices() == 0) return {{}, {}};
    const double inf = std::numeric_limits<double>::infinity();
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (VertexId v : sm_.vertices()) {
        const Point3& p = sm_.point(v);
        lo = {std::min(lo.x, p.x()), std::min(lo.y, p.y()), std::min(lo.z, p.z())};
        hi = {std::max(hi.x, p.x()), std::max(hi.y, p.y()), std::max(hi.z, p.z())};
    }
    return {lo, hi};
}

void Mesh::transform(const Affine& a) {
    for (VertexId v : sm_.vertices()) set_position(v, a.apply(position(v)));
    if (a.determinant() < 0) CGAL::Polygon_mesh_processing::reverse_face_orientations(sm_);
}

std::size_t Mesh::memory_bytes() const {
    // Connectivity: Surface_mesh keeps one record per vertex, halfedge and face, plus properties.
    const std::size_t v = sm_.num_vertices(), h = sm_.num_halfedges(), f = sm_.num_faces();
    std::size_t bytes = v * (sizeof(Point3) + sizeof(HalfedgeId) + 1) + h * (4 * sizeof(std::uint32_t) + 1) +
                        f * (sizeof(HalfedgeId) + 1);
    bytes += (sm_.properties<VertexId>().size() > 3 ? sm_.properties<VertexId>().size() - 3 : 0) * v * 8;
    bytes += (sm_.properties<FaceId>().size() > 2 ? sm_.properties<FaceId>().size() - 2 : 0) * f * 8;
    return bytes + sizeof(Mesh);
}

}  // namespace easytoy
