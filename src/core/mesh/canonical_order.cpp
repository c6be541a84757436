// src/core/mesh/canonical_order.cpp — see canonical_order.h for the contract.
#include "core/mesh/canonical_order.h"

#include <algorithm>
#include <numeric>
#include <tuple>

#include <CGAL/boost/graph/iterator.h>

namespace easytoy {
namespace {

using Corners = std::array<std::uint32_t, 3>;

// Every halfedge has a face and every vertex one: what the direct build below assumes.
bool closed_without_isolated_vertices(const SurfaceMesh& sm) {
    for (HalfedgeId h : sm.halfedges())
        if (sm.is_border(h)) return false;
    for (VertexId v : sm.vertices())
        if (sm.is_isolated(v)) return false;
    return true;
}

// The mesh Mesh::from_soup gives for `points` and the faces `order` (old face index, its corners
// in new vertex indices, rotated), built straight from the old connectivity: no halfedge search,
// no border relinking, no allocation per face. For a closed mesh from_soup's add_face numbers the
// edges in the order the faces first use them (halfedge 2e from corner k to k+1 of the face that
// creates edge e, 2e+1 its opposite), points each face at its halfedge into corner 0, and leaves
// each vertex on the halfedge into it of the last face around it (the face that closed its fan).
// canonical_order_test checks the two builds give the same arrays.
SurfaceMesh build_closed(const SurfaceMesh& sm, const std::vector<Point3>& points,
                         const std::vector<std::pair<Corners, std::uint32_t>>& order,
                         const std::vector<Corners>& leaving) {
    // All elements at once (a closed triangle mesh has 3/2 edges a face): adding them one by one
    // costs a virtual call per property array and element, most of the build.
    SurfaceMesh out;
    out.resize(static_cast<SurfaceMesh::size_type>(points.size()),
               static_cast<SurfaceMesh::size_type>(order.size() * 3 / 2),
               static_cast<SurfaceMesh::size_type>(order.size()));
    for (std::uint32_t i = 0; i < points.size(); ++i) out.point(VertexId(i)) = points[i];
    std::vector<std::uint32_t> new_halfedge(sm.num_halfedges(), UINT32_MAX);
    std::uint32_t edges = 0;
    for (std::uint32_t i = 0; i < order.size(); ++i) {
        const auto& [t, old_face] = order[i];
        const Corners& h = leaving[old_face];  // old halfedges, the k-th leaving corner t[k]
        for (std::uint32_t k : h)
            if (new_halfedge[k] == UINT32_MAX) {
                new_halfedge[k] = 2 * edges;
                new_halfedge[k ^ 1u] = 2 * edges + 1;  // the opposite halfedge
                ++edges;
            }
        const FaceId f(i);
        for (std::size_t k = 0; k < 3; ++k) {
            const HalfedgeId n(new_halfedge[h[k]]);
            const VertexId to(t[(k + 1) % 3]);
            out.set_target(n, to);
            out.set_face(n, f);
            out.set_next(n, HalfedgeId(new_halfedge[h[(k + 1) % 3]]));
            out.set_halfedge(to, n);
        }
        out.set_halfedge(f, HalfedgeId(new_halfedge[h[2]]));
    }
    return out;
}

// Sorts vertex indices by position (x, then y, then z; ties keep their order).
template <class At>
void sort_by_position(std::vector<std::uint32_t>& order, const At& at) {
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const Point3 &p = at(a), &q = at(b);
        return std::make_tuple(p.x(), p.y(), p.z()) < std::make_tuple(q.x(), q.y(), q.z());
    });
}

}  // namespace

