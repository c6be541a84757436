// Primitives: closed, outward, uniform, and exactly on their analytic surfaces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/util/errors.h"

using namespace easytoy;

namespace {

double edge_cv(const Mesh& m) {
    const SurfaceMesh& sm = m.surface();
    double sum = 0, sum2 = 0;
    for (EdgeId e : sm.edges()) {
        const double l = norm(m.position(sm.vertex(e, 0)) - m.position(sm.vertex(e, 1)));
        sum += l;
        sum2 += l * l;
    }
    const double n = static_cast<double>(sm.number_of_edges());
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

void expect_valid(const Mesh& m) {
    MeshReport r = validate(m);
    EXPECT_TRUE(r.ok) << r.to_json().dump();
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.genus, 0);
}

}  // namespace

TEST(Primitive, SphereIsExactAndUniform) {
    const Vec3 c{10, -5, 3};
    Mesh m = make_primitive(PrimitiveShape::Sphere, c, {40, 40, 40});
    expect_valid(m);
    for (VertexId v : m.surface().vertices()) EXPECT_NEAR(norm(m.position(v) - c), 20.0, 1e-9);
    EXPECT_LE(edge_cv(m), 0.35);
    // A polyhedron inscribed in the sphere: volume a little under 4/3 π r³.
    const double exact = 4.0 / 3.0 * std::numbers::pi * 8000.0;
    MeshReport r = validate(m);
    EXPECT_LT(r.volume, exact);
    EXPECT_GT(r.volume, 0.99 * exact);
}

TEST(Primitive, EllipsoidFollowsSizePerAxis) {
    Mesh m = make_primitive(PrimitiveShape::Sphere, {}, {60, 30, 20});
    expect_valid(m);
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        EXPECT_NEAR(p.x * p.x / 900 + p.y * p.y / 225 + p.z * p.z / 100, 1.0, 1e-9);
    }
    EXPECT_LE(edge_cv(m), 0.35);
}

TEST(Primitive, CubeHasUniformTrianglesOnEveryFace) {
    Mesh m = make_primitive(PrimitiveShape::Cube, {}, {40, 20, 30});
    expect_valid(m);
    EXPECT_NEAR(validate(m).volume, 40.0 * 20 * 30, 1e-6);
    EXPECT_NEAR(validate(m).area, 2 * (40.0 * 20 + 20 * 30 + 40 * 30), 1e-6);
    EXPECT_LE(edge_cv(m), 0.35);
    EXPECT_GT(m.num_faces(), 1000u);  // not two slivers per side
}

TEST(Primitive, CylinderAndConeAreOnTheirSurfaces) {
    Mesh cyl = make_primitive(PrimitiveShape::Cylinder, {}, {30, 50, 30});
    expect_valid(cyl);
    EXPECT_LE(edge_cv(cyl), 0.35);
    for (VertexId v : cyl.surface().vertices()) {
        const Vec3 p = cyl.position(v);
        const bool cap = std::abs(std::abs(p.y) - 25) < 1e-9;
        if (!cap) EXPECT_NEAR(std::hypot(p.x, p.z), 15.0, 1e-9);
        else EXPECT_LE(std::hypot(p.x, p.z), 15.0 + 1e-9);
    }
    const double vcyl = validate(cyl).volume, exact = std::numbers::pi * 225 * 50;
    EXPECT_NEAR(vcyl / exact, 1.0, 0.01);

    Mesh cone = make_primitive(PrimitiveShape::Cone, {}, {30, 40, 30});
    expect_valid(cone);
    EXPECT_LE(edge_cv(cone), 0.35);
    const double vcone = validate(cone).volume, exact_cone = std::numbers::pi * 225 * 40 / 3;
    EXPECT_NEAR(vcone / exact_cone, 1.0, 0.02);
}

