#include "core/mesh/near_faces.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace easytoy {

namespace {

struct Cell {
    std::int64_t x, y, z;
    bool operator==(const Cell&) const = default;
};

struct CellHash {
    std::size_t operator()(const Cell& c) const {
        const auto h = static_cast<std::uint64_t>(c.x) * 73856093u ^ static_cast<std::uint64_t>(c.y) * 19349663u ^
                       static_cast<std::uint64_t>(c.z) * 83492791u;
        return static_cast<std::size_t>(h);
    }
};

}  // namespace

std::vector<FaceId> faces_near_points(const Mesh& mesh, std::span<const Vec3> points, double radius) {
    std::vector<FaceId> out;
    if (points.empty() || !(radius > 0) || !std::isfinite(radius)) return out;
    // Cells of side `radius`: a face point x within `radius` of p lies in p's cell or one of its
    // 26 neighbours, so marking those and testing the cells of each face's bounding box misses no
    // face. The origin is the first point, so the cell indices stay small.
    const Vec3 origin = points.front();
    const double inv = 1.0 / radius;
    auto cell_of = [&](double v, double o) { return static_cast<std::int64_t>(std::floor((v - o) * inv)); };
    std::unordered_set<Cell, CellHash> marked;
    marked.reserve(27 * points.size());
    for (Vec3 p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        const Cell c{cell_of(p.x, origin.x), cell_of(p.y, origin.y), cell_of(p.z, origin.z)};
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) marked.insert({c.x + dx, c.y + dy, c.z + dz});
    }
    if (marked.empty()) return out;
    // A face whose box spans more cells than this is kept without looking (it is huge next to
    // the radius, and rare).
    constexpr std::int64_t kMaxCells = 64;
    for (FaceId f : mesh.surface().faces()) {
        const auto c = mesh.corners(f);
        const Vec3 a = mesh.position(c[0]), b = mesh.position(c[1]), d = mesh.position(c[2]);
        const Cell lo{cell_of(std::min({a.x, b.x, d.x}), origin.x), cell_of(std::min({a.y, b.y, d.y}), origin.y),
                      cell_of(std::min({a.z, b.z, d.z}), origin.z)};
        const Cell hi{cell_of(std::max({a.x, b.x, d.x}), origin.x), cell_of(std::max({a.y, b.y, d.y}), origin.y),
                      cell_of(std::max({a.z, b.z, d.z}), origin.z)};
        const std::int64_t nx = hi.x - lo.x + 1, ny = hi.y - lo.y + 1, nz = hi.z - lo.z + 1;
        bool near = nx > kMaxCells || ny > kMaxCells || nz > kMaxCells || nx * ny * nz > kMaxCells;
        for (std::int64_t x = lo.x; x <= hi.x && !near; ++x)
            for (std::int64_t y = lo.y; y <= hi.y && !near; ++y)
                for (std::int64_t z = lo.z; z <= hi.z && !near; ++z) near = marked.count({x, y, z}) > 0;
        if (near) out.push_back(f);
    }
    return out;
}

}  // namespace easytoy
