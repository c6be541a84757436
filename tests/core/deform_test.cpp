// Deformation tools (issue 7): geodesic disks, the disk's falloff and direction rule, the box
// FFD's identity and lattice edits, the recipe ops and their errors. Articulate is in
// deform_articulate_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/doc/command_registry.h"
#include "core/doc/commands/deform_commands.h"
#include "core/doc/document.h"
#include "core/mesh/normals.h"
#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/ops/deform_articulate.h"
#include "core/ops/deform_articulate_phases.h"
#include "core/ops/deform_box.h"
#include "core/ops/deform_check.h"
#include "core/ops/deform_disk.h"
#include "core/ops/deform_normals.h"
#include "core/ops/geodesic.h"
#include "core/util/errors.h"
#include "core/util/parallel.h"
#include "deform_test_support.h"

using namespace easytoy;
using namespace easytoy::test;
using nlohmann::json;

// --- geodesics ---

TEST(Geodesic, SphereMatchesTheGreatCircleDistance) {
    const Mesh& m = sphere50();
    const VertexId o = nearest_vertex(m, {0, 0, 50});
    const Vec3 po = normalized(m.position(o));
    const GeodesicDisk disk = geodesic_disk(m, o, 70.0);
    ASSERT_GT(disk.vertices.size(), 300u);
    EXPECT_EQ(disk.vertices.front(), o);
    EXPECT_EQ(disk.distances.front(), 0.0);
    double worst = 0;
    for (std::size_t i = 0; i < disk.vertices.size(); ++i) {
        const double exact = 50.0 * std::acos(std::clamp(dot(normalized(m.position(disk.vertices[i])), po), -1.0, 1.0));
        worst = std::max(worst, std::abs(disk.distances[i] - exact) / std::max(exact, 5.0));
        EXPECT_LE(disk.distances[i], 70.0);
        if (i) {
            EXPECT_GE(disk.distances[i], disk.distances[i - 1]);
        }
    }
    EXPECT_LT(worst, 0.01) << "relative error against the great circle";
    std::printf("sphere: worst relative geodesic error %.3g over %zu vertices\n", worst, disk.vertices.size());
    // Every vertex within the radius is in the disk (checked against the exact distance with a margin).
    std::size_t expected = 0;
    for (VertexId v : m.surface().vertices())
        if (50.0 * std::acos(std::clamp(dot(normalized(m.position(v)), po), -1.0, 1.0)) < 70.0 * 0.97) ++expected;
    EXPECT_GE(disk.vertices.size(), expected);
}

TEST(Geodesic, FlatFaceIsEuclideanAndTransformScalesDistances) {
    const Mesh cube = make_primitive(PrimitiveShape::Cube, {}, {100, 100, 100}, {.edge_mm = 4});
    const VertexId o = nearest_vertex(cube, {0, 0, 50});
    const GeodesicDisk disk = geodesic_disk(cube, o, 35.0);
    ASSERT_GT(disk.vertices.size(), 200u);
    double worst = 0;
    for (std::size_t i = 0; i < disk.vertices.size(); ++i)
        worst = std::max(worst, std::abs(disk.distances[i] - norm(cube.position(disk.vertices[i]) - cube.position(o))));
    EXPECT_LT(worst, 1e-9) << "exact on a flat face";
    std::printf("flat face: worst geodesic error %.3g mm over %zu vertices within 35 mm\n", worst, disk.vertices.size());
    // Twice the size in the world: twice the distances (the same vertices within twice the radius).
    const GeodesicDisk scaled = geodesic_disk(cube, o, 70.0, Affine::scaling({2, 2, 2}));
    ASSERT_EQ(scaled.vertices.size(), disk.vertices.size());
    for (std::size_t i = 0; i < disk.vertices.size(); ++i) EXPECT_NEAR(scaled.distances[i], 2 * disk.distances[i], 1e-9);
}