std::optional<Mesh> canonical_mesh(const TriangleSoup& soup, std::vector<std::uint32_t>* vertex_index) {
    // Phase 1: vertices by position; phase 2: faces by their rotated corners (as canonical_order).
    const std::size_t nv = soup.vertices.size();
    std::vector<Point3> given(nv);
    for (std::size_t i = 0; i < nv; ++i) given[i] = to_point(soup.vertices[i]);
    std::vector<std::uint32_t> order(nv);
    std::iota(order.begin(), order.end(), 0u);
    sort_by_position(order, [&](std::uint32_t i) -> const Point3& { return given[i]; });
    std::vector<std::uint32_t> new_index(nv);
    std::vector<Point3> points(nv);
    for (std::uint32_t i = 0; i < nv; ++i) {
        new_index[order[i]] = i;
        points[i] = given[order[i]];
        if (i > 0 && points[i] == points[i - 1]) return std::nullopt;  // two vertices at one point
    }
    std::vector<Corners> faces;
    faces.reserve(soup.triangles.size());
    std::vector<std::uint32_t> degree(nv, 0);
    for (const auto& tri : soup.triangles) {
        Corners t{};
        for (std::size_t k = 0; k < 3; ++k) {
            if (tri[k] >= nv) return std::nullopt;
            t[k] = new_index[tri[k]];
            ++degree[t[k]];
        }
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return std::nullopt;
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        faces.push_back(t);
    }
    std::sort(faces.begin(), faces.end());
    if (faces.size() % 2 || std::find(degree.begin(), degree.end(), 0u) != degree.end()) return std::nullopt;
    // Phase 3: as build_closed, the halfedge u -> v found among the halfedges created (as
    // opposites) into u's slots: a vertex has as many as faces around it.
    std::vector<std::uint32_t> first(nv + 1, 0);
    for (std::size_t v = 0; v < nv; ++v) first[v + 1] = first[v] + degree[v];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> slot(first[nv], {UINT32_MAX, UINT32_MAX});  // (to, halfedge)
    std::vector<std::uint32_t> used(nv, 0);
    Mesh mesh;
    SurfaceMesh& out = mesh.surface();
    out.resize(static_cast<SurfaceMesh::size_type>(nv), static_cast<SurfaceMesh::size_type>(faces.size() * 3 / 2),
               static_cast<SurfaceMesh::size_type>(faces.size()));
    for (std::uint32_t i = 0; i < nv; ++i) out.point(VertexId(i)) = points[i];
    std::uint32_t edges = 0;
    const std::uint32_t max_edges = static_cast<std::uint32_t>(faces.size() * 3 / 2);
    for (std::uint32_t i = 0; i < faces.size(); ++i) {
        const Corners& t = faces[i];
        Corners h{};
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t u = t[k], v = t[(k + 1) % 3];
            std::uint32_t found = UINT32_MAX;
            for (std::uint32_t j = first[u]; j < first[u] + used[u]; ++j)
                if (slot[j].first == v) {
                    found = slot[j].second;
                    slot[j].first = UINT32_MAX - 1;  // taken: a second use is an edge of three faces
                    break;
                }
            if (found == UINT32_MAX) {
                if (edges == max_edges || used[v] == degree[v]) return std::nullopt;
                found = 2 * edges;
                slot[first[v] + used[v]++] = {u, 2 * edges + 1};
                ++edges;
            }
            h[k] = found;
        }
        const FaceId f(i);
        for (std::size_t k = 0; k < 3; ++k) {
            const HalfedgeId n(h[k]);
            if (out.face(n) != SurfaceMesh::null_face()) return std::nullopt;  // the edge used twice one way
            const VertexId to(t[(k + 1) % 3]);
            out.set_target(n, to);
            out.set_face(n, f);
            out.set_next(n, HalfedgeId(h[(k + 1) % 3]));
            out.set_halfedge(to, n);
        }
        out.set_halfedge(f, HalfedgeId(h[2]));
    }
    // Closed (every halfedge created has its face) and a single fan around every vertex.
    if (edges != max_edges) return std::nullopt;
    for (HalfedgeId hh : out.halfedges())
        if (out.face(hh) == SurfaceMesh::null_face()) return std::nullopt;
    for (VertexId v : out.vertices()) {
        std::uint32_t around = 0;
        for (HalfedgeId hh : CGAL::halfedges_around_target(out.halfedge(v), out)) {
            (void)hh;
            if (++around > degree[v.idx()]) break;
        }
        if (around != degree[v.idx()]) return std::nullopt;
    }
    if (vertex_index) *vertex_index = std::move(new_index);
    return mesh;
}

Renumbering canonical_order(Mesh& mesh) {
    const SurfaceMesh& sm = mesh.surface();
    // Phase 1: vertices by position.
    std::vector<std::uint32_t> old_vertices;
    old_vertices.reserve(sm.number_of_vertices());
    for (VertexId v : sm.vertices()) old_vertices.push_back(static_cast<std::uint32_t>(v.idx()));
    auto at = [&](std::uint32_t i) -> const Point3& { return sm.point(VertexId(i)); };
    sort_by_position(old_vertices, at);
    std::vector<std::uint32_t> new_index(sm.num_vertices(), UINT32_MAX);
    std::vector<Point3> points;
    points.reserve(old_vertices.size());
    for (std::uint32_t i = 0; i < old_vertices.size(); ++i) {
        new_index[old_vertices[i]] = i;
        points.push_back(at(old_vertices[i]));
    }
    // Phase 2: faces by their corners, each rotated to start at its smallest corner.
    // With each old face, its old halfedges in the same rotation (the k-th leaves corner k), for
    // the direct build of phase 3.
    std::vector<std::pair<Corners, std::uint32_t>> faces;  // corners, old index
    faces.reserve(sm.number_of_faces());
    std::vector<Corners> leaving(sm.num_faces());
    for (FaceId f : sm.faces()) {
        const HalfedgeId h2 = sm.halfedge(f), h0 = sm.next(h2), h1 = sm.next(h0);
        const Corners c{new_index[sm.source(h0).idx()], new_index[sm.source(h1).idx()],
                        new_index[sm.source(h2).idx()]};
        const Corners hs{static_cast<std::uint32_t>(h0.idx()), static_cast<std::uint32_t>(h1.idx()),
                         static_cast<std::uint32_t>(h2.idx())};
        const std::size_t r = static_cast<std::size_t>(std::min_element(c.begin(), c.end()) - c.begin());
        Corners t{}, l{};
        for (std::size_t k = 0; k < 3; ++k) {
            t[k] = c[(k + r) % 3];
            l[k] = hs[(k + r) % 3];
        }
        leaving[f.idx()] = l;
        faces.emplace_back(t, static_cast<std::uint32_t>(f.idx()));
    }
    std::sort(faces.begin(), faces.end());
    Renumbering r{std::move(new_index), std::vector<std::uint32_t>(sm.num_faces(), UINT32_MAX)};
    for (std::uint32_t i = 0; i < faces.size(); ++i) r.face[faces[i].second] = i;
    // Phase 3: the renumbered mesh (garbage in the old one is skipped, so no collect_garbage is
    // needed before). Closed meshes, the corefinement's, are built directly; any other through
    // from_soup (which also drops isolated vertices).
    if (closed_without_isolated_vertices(sm)) {
        SurfaceMesh out = build_closed(sm, points, faces, leaving);
        mesh = Mesh();
        mesh.surface() = std::move(out);
        return r;
    }
    TriangleSoup soup;
    soup.vertices.reserve(points.size());
    for (const Point3& p : points) soup.vertices.push_back(to_vec3(p));
    soup.triangles.reserve(faces.size());
    for (const auto& face : faces) soup.triangles.push_back(face.first);
    mesh = Mesh::from_soup(soup);
    return r;
}

}  // namespace easytoy
