// What the window draws over the model (doc/pattern_overlay.h), checked against values worked out
// by hand: the strain each face of the model shows, and the frame and ring at the stuffed toy's
// largest deviation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/doc/pattern_overlay.h"

using namespace easytoy;

namespace {

// A tetrahedron: faces 0..3 in FaceId order (a fresh mesh is compact).
Mesh tetrahedron() {
    TriangleSoup soup;
    soup.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    soup.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return Mesh::from_soup(soup);
}

// Two pieces cut from the tetrahedron's faces 0, 1 and 2 (face 3 is in none):
//   cut faces 0 and 1 are the two halves of input face 0 (a seam splits it), cut face 2 is input
//   face 1, cut face 3 input face 2.
//   piece 0 has cut faces 0 (strain 1 %) and 2 (5 %); piece 1 has cut faces 1 (4 %) and 3 (2 %).
ObjectPattern two_pieces() {
    ObjectPattern op;
    op.cut.original_face = {0, 0, 1, 2};
    op.cut.patches.resize(2);
    op.flats.resize(2);
    op.cut.patches[0].source_face = {0, 2};
    op.flats[0].face_strain = {0.01, 0.05};
    op.cut.patches[1].source_face = {1, 3};
    op.flats[1].face_strain = {0.04, 0.02};
    return op;
}

// Four triangles around vertex 0 at (0,0,0) in the plane z = 0, counter-clockwise seen from +z.
const std::vector<Vec3> kFan = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
const std::vector<std::array<std::uint32_t, 3>> kFanTriangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};

void expect_near(Vec3 got, Vec3 want) {
    EXPECT_NEAR(got.x, want.x, 1e-12);
    EXPECT_NEAR(got.y, want.y, 1e-12);
    EXPECT_NEAR(got.z, want.z, 1e-12);
}

}  // namespace

TEST(StrainPerFace, EachFaceShowsItsMostStretchedPart) {
    const Mesh mesh = tetrahedron();
    const std::vector<double> s = strain_per_face(two_pieces(), mesh);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_DOUBLE_EQ(s[0], 0.04);  // its halves: 1 % in piece 0, 4 % in piece 1
    EXPECT_DOUBLE_EQ(s[1], 0.05);
    EXPECT_DOUBLE_EQ(s[2], 0.02);
    EXPECT_DOUBLE_EQ(s[3], 0.0);   // in no piece
}

TEST(StrainPerFace, OneValuePerLiveFaceWhenFacesWereRemoved) {
    // A removed face keeps its index: face 3's value must not land on face 2's slot.
    Mesh mesh = tetrahedron();
    mesh.surface().remove_face(FaceId(1));
    ASSERT_EQ(mesh.surface().number_of_faces(), 3u);
    const std::vector<double> s = strain_per_face(two_pieces(), mesh);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_DOUBLE_EQ(s[0], 0.04);  // face 0
    EXPECT_DOUBLE_EQ(s[1], 0.02);  // face 2
    EXPECT_DOUBLE_EQ(s[2], 0.0);   // face 3
}

TEST(StrainPerFace, SkipsTrianglesTheCutDoesNotMapBack) {
    ObjectPattern op = two_pieces();
    op.cut.patches[0].source_face = {7, 2};  // no cut face 7
    op.flats[1].face_strain = {0.04};        // piece 1's second triangle has no strain
    const std::vector<double> s = strain_per_face(op, tetrahedron());
    ASSERT_EQ(s.size(), 4u);
    EXPECT_DOUBLE_EQ(s[0], 0.04);
    EXPECT_DOUBLE_EQ(s[1], 0.05);
    EXPECT_DOUBLE_EQ(s[2], 0.0);
}

TEST(VertexFrame, OfAFlatFanIsItsPlane) {
    const std::optional<VertexFrame> f = vertex_frame(kFan, kFanTriangles, 0);
    ASSERT_TRUE(f);
    // Normal +z; u = z × x = y; v = z × y = -x.
    expect_near(f->normal, {0, 0, 1});
    expect_near(f->u, {0, 1, 0});
    expect_near(f->v, {-1, 0, 0});
}

TEST(VertexFrame, ANormalAlongXTakesTheTangentFromY) {
    // The fan turned into the plane x = 0, facing +x: n × x̂ is zero there, so u = x × y = z and
    // v = x × z = -y.
    const std::vector<Vec3> fan = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
    const std::optional<VertexFrame> f = vertex_frame(fan, kFanTriangles, 0);
    ASSERT_TRUE(f);
    expect_near(f->normal, {1, 0, 0});
    expect_near(f->u, {0, 0, 1});
    expect_near(f->v, {0, -1, 0});
}

TEST(VertexFrame, NoneWithoutArea) {
    EXPECT_FALSE(vertex_frame(kFan, kFanTriangles, 5));  // out of range
    EXPECT_FALSE(vertex_frame(kFan, {{1, 2, 3}}, 0));     // in no triangle
    const std::vector<Vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    EXPECT_FALSE(vertex_frame(line, {{0, 1, 2}}, 0));     // a flat triangle
}

TEST(DeviationRing, CirclesTheWorstVertexInItsTangentPlane) {
    ObjectPreview pv;
    pv.transform = Affine::translation({10, 0, 0});
    pv.shell.triangles = kFanTriangles;
    pv.result.positions = kFan;
    pv.result.deviation.worst_vertex = 0;
    const std::vector<Vec3> ring = deviation_ring(pv, 32);
    ASSERT_EQ(ring.size(), 32u);
    // Bounds (-1,-1,0)..(1,1,0): diagonal 2√2, radius 5 % of it.
    const double r = 0.05 * 2 * std::sqrt(2.0);
    const Vec3 centre{10, 0, 0};
    for (const Vec3& p : ring) {
        EXPECT_NEAR(norm(p - centre), r, 1e-12);
        EXPECT_NEAR(p.z, 0, 1e-12);
    }
    expect_near(ring[0], centre + r * Vec3{0, 1, 0});   // along u
    expect_near(ring[8], centre + r * Vec3{-1, 0, 0});  // a quarter turn on: along v
}

TEST(DeviationRing, EmptyWhereTheWorstVertexHasNoFrame) {
    ObjectPreview pv;
    pv.shell.triangles = kFanTriangles;
    pv.result.positions = kFan;
    pv.result.deviation.worst_vertex = 9;
    EXPECT_TRUE(deviation_ring(pv).empty());
}