TEST(Geodesic, RefusesBadInput) {
    EXPECT_THROW(geodesic_disk(sphere50(), VertexId(10'000'000), 5.0), InvalidInput);
    EXPECT_THROW(geodesic_disk(sphere50(), VertexId(0), -1.0), InvalidInput);
}

// --- local disk ---

TEST(DiskDeform, FalloffIsThePapersFormula) {
    EXPECT_DOUBLE_EQ(disk_falloff(0, 10), 1.0);
    EXPECT_DOUBLE_EQ(disk_falloff(10, 10), 0.0);
    EXPECT_DOUBLE_EQ(disk_falloff(5, 10), 0.5625);  // ((1/2)² − 1)² = 9/16
    EXPECT_DOUBLE_EQ(disk_falloff(11, 10), 0.0);

    // Every vertex moves along O's normal by magnitude · ((r'/r)² − 1)², r' its geodesic distance;
    // on the flat face of a cube r' is the Euclidean distance, known analytically.
    Mesh cube = make_primitive(PrimitiveShape::Cube, {}, {100, 100, 100}, {.edge_mm = 4});
    const VertexId o = nearest_vertex(cube, {0, 0, 50});
    const double r = 30, magnitude = 7;
    const DiskSelection disk(cube, o, r);
    EXPECT_NEAR(norm(disk.normal_world() - Vec3{0, 0, 1}), 0, 1e-9);
    const std::vector<Vec3> before = positions(cube);
    disk.apply(cube, magnitude);
    std::size_t moved = 0;
    double worst_formula = 0, worst_analytic = 0;
    for (VertexId v : cube.surface().vertices()) {
        const Vec3 d = cube.position(v) - before[v.idx()];
        const double euclid = norm(before[v.idx()] - before[o.idx()]);
        EXPECT_NEAR(d.x, 0, 1e-12);
        EXPECT_NEAR(d.y, 0, 1e-12);
        const auto it = std::find(disk.vertices().begin(), disk.vertices().end(), v);
        if (it == disk.vertices().end()) {
            EXPECT_EQ(d.z, 0.0);
            if (euclid < 0.97 * r) ADD_FAILURE() << "vertex at " << euclid << " mm left out of the disk";
            continue;
        }
        ++moved;
        const double rp = disk.distances()[static_cast<std::size_t>(it - disk.vertices().begin())];
        const double q = (rp / r) * (rp / r) - 1;
        worst_formula = std::max(worst_formula, std::abs(d.z - magnitude * q * q));
        const double qa = (euclid / r) * (euclid / r) - 1;
        worst_analytic = std::max(worst_analytic, std::abs(d.z - magnitude * qa * qa));
    }
    EXPECT_GT(moved, 100u);
    EXPECT_LT(worst_formula, 1e-12);
    EXPECT_LT(worst_analytic, 1e-9 * magnitude);
    EXPECT_EQ(cube.position(o).z - before[o.idx()].z, magnitude);
    EXPECT_TRUE(validate(cube).ok);
}

TEST(DiskDeform, SphereFalloffAgainstTheGreatCircle) {
    Mesh m = sphere50();
    const VertexId o = nearest_vertex(m, {0, 0, 50});
    const Vec3 po = m.position(o), n = normalized(po);
    const double r = 40, magnitude = -5;  // an intrusion
    const DiskSelection disk(m, o, r);
    const std::vector<Vec3> before = positions(m);
    disk.apply(m, magnitude);
    double worst = 0;
    for (std::size_t i = 0; i < disk.vertices().size(); ++i) {
        const VertexId v = disk.vertices()[i];
        const double gc = 50.0 * std::acos(std::clamp(dot(normalized(before[v.idx()]), n), -1.0, 1.0));
        const Vec3 d = m.position(v) - before[v.idx()];
        EXPECT_NEAR(norm(d - dot(d, disk.normal_world()) * disk.normal_world()), 0, 1e-12);
        worst = std::max(worst, std::abs(dot(d, disk.normal_world()) - magnitude * disk_falloff(gc, r)));
    }
    EXPECT_LT(worst, 0.03 * std::abs(magnitude));
    EXPECT_TRUE(validate(m).ok);
}

