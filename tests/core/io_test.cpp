// Tests of src/core/mesh/io.h, soup_repair.h and util/atomic_file.h.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/mesh/io.h"
#include "core/mesh/soup_repair.h"
#include "core/mesh/validate.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace easytoy {
namespace {

namespace fs = std::filesystem;

const fs::path kSpot = fs::path(EASYTOY_TESTDATA) / "spot.obj";
const fs::path kData = fs::path(EASYTOY_SOURCE_DIR) / "tests" / "data" / "io";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& p, std::string_view bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A fresh folder per test, removed afterwards.
class IoTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("easytoy_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

// Expects `f` to throw E and returns its message.
template <typename E, typename F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no exception";
    return {};
}

bool has_warning(const MeshReadResult& r, std::string_view text) {
    for (const std::string& w : r.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

std::string warnings_of(const MeshReadResult& r) {
    std::string s;
    for (const std::string& w : r.warnings) s += "[" + w + "] ";
    return s;
}

// An axis-aligned cube of side `size` with n×n squares per side, each split into two triangles,
// outward, vertices shared.
TriangleSoup grid_cube(int n, double size = 10) {
    TriangleSoup s;
    std::map<std::array<int, 3>, std::uint32_t> index;
    auto vertex = [&](std::array<int, 3> g) {
        auto [it, inserted] = index.try_emplace(g, static_cast<std::uint32_t>(s.vertices.size()));
        if (inserted) s.vertices.push_back({g[0] * size / n, g[1] * size / n, g[2] * size / n});
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    auto corner = [&](int di, int dj) {
                        std::array<int, 3> g{};
                        g[static_cast<std::size_t>(axis)] = side * n;
                        g[static_cast<std::size_t>(u)] = i + di;
                        g[static_cast<std::size_t>(v)] = j + dj;
                        return vertex(g);
                    };
                    const std::uint32_t a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
                    // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
                    if (side == 1) {
                        s.triangles.push_back({a, b, c});
                        s.triangles.push_back({a, c, d});
                    } else {
                        s.triangles.push_back({a, c, b});
                        s.triangles.push_back({a, d, c});
                    }
                }
        }
    return s;
}

std::string to_obj(const TriangleSoup& s) {
    std::string out;
    char buf[128];
    for (const Vec3& p : s.vertices) {
        std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
        out += buf;
    }
    for (const auto& t : s.triangles) out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    return out;
}

MeshReadResult read_obj_text(const std::string& text, const MeshReadOptions& options = {}) {
    return read_mesh_from_memory(text, "obj", "test.obj", options);
}

void expect_valid(const Mesh& m) {
    const MeshReport r = validate(m);
    EXPECT_TRUE(r.closed);
    EXPECT_TRUE(r.manifold);
    EXPECT_TRUE(r.outward);
    EXPECT_GT(r.volume, 0);
}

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
    const std::string cmd = "node '" + std::string(EASYTOY_SOURCE_DIR) + "/tools/validate-gltf.js' '" + file.string() + "'";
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
        {"mirrored spot", &spot, Affine::translation({300, 0, 0}).compose(Affine::scaling({-100, 100, 100})), {10, 20, 30}},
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
    for (const char* name : {"cube.obj", "cube_ascii.ply", "cube.off", "cube_ascii.stl"}) {
        SCOPED_TRACE(name);
        const MeshReadResult r = read_mesh(kData / name);
        EXPECT_TRUE(r.warnings.empty()) << warnings_of(r);
        EXPECT_EQ(r.mesh.num_faces(), 12u);
        EXPECT_EQ(r.mesh.num_vertices(), 8u);
        EXPECT_TRUE(validate(r.mesh).ok) << validate(r.mesh).to_json().dump();
        EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-9);
    }
}

TEST_F(IoTest, ReadsBigEndianAndFloatPly) {
    const TriangleSoup cube = grid_cube(1);
    std::string ply = "ply\r\nformat binary_big_endian 1.0\r\nelement vertex 8\r\nproperty float x\r\nproperty float y\r\n"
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
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"); }).find("line 4: face corner 'x'"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0\n"); }).find("line 1: a vertex needs three coordinates"),
              std::string::npos);
}

