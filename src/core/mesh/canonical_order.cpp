// src/core/mesh/canonical_order.cpp — see canonical_order.h for the contract.
#include "core/mesh/canonical_order.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace easytoy {

Renumbering canonical_order(Mesh& mesh) {
    const SurfaceMesh& sm = mesh.surface();
    // Phase 1: vertices by position.
    std::vector<std::uint32_t> old_vertices;
    old_vertices.reserve(sm.number_of_vertices());
    for (VertexId v : sm.vertices()) old_vertices.push_back(static_cast<std::uint32_t>(v.idx()));
    auto at = [&](std::uint32_t i) { return sm.point(VertexId(i)); };
    std::stable_sort(old_vertices.begin(), old_vertices.end(), [&](std::uint32_t a, std::uint32_t b) {
        const Point3 &p = at(a), &q = at(b);
        return std::make_tuple(p.x(), p.y(), p.z()) < std::make_tuple(q.x(), q.y(), q.z());
    });
    std::vector<std::uint32_t> new_index(sm.num_vertices(), UINT32_MAX);
    TriangleSoup soup;
    soup.vertices.reserve(old_vertices.size());
    for (std::uint32_t i = 0; i < old_vertices.size(); ++i) {
        new_index[old_vertices[i]] = i;
        soup.vertices.push_back(to_vec3(at(old_vertices[i])));
    }
    // Phase 2: faces by their corners, each rotated to start at its smallest corner.
    std::vector<std::pair<std::array<std::uint32_t, 3>, std::uint32_t>> faces;  // corners, old index
    faces.reserve(sm.number_of_faces());
    for (FaceId f : sm.faces()) {
        std::array<std::uint32_t, 3> t{};
        const auto c = mesh.corners(f);
        for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = new_index[c[static_cast<std::size_t>(k)].idx()];
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        faces.emplace_back(t, static_cast<std::uint32_t>(f.idx()));
    }
    std::sort(faces.begin(), faces.end());
    Renumbering r{std::move(new_index), std::vector<std::uint32_t>(sm.num_faces(), UINT32_MAX)};
    soup.triangles.reserve(faces.size());
    for (std::uint32_t i = 0; i < faces.size(); ++i) {
        soup.triangles.push_back(faces[i].first);
        r.face[faces[i].second] = i;
    }
    mesh = Mesh::from_soup(soup);
    return r;
}

}  // namespace easytoy