TEST(DiskDeform, HalfPlaneRuleSetsTheSign) {
    const Vec2 n{0.8, 0.1};
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({10, 0}, n), 10.0);
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({-10, 0}, n), -10.0);
    // The length of the drag is the magnitude, its half-plane the sign: a drag mostly along the
    // dividing line still extrudes by its whole length.
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({-0.5, 10}, n), std::hypot(0.5, 10));
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({-3, -10}, n), -std::hypot(3, 10));
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({0, 0}, n), 0.0);
    // A normal pointing at the viewer: up extrudes, down intrudes.
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({0, 4}, {0.01, 0.02}), 4.0);
    EXPECT_DOUBLE_EQ(disk_drag_magnitude({0, -4}, {0.01, 0.02}), -4.0);
}

TEST(DiskDeform, UpdatesOnlyTheDiskAndItsNormals) {
    Mesh m = sphere50();
    const DiskSelection disk(m, nearest_vertex(m, {50, 0, 0}), 15.0);
    std::vector<Vec3> normals = vertex_normals(m);
    disk.apply(m, 4);
    disk.update_normals(m, normals);
    const std::vector<Vec3> fresh = vertex_normals(m);
    for (VertexId v : m.surface().vertices()) EXPECT_NEAR(norm(normals[v.idx()] - fresh[v.idx()]), 0, 1e-12);
    // Applying again replaces the previous magnitude; zero gives the original back exactly.
    disk.apply(m, 0);
    const std::vector<Vec3> a = positions(m), b = positions(sphere50());
    EXPECT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
}

TEST(DiskDeform, RecipeExtrudesAndIntrudesByTheHalfPlane) {
    for (const double du : {8.0, -8.0}) {
        Document doc;
        step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 2.5}});
        const MeshPtr before = doc.object("ball").mesh;
        // At (40, 0) the normal is about (0.8, 0, 0.6): its projection points right.
        step(doc, {{"op", "deform_disk"}, {"center", {40, 0}}, {"radius", 20}, {"drag", {du, 6}}});
        const Mesh& after = *doc.object("ball").mesh;
        const VertexId o = nearest_vertex(*before, {40, 0, 30});
        const Vec3 d = after.position(o) - before->position(o);
        const Vec3 n = normalized(before->position(o));
        EXPECT_NEAR(dot(d, n), (du > 0 ? 1 : -1) * 10.0, 0.05) << du;  // |drag| = 10
        EXPECT_TRUE(doc.object("ball").source_curve.empty());
        ASSERT_TRUE(doc.undo());
        EXPECT_EQ(doc.object("ball").mesh.get(), before.get());
    }
}

TEST(DiskDeform, ExtremeIntrusionIsFlaggedAndUndoable) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 4}});
    const MeshPtr before = doc.object("ball").mesh;
    std::vector<std::string> warnings;
    StepContext ctx;
    ctx.warnings = &warnings;
    // Pushing the front 150 mm in goes through the back of a 100 mm ball.
    doc.execute(CommandRegistry::builtin().make(
        {{"op", "deform_disk"}, {"center", {0, 0}}, {"radius", 30}, {"drag", {0, -150}}}, doc, ctx));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("intersects itself"), std::string::npos) << warnings[0];
    EXPECT_GT(validate(*doc.object("ball").mesh).self_intersections, 0u);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.object("ball").mesh.get(), before.get());
    EXPECT_EQ(count_moved_self_intersections(*before, faces_around(*before, {VertexId(0), VertexId(1)})), 0u);
    // The check of a large moved part polls the progress callback, which can cancel it.
    std::vector<FaceId> all(before->surface().faces().begin(), before->surface().faces().end());
    int polls = 0;
    const Progress count_only = [&](double) { return ++polls, true; };
    EXPECT_EQ(count_moved_self_intersections(*before, all, {.progress = count_only}), 0u);
    EXPECT_GT(polls, 0);
    const Progress cancel = [](double) { return false; };
    EXPECT_THROW(count_moved_self_intersections(*before, all, {.progress = cancel}), OperationCancelled);
}

