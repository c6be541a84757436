// src/core/pattern/nest_backend.cpp — see nest_backend.h. Compiled as C++17 (src/core/CMakeLists.txt).
#include "core/pattern/nest_backend.h"

#define LIBNEST2D_GEOMETRIES_clipper
#define LIBNEST2D_OPTIMIZER_nlopt
#define LIBNEST2D_THREADING_std
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-variable"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wdeprecated-copy"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
#pragma GCC diagnostic ignored "-Wextra"
#include <libnest2d/libnest2d.hpp>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace easytoy::nest_backend {

namespace {
// libnest2d's Clipper backend counts 10^6 units a millimetre (CoordType::MM_IN_COORDS).
constexpr double kUnits = 1e6;
libnest2d::Coord units(double mm) { return libnest2d::Coord(std::llround(mm * kUnits)); }
}  // namespace

std::vector<Placed> nest(const std::vector<std::vector<std::array<double, 2>>>& polygons, double bin_w_mm,
                         double bin_h_mm, double gap_mm, int first, bool roll) {
    std::vector<libnest2d::Item> items;
    items.reserve(polygons.size() + 1);
    for (const auto& polygon : polygons) {
        // libnest2d wants clockwise, closed contours.
        ClipperLib::Path path;
        for (auto it = polygon.rbegin(); it != polygon.rend(); ++it) path.push_back({units((*it)[0]), units((*it)[1])});
        if (path.size() < 3) throw std::runtime_error("nest: an outline has fewer than 3 points");
        path.push_back(path.front());
        // By its convex hull: libnest2d's no-fit polygons are those of convex shapes (run on a
        // concave outline, they let the teddy's pieces overlap by up to 470 mm²).
        ClipperLib::Polygon shape;
        shape.Contour = std::move(path);
        items.emplace_back(libnest2d::shapelike::convexHull(shape));
    }
    if (first >= 0 && std::size_t(first) < items.size()) items[std::size_t(first)].priority(1);
    // The bin is a box centred on the origin.
    const libnest2d::Box bin(units(bin_w_mm), units(bin_h_mm));
    libnest2d::NestConfig<libnest2d::NfpPlacer, libnest2d::FirstFitSelection> config;
    config.placer_config.parallel = false;
    // Its default accuracy (0.65) took 0.65 s on the teddy's pieces; 0.3 takes 0.13 s for the
    // same 2 pages (0.3-1.0 and all four corner/centre alignments measured: 2 pages each).
    config.placer_config.accuracy = 0.3f;
    if (roll) {
        using Config = libnest2d::NfpPlacer::Config;
        config.placer_config.rotations = {0.0, libnest2d::Pi};
        config.placer_config.starting_point = Config::Alignment::BOTTOM_LEFT;
        // The pile must fit the bin (its size: overfit), then is moved to the bottom left.
        config.placer_config.alignment = Config::Alignment::BOTTOM_LEFT;
        const double lo_x = -bin_w_mm / 2 * kUnits, lo_y = -bin_h_mm / 2 * kUnits;
        const double hi_x = bin_w_mm / 2 * kUnits, hi_y = bin_h_mm / 2 * kUnits;
        const double scale = bin_h_mm * kUnits;
        // The lowest top first, then the leftmost; outside the bin costs more than any place in it.
        config.placer_config.object_function = [=](const libnest2d::Item& item) {
            const auto bb = item.boundingBox();
            const double x0 = double(bb.minCorner().X), y0 = double(bb.minCorner().Y);
            const double x1 = double(bb.maxCorner().X), y1 = double(bb.maxCorner().Y);
            double score = (y1 - lo_y) / scale + 1e-3 * (x0 - lo_x) / scale;
            const double out = std::max({0.0, lo_x - x0, x1 - hi_x, lo_y - y0, y1 - hi_y});
            if (out > 0) score += 10 + out / scale;
            return score;
        };
    }
    try {
        libnest2d::nest(items, bin, units(gap_mm), config);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("nest: ") + e.what());
    }
    std::vector<Placed> out(polygons.size());
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        const libnest2d::Item& item = items[i];
        Placed& p = out[i];
        p.bin = item.binId();
        p.quarter_turns = int(std::lround(double(item.rotation()) / (M_PI / 2))) & 3;
        p.offset = {double(item.translation().X) / kUnits + bin_w_mm / 2, double(item.translation().Y) / kUnits + bin_h_mm / 2};
    }
    return out;
}

}  // namespace easytoy::nest_backend
