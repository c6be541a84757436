// Tests of src/core/mesh/io.h: every reader and writer, spot.obj round trips, malformed input.
#include "core/mesh/io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include "core/mesh/validate.h"

#include "io_test_support.h"

namespace easytoy {
namespace {

using namespace easytoy::test;

class IoTest : public TempDirTest {};

// ------------------------------------------------------------------------------------------
// spot.obj: load, validate, round-trip through every writer.

TEST(IoSpot, LoadsExactly) {
    const MeshReadResult r = read_mesh(kSpot);
    EXPECT_EQ(r.mesh.num_faces(), 5856u);
    EXPECT_EQ(r.mesh.num_vertices(), 2930u);
    EXPECT_TRUE(r.warnings.empty()) << warnings_of(r);
    const MeshReport report = validate(r.mesh);
    EXPECT_TRUE(report.ok) << report.to_json().dump();
    EXPECT_TRUE(report.closed);
    EXPECT_TRUE(report.manifold);
    EXPECT_TRUE(report.outward);
    EXPECT_EQ(report.components, 1u);
    EXPECT_GT(report.volume, 0);
}

TEST_F(IoTest, SpotRoundTripsExactlyThroughObjPlyOff) {
    const Mesh spot = read_mesh(kSpot).mesh;
    const TriangleSoup original = spot.to_soup();
    for (const char* ext : {"obj", "ply", "off"}) {
        SCOPED_TRACE(ext);
        const fs::path file = dir_ / (std::string("spot.") + ext);
        write_mesh(spot, file);
        const MeshReadResult back = read_mesh(file);
        EXPECT_TRUE(back.warnings.empty()) << warnings_of(back);
        const TriangleSoup s = back.mesh.to_soup();
        ASSERT_EQ(s.vertices.size(), original.vertices.size());
        ASSERT_EQ(s.triangles.size(), original.triangles.size());
        EXPECT_TRUE(s.vertices == original.vertices);  // bit-exact
        EXPECT_TRUE(s.triangles == original.triangles);
        expect_valid(back.mesh);
    }
    const std::string mtl = slurp(dir_ / "spot.mtl");
    EXPECT_NE(mtl.find("newmtl spot"), std::string::npos);
    EXPECT_NE(mtl.find("Kd "), std::string::npos);
    EXPECT_NE(slurp(dir_ / "spot.obj").find("mtllib spot.mtl"), std::string::npos);
}

// Corners of every triangle, compared in order (the STL and GLB readers number vertices anew).
void expect_same_triangles(const TriangleSoup& a, const TriangleSoup& b, double tolerance) {
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    double worst = 0;
    for (std::size_t t = 0; t < a.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec3 p = a.vertices[a.triangles[t][static_cast<std::size_t>(k)]];
            const Vec3 q = b.vertices[b.triangles[t][static_cast<std::size_t>(k)]];
            worst = std::max(worst, norm(p - q));
        }
    EXPECT_LE(worst, tolerance);
}

TEST_F(IoTest, SpotRoundTripsThroughStlAtFloatPrecision) {
    const Mesh spot = read_mesh(kSpot).mesh;
    const fs::path file = dir_ / "spot.stl";
    write_mesh(spot, file);
    EXPECT_EQ(fs::file_size(file), 84u + 50u * 5856u);
    const MeshReadResult back = read_mesh(file);
    EXPECT_TRUE(back.warnings.empty()) << warnings_of(back);
    EXPECT_EQ(back.mesh.num_faces(), 5856u);
    EXPECT_EQ(back.mesh.num_vertices(), 2930u);  // welded back exactly
    expect_same_triangles(spot.to_soup(), back.mesh.to_soup(), 1e-6);
    for (const Vec3& p : back.mesh.to_soup().vertices) {  // every coordinate is a float
        EXPECT_EQ(p.x, static_cast<double>(static_cast<float>(p.x)));
    }
    expect_valid(back.mesh);
}

TEST_F(IoTest, SpotRoundTripsThroughGlbInMillimetres) {
    const Mesh spot = read_mesh(kSpot).mesh;
    const fs::path file = dir_ / "spot.glb";
    write_mesh(spot, file);
    const MeshReadResult back = read_mesh(file);
    EXPECT_TRUE(back.warnings.empty()) << warnings_of(back);
    EXPECT_EQ(back.mesh.num_faces(), 5856u);
    EXPECT_EQ(back.mesh.num_vertices(), 2930u);
    expect_same_triangles(spot.to_soup(), back.mesh.to_soup(), 1e-6);  // mm -> m float -> mm
    expect_valid(back.mesh);
}

int run_validator(const fs::path& file) {
    const std::string cmd =
        "node '" + std::string(EASYTOY_SOURCE_DIR) + "/tools/validate-gltf.js' '" + file.string() + "'";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(IoTest, SpotGlbPassesTheKhronosValidator) {
    const Mesh spot = read_mesh(kSpot).mesh;
    const fs::path file = dir_ / "spot.glb";
    write_mesh(spot, file, {.name = "spot", .base_color = {230, 180, 90}});
    EXPECT_EQ(run_validator(file), 0);
}

TEST_F(IoTest, MultiObjectExportsPlaceAndColourEachObject) {
    const Mesh spot = read_mesh(kSpot).mesh;
    const Mesh cube = Mesh::from_soup(grid_cube(2));
    std::vector<ExportObject> objects = {
        {"spot", &spot, Affine::scaling({100, 100, 100}), {230, 180, 90}},
        {"mirrored spot",
         &spot,
         Affine::translation({300, 0, 0}).compose(Affine::scaling({-100, 100, 100})),
         {10, 20, 30}},
        {"sheared cube", &cube, Affine{{1, 0.5, 0, 0, 1, 0, 0, 0, 2}, {0, -50, 0}}, {255, 0, 0}},
    };
    const fs::path glb = dir_ / "toy.glb";
    write_glb(objects, glb);
    EXPECT_EQ(run_validator(glb), 0);
    // GLB keeps the world placement: 1000 × 0.001 m per mm.
    const MeshReadResult back = read_mesh(glb);
    EXPECT_EQ(back.mesh.num_faces(), 2 * 5856u + cube.num_faces());
    expect_valid(back.mesh);  // the mirrored copy was turned so it stays outward

    for (const char* ext : {"obj", "ply", "stl", "off"}) {
        SCOPED_TRACE(ext);
        const fs::path file = dir_ / (std::string("toy.") + ext);
        write_objects(objects, file);
        const MeshReadResult r = read_mesh(file);
        EXPECT_EQ(r.mesh.num_faces(), 2 * 5856u + cube.num_faces());
        const MeshReport report = validate(r.mesh, {.check_self_intersections = false});
        EXPECT_TRUE(report.closed && report.outward) << report.to_json().dump();
        EXPECT_EQ(report.components, 3u);
        const auto [lo, hi] = r.mesh.bounds();
        EXPECT_NEAR(hi.x, 300 - 100 * spot.bounds().first.x, 1e-3);
    }
    const std::string obj = slurp(dir_ / "toy.obj"), mtl = slurp(dir_ / "toy.mtl");
    EXPECT_NE(obj.find("o mirrored_spot"), std::string::npos);
    EXPECT_NE(mtl.find("newmtl sheared_cube\nKa 0 0 0\nKd 1 0 0"), std::string::npos);
}

// ------------------------------------------------------------------------------------------
// Every reader on well-formed small files.

TEST(IoFormats, ReadsTheCubeInEveryFormat) {
    for (const char* name : {"cube.obj", "cube_ascii.ply", "cube_binary.ply", "cube.off", "cube_ascii.stl",
                             "cube_binary.stl", "cube.glb"}) {
        SCOPED_TRACE(name);
        const MeshReadResult r = read_mesh(kData / name);
        EXPECT_TRUE(r.warnings.empty()) << warnings_of(r);
        EXPECT_EQ(r.mesh.num_faces(), 12u);
        EXPECT_EQ(r.mesh.num_vertices(), 8u);
        EXPECT_TRUE(validate(r.mesh).ok) << validate(r.mesh).to_json().dump();
        EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-3);  // GLB: 10 mm went through 0.01f m
    }
}

TEST_F(IoTest, ReadsBigEndianAndFloatPly) {
    const TriangleSoup cube = grid_cube(1);
    std::string ply =
        "ply\r\nformat binary_big_endian 1.0\r\nelement vertex 8\r\nproperty float x\r\nproperty float y\r\n"
        "property float z\r\nelement face 12\r\nproperty list uint8 uint32 vertex_indices\r\nend_header\r\n";
    auto put_be = [&](auto v) {
        unsigned char b[sizeof v];
        std::memcpy(b, &v, sizeof v);
        for (std::size_t i = sizeof v; i-- > 0;) ply.push_back(static_cast<char>(b[i]));
    };
    for (const Vec3& p : cube.vertices)
        for (int i = 0; i < 3; ++i) put_be(static_cast<float>(p[i]));
    for (const auto& t : cube.triangles) {
        ply.push_back(3);
        for (std::uint32_t i : t) put_be(i);
    }
    const MeshReadResult r = read_mesh_from_memory(ply, "PLY", "be.ply");
    EXPECT_EQ(r.mesh.num_faces(), 12u);
    EXPECT_TRUE(validate(r.mesh).ok);
}

TEST(IoFormats, ObjTriangulatesAConcavePolygonByEarClipping) {
    // An L-shaped prism: the L faces are concave hexagons, which a fan would break.
    const std::string obj =
        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
        "v 0 0 1\nv 2 0 1\nv 2 1 1\nv 1 1 1\nv 1 2 1\nv 0 2 1\n"
        "f 3 2 1 6 5 4\nf 7 8 9 10 11 12\n"
        "f 1 2 8 7\nf 2 3 9 8\nf 3 4 10 9\nf 4 5 11 10\nf 5 6 12 11\nf 6 1 7 12\n";
    const MeshReadResult r = read_obj_text(obj);
    EXPECT_EQ(r.mesh.num_faces(), 2 * 4 + 6 * 2u);
    const MeshReport report = validate(r.mesh);
    EXPECT_TRUE(report.ok) << report.to_json().dump();
    EXPECT_NEAR(report.volume, 3.0, 1e-12);
}

// ------------------------------------------------------------------------------------------
// Malformed input: IoError naming the file and the place, never a crash.

TEST(IoMalformed, ObjBadIndexNamesLine7) {
    const std::string msg = error_of<IoError>([] { read_mesh(kData / "bad_index_line7.obj"); });
    EXPECT_NE(msg.find("bad_index_line7.obj: line 7: vertex index 9 is out of range"), std::string::npos) << msg;
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"); }).find("line 4"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"); }).find("index 0"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] {
                  read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n");
              }).find("line 4: face corner 'x'"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0\n"); }).find("line 1: a vertex needs three coordinates"),
              std::string::npos);
}