// --- box ---

TEST(BoxDeform, UnmovedLatticeIsTheIdentity) {
    Mesh m = sphere50();
    const Affine to_view = Affine::rotation_deg({10, 20, 30});
    BoxLattice lattice = make_box_lattice(m, to_view, {0, 0}, {1, 1});
    // 4 points on each long side, 2 on each short one (a ball's sides are nearly equal).
    EXPECT_EQ(lattice.nu() * lattice.nv(), 8);
    EXPECT_EQ(std::min(lattice.nu(), lattice.nv()), 2);
    const BoxSelection box(m, to_view, lattice);
    EXPECT_EQ(box.vertices().size(), m.num_vertices());
    // A point dragged onto its own place is unmoved.
    lattice.set_point(1, 0, lattice.rest(1, 0));
    EXPECT_FALSE(lattice.moved());
    box.apply(m, lattice);
    const std::vector<Vec3> a = positions(m), b = positions(sphere50());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
    // The map of the rest lattice is the identity everywhere.
    EXPECT_EQ(lattice.map({3.25, -7.5}), (Vec2{3.25, -7.5}));
}

TEST(BoxDeform, DefaultLatticeHasFourPointsOnTheLongSides) {
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 5});
    const BoxLattice along = make_box_lattice(arm, {}, {0, 0}, {0, 1});
    EXPECT_EQ(along.nu(), 4);
    EXPECT_EQ(along.nv(), 2);
    EXPECT_NEAR(along.length_u(), 108, 1e-9);  // 100 mm and 4% on each side
    const BoxLattice across = make_box_lattice(arm, {}, {0, 0}, {1, 0});
    EXPECT_EQ(across.nu(), 2);
    EXPECT_EQ(across.nv(), 4);
}

TEST(BoxDeform, TranslationElevationAndReduction) {
    Mesh m = sphere50();
    BoxLattice lattice = make_box_lattice(m, {}, {-1, 0}, {1, 0});
    const BoxSelection box(m, {}, lattice);
    // Moving every control point by the same offset translates (partition of unity).
    for (int i = 0; i < lattice.nu(); ++i)
        for (int j = 0; j < lattice.nv(); ++j) lattice.set_point(i, j, lattice.point(i, j) + Vec2{5, -2});
    box.apply(m, lattice);
    for (VertexId v : m.surface().vertices()) {
        const Vec3 d = m.position(v) - sphere50().position(v);
        EXPECT_NEAR(d.x, 5, 1e-9);
        EXPECT_NEAR(d.y, -2, 1e-9);
        EXPECT_EQ(d.z, 0.0);
    }
    // Elevation keeps the map; reducing after elevating gives the lattice back.
    BoxLattice l2 = make_box_lattice(m, {}, {-1, 0}, {1, 0});
    l2.set_point(1, 1, l2.point(1, 1) + Vec2{0, 12});
    l2.set_point(2, 0, l2.point(2, 0) + Vec2{-3, -6});
    const BoxLattice original = l2;
    l2.elevate(true);
    EXPECT_EQ(l2.nu(), 5);
    l2.elevate(false);
    EXPECT_EQ(l2.nv(), 3);
    for (double s = 0; s <= 1; s += 0.125)
        for (double t = 0; t <= 1; t += 0.25)
            EXPECT_LT(norm(l2.displacement_at({s, t}) - original.displacement_at({s, t})), 1e-12);
    l2.reduce(true);
    l2.reduce(false);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 2; ++j) EXPECT_LT(norm(l2.displacement(i, j) - original.displacement(i, j)), 1e-9);
    EXPECT_THROW(l2.reduce(false), InvalidInput);
}

