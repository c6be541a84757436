// Tests of src/core/mesh/soup_repair.h, through the readers (each case is a small OBJ).
#include "core/mesh/soup_repair.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "core/mesh/validate.h"

#include "io_test_support.h"

namespace easytoy {
namespace {

using namespace easytoy::test;

TEST(SoupRepair, DirectCallsKeepAGoodMeshAndNameBadIndices) {
    std::vector<std::string> warnings;
    TriangleSoup cube = grid_cube(2);
    const Mesh m = repair_soup(cube, {}, warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_TRUE(m.to_soup().vertices == cube.vertices);
    EXPECT_TRUE(m.to_soup().triangles == cube.triangles);

    cube.triangles.push_back({3, 3, 4});
    EXPECT_EQ(repair_soup(cube, {}, warnings).num_faces(), m.num_faces());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "removed 1 triangle with a repeated corner");

    cube.triangles.push_back({0, 1, 999});
    EXPECT_NE(error_of<TopologyError>([&] { repair_soup(cube, {}, warnings); }).find("refers to vertex 999"),
              std::string::npos);
    EXPECT_NE(error_of<TopologyError>([&] { repair_soup(TriangleSoup{}, {}, warnings); }).find("no triangles"),
              std::string::npos);
}

TEST(SoupRepair, FlippedFaceIsReoriented) {
    for (std::size_t which : {0u, 5u, 11u}) {
        TriangleSoup cube = grid_cube(1);
        std::swap(cube.triangles[which][1], cube.triangles[which][2]);
        const MeshReadResult r = read_obj_text(to_obj(cube));
        EXPECT_TRUE(has_warning(r, "reoriented 1 face to agree with their neighbours")) << warnings_of(r);
        EXPECT_FALSE(has_warning(r, "turned")) << warnings_of(r);
        EXPECT_EQ(r.mesh.num_faces(), 12u);
        expect_valid(r.mesh);
    }
}

TEST(SoupRepair, InwardSurfaceIsTurnedOutward) {
    TriangleSoup cube = grid_cube(3);
    for (auto& t : cube.triangles) std::swap(t[1], t[2]);
    const MeshReadResult r = read_obj_text(to_obj(cube));
    ASSERT_EQ(r.warnings.size(), 1u) << warnings_of(r);
    EXPECT_EQ(r.warnings[0], "turned the surface outward");
    expect_valid(r.mesh);
    EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-9);

    // Inward with one face the other way: both are said.
    std::swap(cube.triangles[4][1], cube.triangles[4][2]);
    const MeshReadResult r2 = read_obj_text(to_obj(cube));
    EXPECT_TRUE(has_warning(r2, "reoriented 1 face")) << warnings_of(r2);
    EXPECT_TRUE(has_warning(r2, "turned the surface outward")) << warnings_of(r2);
    expect_valid(r2.mesh);
}

TEST(SoupRepair, SmallHoleIsFilled) {
    TriangleSoup cube = grid_cube(4);
    cube.triangles.erase(cube.triangles.begin() + 17);
    const MeshReadResult r = read_obj_text(to_obj(cube));
    EXPECT_TRUE(has_warning(r, "filled 1 hole")) << warnings_of(r);
    expect_valid(r.mesh);
    EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-6);
}

TEST(SoupRepair, LargeHoleIsRefusedUnlessAllowed) {
    TriangleSoup cube = grid_cube(1);
    cube.triangles.erase(cube.triangles.begin(), cube.triangles.begin() + 2);  // a whole side
    const std::string msg = error_of<TopologyError>([&] { read_obj_text(to_obj(cube)); });
    EXPECT_NE(msg.find("test.obj: the mesh has a hole too large to fill safely (boundary 40 mm"), std::string::npos)
        << msg;
    const MeshReadResult r = read_obj_text(to_obj(cube), {.max_hole_fill_fraction = 0.5});
    EXPECT_TRUE(has_warning(r, "filled 1 hole")) << warnings_of(r);
    expect_valid(r.mesh);
    EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-6);
}

