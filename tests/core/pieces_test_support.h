// Helpers of pieces_test.cpp: hand-built patches (planar polygons whose flat uv is their own xy,
// so every length is known exactly) and small readers for the exported files.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "core/pattern/patch.h"
#include "core/pattern/piece.h"

namespace easytoy::pieces_test {

constexpr double kPi = std::numbers::pi;

// A star-shaped polygon (CCW, boundary vertex i has source id sources[i]) fanned around its
// centroid. 3D position and flat uv per boundary point come from the two maps.
struct Built {
    Patch patch;
    FlatPatch flat;
};
inline Built fan_patch(int index, const std::vector<Vec2>& polygon, const std::vector<int>& seams,
                const std::vector<std::uint32_t>& sources,
                const std::function<Vec3(Vec2)>& to3d = [](Vec2 p) { return Vec3{p.x, p.y, 0}; },
                const std::function<Vec2(Vec2)>& to_uv = [](Vec2 p) { return p; }) {
    Built b;
    b.patch.index = index;
    Vec2 c;
    for (Vec2 p : polygon) c = c + (1.0 / static_cast<double>(polygon.size())) * p;
    const auto n = static_cast<std::uint32_t>(polygon.size());
    for (std::uint32_t i = 0; i < n; ++i) {
        b.patch.positions.push_back(to3d(polygon[i]));
        b.flat.uv.push_back(to_uv(polygon[i]));
        b.patch.source_vertex.push_back(sources[i]);
    }
    b.patch.positions.push_back(to3d(c));
    b.flat.uv.push_back(to_uv(c));
    b.patch.source_vertex.push_back(1'000'000 + static_cast<std::uint32_t>(index));
    std::vector<std::uint32_t> loop;
    for (std::uint32_t i = 0; i < n; ++i) {
        b.patch.triangles.push_back({i, (i + 1) % n, n});
        b.patch.source_face.push_back(i);
        loop.push_back(i);
    }
    b.patch.boundary_loops = {loop};
    b.patch.boundary_seam = {seams};
    return b;
}


inline double point_segment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double s = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
    return norm(p - (a + s * d));
}
inline double distance_to_polygon(Vec2 p, const std::vector<Vec2>& poly) {
    double best = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i) best = std::min(best, point_segment(p, poly[i], poly[(i + 1) % poly.size()]));
    return best;
}

// Two 200 × 300 rectangles side by side sharing seam 0 along x = 200, split into 30 edges there;
// B's flat uv is stretched by 1 % along the seam, so its side is 303 mm long.
inline std::pair<std::vector<Patch>, std::vector<FlatPatch>> two_rectangles() {
    std::vector<Vec2> a, b;
    std::vector<int> sa, sb;
    std::vector<std::uint32_t> ida, idb;
    // A: (0,0) -> (200,0) -> seam up x=200 -> (200,300) -> (0,300).
    a.push_back({0, 0}), sa.push_back(1), ida.push_back(100);
    for (int i = 0; i < 30; ++i) a.push_back({200, 10.0 * i}), sa.push_back(0), ida.push_back(static_cast<std::uint32_t>(i));
    a.push_back({200, 300}), sa.push_back(1), ida.push_back(30);
    a.push_back({0, 300}), sa.push_back(1), ida.push_back(101);
    // B: (200,0) -> (400,0) -> (400,300) -> (200,300) -> seam down x=200.
    b.push_back({200, 0}), sb.push_back(2), idb.push_back(0);
    b.push_back({400, 0}), sb.push_back(2), idb.push_back(200);
    b.push_back({400, 300}), sb.push_back(0), idb.push_back(201);
    for (int i = 30; i >= 1; --i) b.push_back({200, 10.0 * i}), sb.push_back(0), idb.push_back(static_cast<std::uint32_t>(i));
    // Only the edges along x = 200 are seam 0.
    sb[2] = 2;
    Built pa = fan_patch(0, a, sa, ida);
    Built pb = fan_patch(1, b, sb, idb, [](Vec2 p) { return Vec3{p.x, p.y, 0}; },
                         [](Vec2 p) { return Vec2{p.x, 1.01 * p.y}; });
    pa.flat.mean_edge_strain = 0.01, pa.flat.max_edge_strain = 0.02;
    pb.flat.mean_edge_strain = 0.005, pb.flat.max_edge_strain = 0.01;
    return {{pa.patch, pb.patch}, {pa.flat, pb.flat}};
}

inline std::vector<Vec2> rectangle(double w, double h, Vec2 at = {}) {
    return {at, at + Vec2{w, 0}, at + Vec2{w, h}, at + Vec2{0, h}};
}

inline Built plain(int index, const std::vector<Vec2>& poly, std::uint32_t first_id = 0) {
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < poly.size(); ++i) ids.push_back(first_id + static_cast<std::uint32_t>(i));
    return fan_patch(index, poly, std::vector<int>(poly.size(), -1), ids);
}

inline std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("easytoy_pieces_" + std::to_string(::getpid()) + "_" + name)).string();
}

inline bool have(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

inline std::string run(const std::string& command) {
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    if (!p) return out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    pclose(p);
    return out;
}

inline std::vector<PatternPiece> many_pieces(int count) {
    std::vector<Patch> patches;
    std::vector<FlatPatch> flats;
    for (int i = 0; i < count; ++i) {
        // Sizes from a fixed sequence; every piece a different rectangle so none is a duplicate.
        const double w = 40 + (i * 37) % 160 + 0.5 * i, h = 30 + (i * 53) % 120 + 0.25 * i;
        Built b = plain(i, rectangle(w, h, {10.0 * i, -5.0 * i}), static_cast<std::uint32_t>(10 * i));
        patches.push_back(b.patch);
        flats.push_back(b.flat);
    }
    return build_pieces(patches, flats);
}

// One 500 × 100 rectangle without seams (so nothing but its two lines crosses its sides).
inline std::vector<PatternPiece> long_piece() {
    Built b = plain(0, rectangle(500, 100));
    PieceOptions o;
    o.piece_names[0] = "Long";
    o.colors[0] = Color{200, 120, 80};
    return build_pieces({b.patch}, {b.flat}, o);
}

inline std::vector<double> numbers_in(const std::string& text) {
    std::vector<double> v;
    static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) v.push_back(std::stod(it->str()));
    return v;
}

// A PGM (P5, 8 bit) from pdftoppm -gray.
struct Gray {
    int w = 0, h = 0;
    std::vector<unsigned char> px;
    bool dark(int x, int y) const { return px[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] < 128; }
};
inline Gray read_pgm(const std::string& path) {
    Gray g;
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int maxval;
    in >> magic >> g.w >> g.h >> maxval;
    in.get();
    g.px.resize(static_cast<std::size_t>(g.w) * static_cast<std::size_t>(g.h));
    in.read(reinterpret_cast<char*>(g.px.data()), static_cast<std::streamsize>(g.px.size()));
    if (magic != "P5" || !in) g = {};
    return g;
}

}  // namespace easytoy::pieces_test