TEST(IoMalformed, NonFiniteCoordinates) {
    std::string msg = error_of<IoError>([] { read_mesh(kData / "nan_line3.obj"); });
    EXPECT_NE(msg.find("nan_line3.obj: line 3: coordinate 'nan' is not a finite number"), std::string::npos) << msg;
    msg = error_of<IoError>([] { read_obj_text("v 1e999 0 0\n"); });
    EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
    msg = error_of<IoError>(
        [] { read_mesh_from_memory("OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n", "off", "t.off"); });
    EXPECT_NE(msg.find("t.off: line 4"), std::string::npos) << msg;
    msg = error_of<IoError>([] {
        read_mesh_from_memory(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 -nan 0\n0 1 0\n3 0 1 2\n",
            "ply", "t.ply");
    });
    EXPECT_NE(msg.find("t.ply: line 11"), std::string::npos) << msg;
    // Binary STL: a NaN corner in triangle 1, reported by byte offset.
    std::string stl(84 + 2 * 50, '\0');
    stl[80] = 2;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&stl[84 + 50 + 12], &nan, 4);
    msg = error_of<IoError>([&] { read_mesh_from_memory(stl, "stl", "t.stl"); });
    EXPECT_NE(msg.find("t.stl: byte offset 134: triangle 1 has a coordinate that is not a finite number"),
              std::string::npos)
        << msg;
}