TEST(SoupRepair, SplitVerticesAreStitched) {
    // Every triangle with its own three vertices, as an OBJ without shared vertices.
    const TriangleSoup cube = grid_cube(2);
    TriangleSoup split;
    for (const auto& t : cube.triangles) {
        const auto base = static_cast<std::uint32_t>(split.vertices.size());
        for (std::uint32_t v : t) split.vertices.push_back(cube.vertices[v]);
        split.triangles.push_back({base, base + 1, base + 2});
    }
    const MeshReadResult r = read_obj_text(to_obj(split));
    EXPECT_TRUE(has_warning(r, "stitched 72 border edges")) << warnings_of(r);
    EXPECT_EQ(r.mesh.num_vertices(), cube.vertices.size());
    expect_valid(r.mesh);
}

TEST(SoupRepair, DuplicateVerticesAndTrianglesAreMerged) {
    TriangleSoup cube = grid_cube(1);
    cube.vertices.push_back(cube.vertices[0]);  // vertex 8 = vertex 0
    for (auto& t : cube.triangles)
        for (auto& v : t)
            if (v == 0 && (&t - cube.triangles.data()) % 2 == 0) v = 8;
    cube.triangles.push_back(cube.triangles[3]);  // a duplicate
    cube.triangles.push_back({1, 1, 2});          // uses a vertex twice
    const MeshReadResult r = read_obj_text(to_obj(cube));
    EXPECT_TRUE(has_warning(r, "dropped 1 face with fewer than three distinct corners")) << warnings_of(r);
    EXPECT_TRUE(has_warning(r, "merged 1 duplicate vertex")) << warnings_of(r);
    EXPECT_TRUE(has_warning(r, "removed 1 duplicate triangle")) << warnings_of(r);
    EXPECT_EQ(r.mesh.num_faces(), 12u);
    expect_valid(r.mesh);
}

TEST(SoupRepair, NonManifoldEdgeIsSplit) {
    // Two cubes sharing one edge (the same two vertices): four triangles meet at that edge.
    const TriangleSoup a = grid_cube(1), b = grid_cube(1);
    TriangleSoup s = a;
    std::vector<std::uint32_t> index;
    for (Vec3 p : b.vertices) {
        p = p + Vec3{10, 10, 0};
        const auto same = std::find(a.vertices.begin(), a.vertices.end(), p);
        if (same != a.vertices.end()) {
            index.push_back(static_cast<std::uint32_t>(same - a.vertices.begin()));
        } else {
            index.push_back(static_cast<std::uint32_t>(s.vertices.size()));
            s.vertices.push_back(p);
        }
    }
    ASSERT_EQ(s.vertices.size(), 14u);
    for (auto t : b.triangles) s.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
    const MeshReadResult r = read_obj_text(to_obj(s));
    EXPECT_TRUE(has_warning(r, "split 2 non-manifold vertices")) << warnings_of(r);
    EXPECT_EQ(r.mesh.num_faces(), 24u);
    EXPECT_EQ(r.mesh.num_vertices(), 16u);
    const MeshReport report = validate(r.mesh, {.check_self_intersections = false});
    EXPECT_TRUE(report.closed && report.manifold && report.outward) << report.to_json().dump();
    EXPECT_EQ(report.components, 2u);
}

TEST(SoupRepair, RepairOffTakesTheFileAsItIs) {
    TriangleSoup cube = grid_cube(1);
    cube.triangles.pop_back();
    const MeshReadResult r = read_obj_text(to_obj(cube), {.repair = false});
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.mesh.num_faces(), 11u);
    EXPECT_FALSE(validate(r.mesh).closed);
    std::swap(cube.triangles[0][1], cube.triangles[0][2]);
    EXPECT_NE(
        error_of<TopologyError>([&] { read_obj_text(to_obj(cube), {.repair = false}); }).find("test.obj: triangle"),
        std::string::npos);
}

TEST(SoupRepair, OpenSheetIsRefused) {
    const std::string msg = error_of<TopologyError>([] { read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); });
    EXPECT_NE(msg.find("hole too large to fill safely"), std::string::npos) << msg;
}

}  // namespace
}  // namespace easytoy