TEST(Primitive, EdgeOptionControlsResolution) {
    Mesh coarse = make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, {.edge_mm = 4});
    Mesh fine = make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, {.edge_mm = 2});
    expect_valid(coarse);
    expect_valid(fine);
    EXPECT_NEAR(static_cast<double>(fine.num_faces()) / coarse.num_faces(), 4.0, 0.8);
}

TEST(Primitive, RefusesBadSizes) {
    EXPECT_THROW(make_primitive(PrimitiveShape::Cube, {}, {0, 1, 1}), InvalidInput);
    EXPECT_THROW(make_primitive(PrimitiveShape::Cube, {}, {-1, 1, 1}), InvalidInput);
    EXPECT_THROW(make_primitive(PrimitiveShape::Cube, {}, {NAN, 1, 1}), InvalidInput);
    EXPECT_THROW(make_primitive(PrimitiveShape::Sphere, {}, {1e6, 1e6, 1e6}, {.edge_mm = 0.01}), InvalidInput);
    EXPECT_THROW(parse_primitive_shape("torus"), InvalidInput);
}

// The window's cube (40 mm, the default edge of 1 mm): a closed box of exactly 40³ mm³ whose
// vertices all lie on its six sides, with no vertex where thousands of edges fan in (splitting two
// triangles a side down to 1 mm made such fans, which made the remeshing ten times slower).
TEST(Primitive, DefaultCubeIsTheBoxWithEvenTriangles) {
    Mesh m = make_primitive(PrimitiveShape::Cube, {5, 0, -5}, {40, 40, 40});
    expect_valid(m);
    const MeshReport r = validate(m);
    EXPECT_NEAR(r.volume, 64000.0, 1e-6);
    EXPECT_NEAR(r.area, 6 * 1600.0, 1e-6);
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v) - Vec3{5, 0, -5};
        const double outer = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        EXPECT_NEAR(outer, 20.0, 1e-9);
    }
    std::size_t most = 0;
    for (VertexId v : m.surface().vertices()) most = std::max<std::size_t>(most, m.surface().degree(v));
    EXPECT_LE(most, 12u);
    EXPECT_LE(edge_cv(m), 0.2);
    // About the sides' area over an equilateral triangle of 1 mm (0.433 mm²): 22k.
    EXPECT_GT(m.num_faces(), 11'000u);
    EXPECT_LT(m.num_faces(), 44'000u);
}

// The remeshing polls the progress callback all along (the window's progress dialog and Cancel
// rely on it), the polls do not change the shape, and a "stop" cancels.
TEST(Primitive, PollsProgressAndCancels) {
    int calls = 0;
    double lowest = 1, highest = 0;
    PrimitiveOptions o;
    o.progress = [&](double f) {
        ++calls;
        lowest = std::min(lowest, f), highest = std::max(highest, f);
        return true;
    };
    const Mesh polled = make_primitive(PrimitiveShape::Cube, {}, {40, 40, 40}, o);
    EXPECT_GT(calls, 20);  // not just between the phases
    EXPECT_GE(lowest, 0.0);
    EXPECT_LE(highest, 1.0);
    const Mesh plain = make_primitive(PrimitiveShape::Cube, {}, {40, 40, 40});
    ASSERT_EQ(polled.num_vertices(), plain.num_vertices());
    ASSERT_EQ(polled.num_faces(), plain.num_faces());
    for (VertexId v : plain.surface().vertices()) ASSERT_EQ(polled.position(v), plain.position(v));

    for (int stop_at : {1, 5, calls / 2, calls - 1}) {
        int seen = 0;
        o.progress = [&](double) { return ++seen < stop_at; };
        EXPECT_THROW(make_primitive(PrimitiveShape::Cube, {}, {40, 40, 40}, o), OperationCancelled) << stop_at;
        EXPECT_EQ(seen, stop_at);
    }
    o.progress = [](double) { return false; };
    EXPECT_THROW(make_primitive(PrimitiveShape::Sphere, {}, {40, 40, 40}, o), OperationCancelled);
}