TEST(IoMalformed, TruncatedBinaryStl) {
    TriangleSoup cube = grid_cube(1);
    std::string stl(80, ' ');
    auto put = [&](auto v) { stl.append(reinterpret_cast<const char*>(&v), sizeof v); };
    put(static_cast<std::uint32_t>(cube.triangles.size()));
    for (const auto& t : cube.triangles) {
        for (int i = 0; i < 3; ++i) put(0.0f);
        for (std::uint32_t v : t)
            for (int i = 0; i < 3; ++i) put(static_cast<float>(cube.vertices[v][i]));
        put(std::uint16_t{0});
    }
    EXPECT_EQ(read_mesh_from_memory(stl, "stl", "cube.stl").mesh.num_faces(), 12u);
    const std::string cut = stl.substr(0, stl.size() - 20);
    const std::string msg = error_of<IoError>([&] { read_mesh_from_memory(cut, "stl", "cube.stl"); });
    EXPECT_NE(msg.find("cube.stl: byte offset 80: the file is truncated: its header announces 12 triangles"),
              std::string::npos)
        << msg;
    EXPECT_NE(error_of<IoError>([&] { read_mesh_from_memory(stl.substr(0, 50), "stl", "c.stl"); }).find("too short"),
              std::string::npos);
    // Bytes after the last triangle are harmless but reported.
    EXPECT_FALSE(read_mesh_from_memory(stl + "xyz", "stl", "c.stl").warnings.empty());
}