TEST(IoMalformed, NonFiniteCoordinates) {
    std::string msg = error_of<IoError>([] { read_mesh(kData / "nan_line3.obj"); });
    EXPECT_NE(msg.find("nan_line3.obj: line 3: coordinate 'nan' is not a finite number"), std::string::npos) << msg;
    msg = error_of<IoError>([] { read_obj_text("v 1e999 0 0\n"); });
    EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
    msg = error_of<IoError>([] { read_mesh_from_memory("OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n", "off", "t.off"); });
    EXPECT_NE(msg.find("t.off: line 4"), std::string::npos) << msg;
    msg = error_of<IoError>([] {
        read_mesh_from_memory("ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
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
    EXPECT_NE(msg.find("t.stl: byte offset 134: triangle 1 has a coordinate that is not a finite number"), std::string::npos) << msg;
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
    EXPECT_NE(msg.find("cube.stl: byte offset 80: the file is truncated: its header announces 12 triangles"), std::string::npos) << msg;
    EXPECT_NE(error_of<IoError>([&] { read_mesh_from_memory(stl.substr(0, 50), "stl", "c.stl"); }).find("too short"), std::string::npos);
    // Bytes after the last triangle are harmless but reported.
    EXPECT_FALSE(read_mesh_from_memory(stl + "xyz", "stl", "c.stl").warnings.empty());
}

TEST(IoMalformed, HugeCountsInTinyFilesAllocateNothing) {
    std::string msg = error_of<IoError>([] { read_mesh(kData / "huge_vertex_count.ply"); });
    EXPECT_NE(msg.find("huge_vertex_count.ply: line 3: the file announces 1000000000 vertices, more than the limit"), std::string::npos) << msg;
    // Within the limit, but more than the 12 bytes that follow can hold.
    const std::string small_lie =
        "ply\nformat binary_little_endian 1.0\nelement vertex 19000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + std::string(12, '\0');
    msg = error_of<IoError>([&] { read_mesh_from_memory(small_lie, "ply", "lie.ply"); });
    EXPECT_NE(msg.find("lie.ply: line 3: the file announces 19000000 vertices, which need at least 228.0 MB, but only 12 bytes follow"),
              std::string::npos) << msg;
    // A face list longer than the file.
    std::string list = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n" + std::string(36, '\0');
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
    EXPECT_NE(error_of<IoError>([&] { read_mesh(dir_ / "missing.obj"); }).find("cannot open: No such file or directory"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([&] { read_mesh(dir_ / "mesh.xyz"); }).find("cannot read '.xyz' files"), std::string::npos);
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
    EXPECT_NE(error_of<IoError>([] { read_obj_text("v 0 0 0\n\x01\x02\x03\n"); }).find("line 2: this is not a text OBJ file"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_mesh_from_memory("plx\n", "ply", "a.ply"); }).find("a.ply: line 1: not a PLY file"),
              std::string::npos);
    EXPECT_NE(error_of<IoError>([] { read_mesh_from_memory("glTF\x02\0\0\0", "glb", "a.glb"); }).find("too short"),
              std::string::npos);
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

// ------------------------------------------------------------------------------------------
// Repair.

TEST(IoRepair, FlippedFaceIsReoriented) {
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

TEST(IoRepair, InwardSurfaceIsTurnedOutward) {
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

TEST(IoRepair, SmallHoleIsFilled) {
    TriangleSoup cube = grid_cube(4);
    cube.triangles.erase(cube.triangles.begin() + 17);
    const MeshReadResult r = read_obj_text(to_obj(cube));
    EXPECT_TRUE(has_warning(r, "filled 1 hole")) << warnings_of(r);
    expect_valid(r.mesh);
    EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-6);
}

TEST(IoRepair, LargeHoleIsRefusedUnlessAllowed) {
    TriangleSoup cube = grid_cube(1);
    cube.triangles.erase(cube.triangles.begin(), cube.triangles.begin() + 2);  // a whole side
    const std::string msg = error_of<TopologyError>([&] { read_obj_text(to_obj(cube)); });
    EXPECT_NE(msg.find("test.obj: the mesh has a hole too large to fill safely (boundary 40 mm"), std::string::npos) << msg;
    const MeshReadResult r = read_obj_text(to_obj(cube), {.max_hole_fill_fraction = 0.5});
    EXPECT_TRUE(has_warning(r, "filled 1 hole")) << warnings_of(r);
    expect_valid(r.mesh);
    EXPECT_NEAR(validate(r.mesh).volume, 1000, 1e-6);
}

TEST(IoRepair, SplitVerticesAreStitched) {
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

TEST(IoRepair, DuplicateVerticesAndTrianglesAreMerged) {
    TriangleSoup cube = grid_cube(1);
    cube.vertices.push_back(cube.vertices[0]);  // vertex 8 = vertex 0
    for (auto& t : cube.triangles)
        for (auto& v : t)
            if (v == 0 && (&t - cube.triangles.data()) % 2 == 0) v = 8;
    cube.triangles.push_back(cube.triangles[3]);                // a duplicate
    cube.triangles.push_back({1, 1, 2});                        // uses a vertex twice
    const MeshReadResult r = read_obj_text(to_obj(cube));
    EXPECT_TRUE(has_warning(r, "dropped 1 face with fewer than three distinct corners")) << warnings_of(r);
    EXPECT_TRUE(has_warning(r, "merged 1 duplicate vertex")) << warnings_of(r);
    EXPECT_TRUE(has_warning(r, "removed 1 duplicate triangle")) << warnings_of(r);
    EXPECT_EQ(r.mesh.num_faces(), 12u);
    expect_valid(r.mesh);
}

TEST(IoRepair, NonManifoldEdgeIsSplit) {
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

TEST(IoRepair, RepairOffTakesTheFileAsItIs) {
    TriangleSoup cube = grid_cube(1);
    cube.triangles.pop_back();
    const MeshReadResult r = read_obj_text(to_obj(cube), {.repair = false});
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.mesh.num_faces(), 11u);
    EXPECT_FALSE(validate(r.mesh).closed);
    std::swap(cube.triangles[0][1], cube.triangles[0][2]);
    EXPECT_NE(error_of<TopologyError>([&] { read_obj_text(to_obj(cube), {.repair = false}); }).find("test.obj: triangle"),
              std::string::npos);
}

TEST(IoRepair, OpenSheetIsRefused) {
    const std::string msg = error_of<TopologyError>([] { read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); });
    EXPECT_NE(msg.find("hole too large to fill safely"), std::string::npos) << msg;
}

// ------------------------------------------------------------------------------------------
// Atomic writes.

TEST_F(IoTest, AtomicWriteReplacesTheFileWhole) {
    const fs::path file = dir_ / "a.txt";
    write_file_atomically(file, "first");
    EXPECT_EQ(slurp(file), "first");
    ::chmod(file.c_str(), 0640);
    write_file_atomically(file, std::string(200'000, 'x'));  // beyond one buffer
    EXPECT_EQ(slurp(file), std::string(200'000, 'x'));
    EXPECT_EQ(fs::status(file).permissions() & fs::perms::all, fs::perms(0640));  // kept
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(IoTest, AtomicWriteIntoAMissingFolderFails) {
    const fs::path file = dir_ / "no" / "such" / "folder" / "cube.obj";
    const std::string msg = error_of<IoError>([&] { write_mesh(Mesh::from_soup(grid_cube(1)), file); });
    EXPECT_NE(msg.find(dir_.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
    // A path through a regular file.
    spit(dir_ / "plain", "x");
    EXPECT_NE(error_of<IoError>([&] { write_file_atomically(dir_ / "plain" / "x.stl", "y"); }).find("Not a directory"),
              std::string::npos);
    // A folder where the file should be.
    fs::create_directory(dir_ / "taken.glb");
    EXPECT_NE(error_of<IoError>([&] { write_file_atomically(dir_ / "taken.glb", "y"); }).find("Is a directory"),
              std::string::npos);
}

TEST_F(IoTest, AtomicWriteIntoAReadOnlyFolderLeavesTheOldFile) {
    const fs::path folder = dir_ / "ro", file = folder / "cube.stl";
    fs::create_directory(folder);
    write_file_atomically(file, "old");
    ::chmod(folder.c_str(), 0555);
    // root ignores permission bits; sysfs refuses even root, so that folder stands in for it.
    const bool root = ::geteuid() == 0;
    const fs::path target = root ? fs::path("/sys/easytoy_cube.stl") : file;
    const std::string msg = error_of<IoError>([&] { write_mesh(Mesh::from_soup(grid_cube(1)), target); });
    EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("Permission denied") != std::string::npos || msg.find("Read-only") != std::string::npos) << msg;
    EXPECT_EQ(slurp(file), "old");
}

TEST_F(IoTest, AtomicWriteThatFailsMidwayLeavesTheOldFile) {
    const fs::path file = dir_ / "spot.ply";
    write_file_atomically(file, "old");
    // A full disk, simulated with a file-size limit: write() fails with EFBIG halfway.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old_limit{};
    ::getrlimit(RLIMIT_FSIZE, &old_limit);
    rlimit small = old_limit;
    small.rlim_cur = 100'000;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string msg = error_of<IoError>([&] { write_mesh(read_mesh(kSpot).mesh, file); });
    ::setrlimit(RLIMIT_FSIZE, &old_limit);
    EXPECT_NE(msg.find("cannot write " + file.string() + ": File too large"), std::string::npos) << msg;
    EXPECT_EQ(slurp(file), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // no temp left

    // A writer that throws: the same exception comes out, the old file stays.
    EXPECT_THROW(write_file_atomically(file,
                                       [](std::ostream& out) {
                                           out << "half";
                                           throw InvalidInput("writer gave up");
                                       }),
                 InvalidInput);
    EXPECT_EQ(slurp(file), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST(IoWrite, UnknownExtensionAndNullMesh) {
    const Mesh cube = Mesh::from_soup(grid_cube(1));
    EXPECT_NE(error_of<IoError>([&] { write_mesh(cube, "/tmp/x.fbx"); }).find("unknown mesh format '.fbx'"),
              std::string::npos);
    EXPECT_THROW(write_glb({{"none", nullptr, {}, {}}}, "/tmp/none.glb"), InvalidInput);
}

}  // namespace
}  // namespace easytoy
