// tests/core/io_test_support.h — helpers shared by io_test, soup_repair_test and atomic_file_test.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "core/mesh/io.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

namespace easytoy::test {

namespace fs = std::filesystem;

inline const fs::path kSpot = fs::path(EASYTOY_TESTDATA) / "spot.obj";
inline const fs::path kData = fs::path(EASYTOY_SOURCE_DIR) / "tests" / "data" / "io";

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void spit(const fs::path& p, std::string_view bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A fresh folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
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
inline std::string error_of(F&& f) {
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

inline bool has_warning(const MeshReadResult& r, std::string_view text) {
    for (const std::string& w : r.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

inline std::string warnings_of(const MeshReadResult& r) {
    std::string s;
    for (const std::string& w : r.warnings) s += "[" + w + "] ";
    return s;
}

// An axis-aligned cube of side `size` with n×n squares per side, each split into two triangles,
// outward, vertices shared.
inline TriangleSoup grid_cube(int n, double size = 10) {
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

inline std::string to_obj(const TriangleSoup& s) {
    std::string out;
    char buf[128];
    for (const Vec3& p : s.vertices) {
        std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
        out += buf;
    }
    for (const auto& t : s.triangles)
        out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    return out;
}

inline MeshReadResult read_obj_text(const std::string& text, const MeshReadOptions& options = {}) {
    return read_mesh_from_memory(text, "obj", "test.obj", options);
}

inline void expect_valid(const Mesh& m) {
    const MeshReport r = validate(m);
    EXPECT_TRUE(r.closed);
    EXPECT_TRUE(r.manifold);
    EXPECT_TRUE(r.outward);
    EXPECT_GT(r.volume, 0);
}

}  // namespace easytoy::test
