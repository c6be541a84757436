// Inflation: a disc becomes a sphere, r scales the depth, other shapes give valid solids.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

#include "core/mesh/validate.h"
#include "core/model/inflate.h"
#include "core/util/errors.h"

using namespace easytoy;

namespace {

std::vector<Vec2> circle(double radius, int n, Vec2 c = {}) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        p.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
    }
    return p;
}

std::vector<Vec2> star(double r_out, double r_in, int points, int per_edge) {
    std::vector<Vec2> corners;
    for (int i = 0; i < 2 * points; ++i) {
        const double a = std::numbers::pi * i / points + std::numbers::pi / 2;
        const double r = i % 2 ? r_in : r_out;
        corners.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::vector<Vec2> p;
    for (std::size_t i = 0; i < corners.size(); ++i)
        for (int k = 0; k < per_edge; ++k)
            p.push_back(corners[i] + (static_cast<double>(k) / per_edge) * (corners[(i + 1) % corners.size()] - corners[i]));
    return p;
}

void expect_valid(const Mesh& m, int genus = 0) {
    MeshReport r = validate(m);
    EXPECT_TRUE(r.ok) << r.to_json().dump();
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.genus, genus);
}

}  // namespace

TEST(Inflate, CircleWithThicknessOneIsASphere) {
    const double R = 50;
    Mesh m = inflate({circle(R, 400), {}}, {.thickness = 1.0});
    expect_valid(m);
    EXPECT_GT(m.num_faces(), 6000u);
    EXPECT_LT(m.num_faces(), 16000u);
    double worst = 0;
    for (VertexId v : m.surface().vertices()) worst = std::max(worst, std::abs(norm(m.position(v)) - R) / R);
    EXPECT_LE(worst, 0.015);
    const double exact = 4.0 / 3.0 * std::numbers::pi * R * R * R;
    EXPECT_NEAR(validate(m).volume / exact, 1.0, 0.02);
}

TEST(Inflate, HalfThicknessHalvesTheDepth) {
    const double R = 40;
    Mesh m = inflate({circle(R, 300), {}}, {.thickness = 0.5});
    expect_valid(m);
    auto [lo, hi] = m.bounds();
    EXPECT_NEAR(hi.z, 0.5 * R, 0.02 * 0.5 * R);
    EXPECT_NEAR(lo.z, -0.5 * R, 0.02 * 0.5 * R);
    // Every vertex on the ellipsoid x² + y² + (z/0.5)² = R².
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + 4 * p.z * p.z), R, 0.015 * R);
    }
}

TEST(Inflate, SilhouetteMatchesTheCurve) {
    const double R = 30;
    Mesh m = inflate({circle(R, 300), {}}, {});
    auto [lo, hi] = m.bounds();
    EXPECT_NEAR(hi.x - lo.x, 2 * R, 0.005 * 2 * R);
    EXPECT_NEAR(hi.y - lo.y, 2 * R, 0.005 * 2 * R);
    for (VertexId v : m.surface().vertices()) EXPECT_LE(std::hypot(m.position(v).x, m.position(v).y), R * 1.0001);
}

TEST(Inflate, RescaleThicknessIsExact) {
    Mesh a = inflate({circle(20, 200), {}}, {.thickness = 1.0});
    Mesh b = a;
    rescale_thickness(b, 1.0, 0.3);
    expect_valid(b);
    for (VertexId v : a.surface().vertices()) EXPECT_DOUBLE_EQ(b.position(v).z, 0.3 * a.position(v).z);
}

TEST(Inflate, StarAndConcaveShapesAreValid) {
    Mesh s = inflate({star(50, 20, 5, 20), {}}, {});
    expect_valid(s);
    rescale_thickness(s, 1.0, 0.3);
    expect_valid(s);
    // A letter-like C: a thick arc, concave on one side.
    std::vector<Vec2> c;
    for (int i = 0; i <= 60; ++i) {
        const double a = 0.6 + (2 * std::numbers::pi - 1.2) * i / 60;
        c.push_back({40 * std::cos(a), 40 * std::sin(a)});
    }
    for (int i = 60; i >= 0; --i) {
        const double a = 0.6 + (2 * std::numbers::pi - 1.2) * i / 60;
        c.push_back({22 * std::cos(a), 22 * std::sin(a)});
    }
    expect_valid(inflate({c, {}}, {.thickness = 0.6}));
}

TEST(Inflate, HoleMakesARing) {
    Mesh m = inflate({circle(40, 300), {circle(15, 200)}}, {});
    expect_valid(m, 1);
}

TEST(Inflate, RefusesBadCurves) {
    EXPECT_THROW(inflate({{{0, 0}, {1, 0}}, {}}), InvalidInput);
    EXPECT_THROW(inflate({circle(0.1, 20), {}}), InvalidInput);
    EXPECT_THROW(inflate({circle(10, 50), {}}, {.thickness = 0}), InvalidInput);
    std::vector<Vec2> bowtie = {{0, 0}, {20, 20}, {20, 0}, {0, 20}};
    EXPECT_THROW(inflate({bowtie, {}}), InvalidInput);
    EXPECT_THROW(inflate({circle(10, 50), {circle(5, 30, {30, 0})}}), InvalidInput);
    EXPECT_THROW(inflate({circle(10, 50), {circle(12, 60)}}), InvalidInput);
}