TEST(IoMalformed, HugeCountsInTinyFilesAllocateNothing) {
    std::string msg = error_of<IoError>([] { read_mesh(kData / "huge_vertex_count.ply"); });
    EXPECT_NE(msg.find("huge_vertex_count.ply: line 3: the file announces 1000000000 vertices, more than the limit"),
              std::string::npos)
        << msg;
    // Within the limit, but more than the 12 bytes that follow can hold.
    const std::string small_lie =
        "ply\nformat binary_little_endian 1.0\nelement vertex 19000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
        std::string(12, '\0');
    msg = error_of<IoError>([&] { read_mesh_from_memory(small_lie, "ply", "lie.ply"); });
    EXPECT_NE(msg.find("lie.ply: line 3: the file announces 19000000 vertices, which need at least 228.0 MB, but only "
                       "12 bytes follow"),
              std::string::npos)
        << msg;
    // A face list longer than the file.
    std::string list =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n" +
        std::string(36, '\0');
    const std::int32_t n = 2'000'000'000;
    list.append(reinterpret_cast<const char*>(&n), 4);
    msg = error_of<IoError>([&] { read_mesh_from_memory(list, "ply", "list.ply"); });
    EXPECT_NE(msg.find("list.ply: byte offset"), std::string::npos) << msg;
    // OFF and STL headers that announce more than the file holds.
    msg = error_of<IoError>([] { read_mesh_from_memory("OFF\n15000000 1 0\n0 0 0\n", "off", "lie.off"); });
    EXPECT_NE(msg.find("lie.off: line 2: the file announces 15000000 vertices"), std::string::npos) << msg;
    std::string stl(84, '\0');
    stl[83] = 0x7f;
    msg = error_of<IoError>([&] { read_mesh_from_memory(stl, "stl", "lie.stl"); });
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    // Limits from the options.
    msg = error_of<IoError>([] { read_mesh(kSpot, {.max_vertices = 1000}); });
    EXPECT_NE(msg.find("line"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1000 vertices (the limit)"), std::string::npos) << msg;
    msg = error_of<IoError>([] { read_mesh(kSpot, {.max_file_bytes = 1000}); });
    EXPECT_NE(msg.find("more than the limit of 1000 bytes"), std::string::npos) << msg;
}

TEST_F(IoTest, EmptyAndMissingFiles) {
    for (const char* ext : {"obj", "ply", "stl", "off", "glb"}) {
        const fs::path file = dir_ / (std::string("empty.") + ext);
        spit(file, "");
        const std::string msg = error_of<IoError>([&] { read_mesh(file); });
        EXPECT_NE(msg.find(file.string() + ": the file is empty"), std::string::npos) << msg;
    }
    EXPECT_NE(
        error_of<IoError>([&] { read_mesh(dir_ / "missing.obj"); }).find("cannot open: No such file or directory"),
        std::string::npos);
    EXPECT_NE(error_of<IoError>([&] { read_mesh(dir_ / "mesh.xyz"); }).find("cannot read '.xyz' files"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_obj_text("# only a comment\n"); }).find("test.obj: no vertices and no faces"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0 0\n"); }).find("test.obj: no faces"), std::string::npos);
}

TEST(IoMalformed, GarbageBytesInEveryFormat) {
    std::mt19937 rng(12345);
    for (int round = 0; round < 20; ++round) {
        std::string bytes(64 + rng() % 2000, '\0');
        for (char& c : bytes) c = static_cast<char>(rng());
        for (const char* format : {"obj", "ply", "stl", "off", "glb"}) {
            SCOPED_TRACE(format);
            const std::string msg = error_of<IoError>([&] { read_mesh_from_memory(bytes, format, "garbage"); });
            EXPECT_EQ(msg.rfind("garbage: ", 0), 0u) << msg;
        }
    }
    EXPECT_NE(
        error_of<IoError>([] { read_obj_text("v 0 0 0\n\x01\x02\x03\n"); }).find("line 2: this is not a text OBJ file"),
        std::string::npos);
    EXPECT_NE(
        error_of<IoError>([] { read_mesh_from_memory("plx\n", "ply", "a.ply"); }).find("a.ply: line 1: not a PLY file"),
        std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_mesh_from_memory("glTF\x02\0\0\0", "glb", "a.glb"); }).find("too short"),
              std::string::npos);
}

// Inputs that once broke a reader or the repair (found by fuzzing; see the file names).
TEST(IoMalformed, FuzzRegressions) {
    for (const auto& entry : fs::directory_iterator(kData / "regress")) {
        SCOPED_TRACE(entry.path().filename().string());
        try {
            read_mesh(entry.path());
            ADD_FAILURE() << "read without complaint";
        } catch (const IoError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
        } catch (const TopologyError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
        }
    }
}

// Every prefix and many single-byte corruptions of real files: only IoError or TopologyError.
TEST_F(IoTest, TruncationsAndCorruptionsNeverCrash) {
    const Mesh cube = Mesh::from_soup(grid_cube(2));
    std::mt19937 rng(7);
    for (const char* ext : {"obj", "ply", "stl", "off", "glb"}) {
        SCOPED_TRACE(ext);
        const fs::path file = dir_ / (std::string("cube.") + ext);
        MeshWriteOptions no_mtl;
        no_mtl.obj_write_mtl = false;
        write_mesh(cube, file, no_mtl);
        const std::string good = slurp(file);
        ASSERT_EQ(read_mesh_from_memory(good, ext, "good").mesh.num_faces(), cube.num_faces());
        auto attempt = [&](const std::string& bytes) {
            try {
                read_mesh_from_memory(bytes, ext, "bad");
            } catch (const IoError&) {
            } catch (const TopologyError&) {
            }
        };
        for (std::size_t n = 0; n < good.size(); n += 1 + good.size() / 300) attempt(good.substr(0, n));
        for (int k = 0; k < 300; ++k) {
            std::string bad = good;
            bad[rng() % bad.size()] = static_cast<char>(rng());
            if (k % 3 == 0) bad[rng() % bad.size()] = static_cast<char>(rng());
            attempt(bad);
        }
    }
}

TEST(IoWrite, UnknownExtensionAndNullMesh) {
    const Mesh cube = Mesh::from_soup(grid_cube(1));
    EXPECT_NE(error_of<IoError>([&] { write_mesh(cube, "/tmp/x.fbx"); }).find("unknown mesh format '.fbx'"),
              std::string::npos);
    EXPECT_THROW(write_glb({{"none", nullptr, {}, {}}}, "/tmp/none.glb"), InvalidInput);
}

}  // namespace
}  // namespace easytoy