namespace {
// B_i^n(x) from its closed form, C(n, i) xⁱ (1 − x)ⁿ⁻ⁱ (not the program's de Casteljau recurrence).
double bernstein_closed(int n, int i, double x) {
    double c = 1;
    for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
    return c * std::pow(x, i) * std::pow(1 - x, n - i);
}
}  // namespace

// The drag's fast path (per-vertex weights stored once, summed over both cores) moves every vertex
// where the tensor-product Bézier map, evaluated from scratch, sends it; also when the lattice has
// another size than the one the selection was made for, and with one thread or two alike.
TEST(BoxDeform, FastPathEqualsTheLatticeEvaluatedAgainOnRandomLattices) {
    const Mesh& rest = sphere50();
    std::mt19937 rng(2025);
    std::uniform_real_distribution<double> u(-12, 12);
    const Affine to_view =
        Affine::translation({3, -4, 5}).compose(Affine::rotation_deg({25, -40, 70})).compose(Affine::scaling({1.3, 0.8, 1.1}));
    const Affine from_view = to_view.inverse();
    for (const auto [nu, nv, enu, env] : {std::array{4, 2, 4, 2}, std::array{5, 3, 5, 3}, std::array{7, 6, 7, 6}, std::array{4, 2, 6, 3}}) {
        const BoxLattice shape = make_box_lattice(rest, to_view, {-3, 1}, {4, 5}, nu, nv);
        BoxLattice lattice = make_box_lattice(rest, to_view, {-3, 1}, {4, 5}, enu, env);
        const BoxSelection box(rest, to_view, shape);
        ASSERT_EQ(box.vertices().size(), rest.num_vertices());
        for (int i = 0; i < enu; ++i)
            for (int j = 0; j < env; ++j) lattice.set_point(i, j, lattice.rest(i, j) + Vec2{u(rng), u(rng)});
        std::vector<std::vector<Vec3>> results;
        for (unsigned threads : {1u, 2u}) {
            set_parallel_threads(threads);
            Mesh m = rest;
            box.apply(m, lattice);
            double worst = 0;
            for (VertexId v : box.vertices()) {
                const Vec3 p = to_view.apply(rest.position(v));
                const Vec2 st = lattice.box_coordinates({p.x, p.y});
                Vec2 d{};
                for (int i = 0; i < enu; ++i)
                    for (int j = 0; j < env; ++j)
                        d = d + (bernstein_closed(enu - 1, i, st.x) * bernstein_closed(env - 1, j, st.y)) * lattice.displacement(i, j);
                const Vec3 want = from_view.apply({p.x + d.x, p.y + d.y, p.z});
                worst = std::max(worst, norm(m.position(v) - want));
            }
            EXPECT_LT(worst, 1e-9) << nu << "x" << nv << " applied as " << enu << "x" << env << ", " << threads << " threads";
            results.push_back(positions(m));
        }
        EXPECT_EQ(results[0], results[1]);  // the same bits on one core or two
        // The normals of the whole deformed mesh, updated in place, are the recomputed ones.
        Mesh m = rest;
        box.apply(m, lattice);
        std::vector<VertexId> all(m.surface().vertices().begin(), m.surface().vertices().end());
        std::vector<Vec3> normals = vertex_normals(rest);
        NormalPatch(m, all).update(m, normals);
        const std::vector<Vec3> fresh = vertex_normals(m);
        double worst = 0;
        for (VertexId v : all) worst = std::max(worst, norm(normals[v.idx()] - fresh[v.idx()]));
        EXPECT_LT(worst, 1e-12);
    }
    set_parallel_threads(0);
}

