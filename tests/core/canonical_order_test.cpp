// canonical_order: the renumbered mesh is the one Mesh::from_soup builds from the sorted soup
// (vertices by x, y, z; faces by their corners rotated to the smallest), whatever the numbering
// it started from, down to CGAL's connectivity arrays (the blend walks them in index order).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <tuple>

#include "core/mesh/canonical_order.h"
#include "core/model/primitive.h"

using namespace easytoy;

namespace {

// The soup with its vertices and triangles shuffled (each triangle's corners rotated too).
TriangleSoup shuffled(const TriangleSoup& soup, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::uint32_t> perm(soup.vertices.size());
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), rng);
    TriangleSoup out;
    out.vertices.resize(soup.vertices.size());
    for (std::size_t i = 0; i < perm.size(); ++i) out.vertices[perm[i]] = soup.vertices[i];
    for (auto t : soup.triangles) {
        std::rotate(t.begin(), t.begin() + static_cast<long>(rng() % 3), t.end());
        out.triangles.push_back({perm[t[0]], perm[t[1]], perm[t[2]]});
    }
    std::shuffle(out.triangles.begin(), out.triangles.end(), rng);
    return out;
}

// The canonical soup, sorted here independently of canonical_order.cpp.
TriangleSoup sorted(const TriangleSoup& soup) {
    std::vector<std::uint32_t> order(soup.vertices.size());
    std::iota(order.begin(), order.end(), 0u);
    auto key = [&](std::uint32_t i) {
        const Vec3 p = soup.vertices[i];
        return std::make_tuple(p.x, p.y, p.z);
    };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    std::vector<std::uint32_t> index(order.size());
    TriangleSoup out;
    for (std::uint32_t i = 0; i < order.size(); ++i) {
        index[order[i]] = i;
        out.vertices.push_back(soup.vertices[order[i]]);
    }
    for (auto t : soup.triangles) {
        for (auto& c : t) c = index[c];
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.triangles.push_back(t);
    }
    std::sort(out.triangles.begin(), out.triangles.end());
    return out;
}

// Same elements, same points, same connectivity, index by index.
void expect_same_arrays(const SurfaceMesh& a, const SurfaceMesh& b) {
    ASSERT_EQ(a.num_vertices(), b.num_vertices());
    ASSERT_EQ(a.num_halfedges(), b.num_halfedges());
    ASSERT_EQ(a.num_faces(), b.num_faces());
    EXPECT_FALSE(a.has_garbage());
    std::size_t differ = 0;
    for (VertexId v : b.vertices())
        differ += a.point(v) != b.point(v) || a.halfedge(v) != b.halfedge(v);
    for (HalfedgeId h : b.halfedges())
        differ += a.target(h) != b.target(h) || a.next(h) != b.next(h) || a.prev(h) != b.prev(h) ||
                  a.face(h) != b.face(h);
    for (FaceId f : b.faces()) differ += a.halfedge(f) != b.halfedge(f);
    EXPECT_EQ(differ, 0u);
}

TriangleSoup sphere_soup() {
    PrimitiveOptions o;
    o.edge_mm = 3;
    return make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {40, 40, 40}, o).to_soup();
}

}  // namespace

TEST(CanonicalOrder, ClosedMeshIsTheSortedSoupWhateverItsNumbering) {
    const TriangleSoup soup = sphere_soup();
    ASSERT_GT(soup.triangles.size(), 1000u);
    const Mesh reference = Mesh::from_soup(sorted(soup));
    for (unsigned seed : {1u, 2u, 3u}) {
        const TriangleSoup s = shuffled(soup, seed);
        Mesh m = Mesh::from_soup(s);
        const Renumbering r = canonical_order(m);
        expect_same_arrays(m.surface(), reference.surface());
        // The maps send every old vertex to the new one at its position.
        for (std::uint32_t i = 0; i < s.vertices.size(); ++i)
            EXPECT_EQ(m.position(VertexId(r.vertex[i])), s.vertices[i]);
    }
}

TEST(CanonicalOrder, GarbageInTheInputIsSkipped) {
    const TriangleSoup soup = sphere_soup();
    Mesh m = Mesh::from_soup(shuffled(soup, 4));
    // A vertex and a face added and removed again: holes in the index ranges.
    SurfaceMesh& sm = m.surface();
    const VertexId extra = sm.add_vertex(Point3(1, 2, 3));
    sm.remove_vertex(extra);
    ASSERT_TRUE(sm.has_garbage());
    const Renumbering r = canonical_order(m);
    EXPECT_EQ(r.vertex[extra.idx()], UINT32_MAX);
    expect_same_arrays(m.surface(), Mesh::from_soup(sorted(soup)).surface());
}

TEST(CanonicalOrder, OpenMeshIsTheSortedSoupToo) {
    TriangleSoup soup = sphere_soup();
    soup.triangles.erase(soup.triangles.begin() + 7);  // a hole: border halfedges
    Mesh m = Mesh::from_soup(shuffled(soup, 5));
    canonical_order(m);
    expect_same_arrays(m.surface(), Mesh::from_soup(sorted(soup)).surface());
}

TEST(CanonicalMesh, IsCanonicalOrderOfTheSoupsMesh) {
    const TriangleSoup soup = sphere_soup();
    const std::optional<Mesh> direct = canonical_mesh(shuffled(soup, 6));
    ASSERT_TRUE(direct.has_value());
    expect_same_arrays(direct->surface(), Mesh::from_soup(sorted(soup)).surface());
}

TEST(CanonicalMesh, RefusesWhatIsNotAClosedTwoManifold) {
    TriangleSoup open = sphere_soup();
    open.triangles.pop_back();
    EXPECT_FALSE(canonical_mesh(open).has_value());
    // Two tetrahedra sharing one vertex (closed, every edge in two faces, pinched at the vertex).
    TriangleSoup pinched;
    pinched.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    pinched.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
    EXPECT_FALSE(canonical_mesh(pinched).has_value());
    // The same two tetrahedra apart in the soup but touching: vertex 0 twice at one point.
    TriangleSoup touching = pinched;
    touching.vertices.push_back({0, 0, 0});
    for (std::size_t t = 4; t < 8; ++t)
        for (auto& c : touching.triangles[t])
            if (c == 0) c = 7;
    EXPECT_TRUE(canonical_mesh(TriangleSoup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                            {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}})
                    .has_value());
    EXPECT_FALSE(canonical_mesh(touching).has_value());
    // A face twice (an edge of four faces).
    TriangleSoup doubled = sphere_soup();
    doubled.triangles.push_back(doubled.triangles.front());
    doubled.triangles.push_back({doubled.triangles[1][0], doubled.triangles[1][2], doubled.triangles[1][1]});
    EXPECT_FALSE(canonical_mesh(doubled).has_value());
}