TEST(BoxDeform, RecipeDragsAControlPoint) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 3}});
    const MeshPtr before = doc.object("ball").mesh;
    // Axis along u: the box is about [−54, 54]²; 4 points on the long sides (both sides equal here).
    step(doc, {{"op", "deform_box"}, {"object", "ball"}, {"axis", {{-60, 0}, {60, 0}}}, {"drags", json::array()}});
    for (VertexId v : before->surface().vertices())
        EXPECT_EQ(doc.object("ball").mesh->position(v), before->position(v));
    step(doc, {{"op", "deform_box"}, {"object", "ball"}, {"axis", {{-60, 0}, {60, 0}}},
               {"drags", {{{"from", {54, 54}}, {"to", {70, 70}}}}}});
    const Mesh& after = *doc.object("ball").mesh;
    const VertexId corner = nearest_vertex(*before, {35.355, 35.355, 0});
    EXPECT_GT(after.position(corner).x, before->position(corner).x + 1);
    EXPECT_GT(after.position(corner).y, before->position(corner).y + 1);
    EXPECT_EQ(after.position(corner).z, before->position(corner).z);
    // A finer grid is accepted.
    step(doc, {{"op", "deform_box"}, {"object", "ball"}, {"axis", {{0, -1}, {0, 1}}}, {"grid", {5, 3}},
               {"drags", {{{"from", {0, 0}}, {"to", {0, 10}}}}}});
}

// --- bad input leaves the document unchanged ---

TEST(DeformCommands, BadInputNamesWhatAndWhere) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {60, 60, 60}}, {"edge_mm", 4}});
    const MeshPtr mesh = doc.object("ball").mesh;
    const std::size_t history = doc.history().undo_count();
    auto expect_error = [&](const json& s, const std::string& text) {
        StepContext ctx;
        try {
            doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
            ADD_FAILURE() << "no error for " << s.dump();
        } catch (const InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
        EXPECT_EQ(doc.object("ball").mesh.get(), mesh.get());
        EXPECT_EQ(doc.history().undo_count(), history);
    };
    expect_error({{"op", "deform_disk"}, {"center", {200, 0}}, {"radius", 5}, {"drag", {1, 0}}},
                 "the disk's centre [200, 0] is not on any visible object");
    expect_error({{"op", "deform_disk"}, {"center", {0, 0}}, {"radius", 0}, {"drag", {1, 0}}}, "radius");
    expect_error({{"op", "deform_disk"}, {"center", {0, 0}}, {"radius", 5}}, "missing field \"drag\"");
    expect_error({{"op", "deform_disk"}, {"center", {0, 0}}, {"radius", 5}, {"drag", {1, 0}}, {"radus", 1}},
                 "unknown field \"radus\"");
    expect_error({{"op", "deform_articulate"}, {"joint", {100, 0}}, {"bone_end", {0, 20}}, {"to", {10, 20}}},
                 "the joint [100, 0] is not on any visible object");
    expect_error({{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 0}}, {"to", {10, 20}}}, "bone_end");
    expect_error({{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 20}}, {"to", {10, 20}},
                  {"region", {{200, 200}, {201, 200}, {201, 201}}}},
                 "(object \"ball\", field \"region\")");
    expect_error({{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 20}}, {"to", {10, 20}},
                  {"through", true}},
                 "field \"through\" needs a \"region\"");
    expect_error({{"op", "deform_box"}, {"object", "ball"}, {"axis", {{5, 5}, {5, 5}}}, {"drags", json::array()}},
                 "field \"axis\" needs two different points");
    expect_error({{"op", "deform_box"}, {"object", "nope"}, {"axis", {{0, 0}, {1, 0}}}, {"drags", json::array()}},
                 "nope");
    expect_error({{"op", "deform_box"}, {"object", "ball"}, {"axis", {{0, 0}, {1, 0}}},
                  {"drags", {{{"from", {0, 0}}, {"to", {1, 1}}}}}},
                 "drag 0: no control point of the box near [0, 0]");
    expect_error({{"op", "deform_box"}, {"object", "ball"}, {"axis", {{0, 0}, {1, 0}}}, {"grid", {1, 2}},
                  {"drags", json::array()}},
                 "field \"grid\"[0]");
}
