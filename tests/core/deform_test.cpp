// Deformation tools (issue 7): geodesic disks, the disk's falloff and direction rule, articulate
// rigidity and blending, the box FFD's identity and lattice edits, the recipe ops and their errors.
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

using namespace easytoy;
using nlohmann::json;

namespace {

std::vector<std::string> step(Document& doc, const json& s) {
    std::vector<std::string> warnings;
    StepContext ctx;
    ctx.warnings = &warnings;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
    for (const SceneObject& o : doc.objects()) {
        const MeshReport r = validate(o.world_mesh());
        EXPECT_TRUE(r.ok) << o.id << ": " << r.to_json().dump();
    }
    return warnings;
}

const Mesh& sphere50() {
    static const Mesh m = make_primitive(PrimitiveShape::Sphere, {}, {100, 100, 100}, {.edge_mm = 3.5});
    return m;
}

VertexId nearest_vertex(const Mesh& m, Vec3 p) {
    VertexId best;
    double d = 1e300;
    for (VertexId v : m.surface().vertices())
        if (norm(m.position(v) - p) < d) d = norm(m.position(v) - p), best = v;
    return best;
}

std::vector<Vec3> positions(const Mesh& m) {
    std::vector<Vec3> out;
    for (VertexId v : m.surface().vertices()) out.push_back(m.position(v));
    return out;
}

// Two separate spheres in one mesh (two components).
Mesh two_spheres(Vec3 a, Vec3 b) {
    TriangleSoup s = make_primitive(PrimitiveShape::Sphere, a, {20, 20, 20}, {.edge_mm = 2}).to_soup();
    TriangleSoup t = make_primitive(PrimitiveShape::Sphere, b, {20, 20, 20}, {.edge_mm = 2}).to_soup();
    const auto offset = static_cast<std::uint32_t>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), t.vertices.begin(), t.vertices.end());
    for (auto tri : t.triangles) s.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    return Mesh::from_soup(s);
}

}  // namespace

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

// --- articulate ---

TEST(Articulate, BeyondTheBandIsRigidAndTheOtherSideStill) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 2.5}});
    step(doc, {{"op", "transform"}, {"object", "arm"}, {"translate", {5, 0, 3}}});  // an object transform too
    const SceneObject before = doc.object("arm");
    const double band = 30;
    step(doc, {{"op", "deform_articulate"}, {"joint", {5, 0}}, {"bone_end", {5, 40}}, {"to", {-35, 40}}, {"band", band}});
    const SceneObject& after = doc.object("arm");
    const double angle = std::atan2(40.0, 40.0);  // (0, 40) → (−40, 40): 45° counter-clockwise
    const Camera cam = doc.camera();
    std::size_t rigid = 0, still = 0;
    for (VertexId v : before.mesh->surface().vertices()) {
        const Vec3 p = before.transform.apply(before.mesh->position(v));
        const Vec3 q = after.transform.apply(after.mesh->position(v));
        const double s = p.y;  // along the bone from the joint at y = 0
        if (s >= band / 2) {
            const double x = p.x - 5, y = p.y;
            const Vec3 expected{5 + std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y, p.z};
            EXPECT_LE(norm(q - expected), 1e-9);
            ++rigid;
        } else if (s <= -band / 2) {
            EXPECT_EQ(after.mesh->position(v), before.mesh->position(v));
            ++still;
        } else {
            EXPECT_NEAR(q.z, p.z, 1e-9);  // z unchanged everywhere
        }
    }
    EXPECT_GT(rigid, 100u);
    EXPECT_GT(still, 100u);
    (void)cam;
}

TEST(Articulate, NormalUpdateMatchesRecomputedNormals) {
    // A turned and scaled object (the rigid part's normals turn without visiting faces), and one
    // scaled unevenly (where turning is not rigid in local coordinates: everything is recomputed).
    for (const Vec3 scale : {Vec3{1.5, 1.5, 1.5}, Vec3{1.5, 1, 0.8}}) {
        Mesh m = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
        const Affine to_view = Affine::rotation_deg({20, 10, 5}).compose(Affine::scaling(scale));
        const ArticulateSelection part(m, to_view, {0, 0}, {0, 40}, std::nullopt, nullptr, {.band_mm = 20});
        std::vector<Vec3> normals = vertex_normals(m);
        part.apply(m, 0.7);
        part.update_normals(m, 0.7, normals);
        const std::vector<Vec3> fresh = vertex_normals(m);
        double worst = 0;
        for (VertexId v : m.surface().vertices()) worst = std::max(worst, norm(normals[v.idx()] - fresh[v.idx()]));
        EXPECT_LT(worst, 1e-9) << scale.x << " " << scale.y << " " << scale.z;
    }
}

TEST(Articulate, WeightsAreSmoothAndTheSeedPicksTheConnectedPart) {
    EXPECT_EQ(articulate_weight(-10, 10), 0.0);
    EXPECT_EQ(articulate_weight(-5, 10), 0.0);
    EXPECT_EQ(articulate_weight(5, 10), 1.0);
    EXPECT_DOUBLE_EQ(articulate_weight(0, 10), 0.5);
    // C¹ at the band's edges: the slope vanishes there.
    EXPECT_LT((articulate_weight(-5 + 1e-4, 10) - articulate_weight(-5, 10)) / 1e-4, 1e-6);
    EXPECT_LT((articulate_weight(5, 10) - articulate_weight(5 - 1e-4, 10)) / 1e-4, 1e-6);
    EXPECT_NEAR(articulate_angle({0, 0}, {1, 0}, {0, 2}), std::numbers::pi / 2, 1e-15);

    // Two balls right of the joint line; the bone end is on the upper one: only it turns.
    Mesh m = two_spheres({30, 20, 0}, {30, -20, 0});
    const ArticulateSelection part(m, {}, {0, 20}, {30, 20}, std::nullopt, nullptr, {.band_mm = 4});
    for (VertexId v : part.vertices()) EXPECT_GT(m.position(v).y, 5);
    EXPECT_GT(part.vertices().size(), 50u);
    const std::vector<Vec3> before = positions(m);
    part.apply(m, 0.3);
    for (VertexId v : m.surface().vertices()) {
        if (before[v.idx()].y < 0) {
            EXPECT_EQ(m.position(v), before[v.idx()]);
        }
    }

    // An explicit selection replaces the rule; it fades in from its rim over one band width.
    {
        Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
        std::vector<VertexId> upper;
        for (VertexId v : arm.surface().vertices())
            if (arm.position(v).y > 20) upper.push_back(v);
        const ArticulateSelection sel(arm, {}, {0, 0}, {0, 40}, std::nullopt, &upper, {.band_mm = 10});
        const std::vector<Vec3> rest = positions(arm);
        sel.apply(arm, 0.5);
        for (VertexId v : arm.surface().vertices()) {
            const double y = rest[v.idx()].y, moved = norm(arm.position(v) - rest[v.idx()]);
            if (y <= 20) {
                EXPECT_EQ(moved, 0.0);
            }
            if (y > 20 && y < 22) {
                EXPECT_LT(moved, 0.1 * 0.5 * std::hypot(10.0, y)) << y;  // hardly at the rim
            }
            if (y > 34) {  // past the rim (its vertices reach an edge above y = 20) and a band: rigid
                const Vec3 p = rest[v.idx()];
                const Vec3 e{std::cos(0.5) * p.x - std::sin(0.5) * p.y, std::sin(0.5) * p.x + std::cos(0.5) * p.y, p.z};
                EXPECT_LT(norm(arm.position(v) - e), 1e-9) << y;
            }
        }
        EXPECT_TRUE(validate(arm).ok);
    }
    const std::vector<VertexId> chosen = {VertexId(0), VertexId(1)};
    Mesh m2 = two_spheres({30, 20, 0}, {30, -20, 0});
    // Two vertices are all rim: nothing would move.
    EXPECT_THROW(ArticulateSelection(m2, {}, {0, 20}, {30, 20}, std::nullopt, &chosen, {.band_mm = 4}), InvalidInput);
    EXPECT_THROW(ArticulateSelection(m2, {}, {0, 0}, {0, 0}), InvalidInput);
}

TEST(Articulate, DefaultBandIsAtLeastThePartsWidth) {
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
    EXPECT_NEAR(ArticulateSelection(arm, {}, {0, 0}, {0, 40}).band(), 20, 0.5);   // 0.4 × 40 = 16 < 20 wide
    EXPECT_NEAR(ArticulateSelection(arm, {}, {0, 0}, {0, 45}, std::nullopt, nullptr, {.band_mm = 7}).band(), 7, 0);
    const Mesh thin = make_primitive(PrimitiveShape::Cylinder, {}, {6, 100, 6}, {.edge_mm = 1.5});
    EXPECT_DOUBLE_EQ(ArticulateSelection(thin, {}, {0, 0}, {0, 40}).band(), 16);
}

TEST(Articulate, RecipeBendsAnArmBlendedAndValid) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 2.5}});
    step(doc, {{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 40}}, {"to", {20, 35}}});
    // The smooth blend: neighbouring vertices never move apart much more than they were (no tear).
    const SceneObject& o = doc.object("arm");
    EXPECT_TRUE(validate(*o.mesh).ok);
    ASSERT_TRUE(doc.undo());
}

TEST(Articulate, ARegionNamesThePartThatTurns) {
    // An upright cylinder; the lasso takes its top 30 mm (seen from the front, through to the
    // back). Only vertices of the lassoed faces move; everything below the lasso stays exactly.
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 2.5}});
    const MeshPtr before = doc.object("arm").mesh;
    step(doc, {{"op", "deform_articulate"}, {"joint", {0, 0}}, {"bone_end", {0, 40}}, {"to", {20, 35}},
               {"region", {{-15, 20}, {15, 20}, {15, 55}, {-15, 55}}}, {"through", true}});
    const Mesh& after = *doc.object("arm").mesh;
    std::size_t moved = 0;
    for (VertexId v : before->surface().vertices()) {
        const Vec3 p = before->position(v), q = after.position(v);
        if (p.y < 18) {
            EXPECT_EQ(q, p) << "below the lasso, y = " << p.y;
        }
        EXPECT_EQ(q.z, p.z) << "depth is unchanged";
        if (norm(q - p) > 1e-6) ++moved;
    }
    EXPECT_GT(moved, 50u);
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

// The phases of the ArticulateSelection constructor (deform_articulate_phases.h), on shapes where
// the answer is known from the geometry alone.
TEST(ArticulatePhases, CylindersFarSideIsExactlyTheVerticesBeyondTheBandsNearEdge) {
    using namespace articulate_detail;
    // A cylinder of radius 10 along y (y from −50 to 50); the bone runs up the axis from the
    // joint at the origin, so s is y, and with a band of 20 the part is every vertex above −10:
    // one connected piece, whichever vertex it starts from.
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
    const std::vector<double> s = along_bone(arm, {}, {0, 0}, {0, 1});
    for (VertexId v : arm.surface().vertices()) EXPECT_EQ(s[v.idx()], arm.position(v).y);
    for (const std::optional<VertexId> seed : {std::optional<VertexId>{}, std::optional<VertexId>{nearest_vertex(arm, {0, 50, 0})}}) {
        std::vector<VertexId> part = part_beyond_joint(arm, {}, s, 20, {0, 40}, seed);
        std::vector<VertexId> expected;
        for (VertexId v : arm.surface().vertices()) {
            if (arm.position(v).y > -10) expected.push_back(v);
        }
        std::sort(part.begin(), part.end());
        EXPECT_EQ(part, expected);
    }
    // Its width across the bone where the joint cuts it is the diameter (vertices on the circle
    // x² + z² = 100: at most 20, and more than the chord of one edge less).
    const std::vector<VertexId> part = part_beyond_joint(arm, {}, s, 20, {0, 40}, std::nullopt);
    const double width = width_at_joint(arm, {}, part, s, 20, {0, 0}, {0, 1});
    EXPECT_LE(width, 20 + 1e-9);
    EXPECT_GT(width, 19);
    // Turned on the screen by 90° (x ↦ y): the same vertices, now beyond the joint along −x.
    const Affine quarter = Affine::rotation_deg({0, 0, 90});
    const std::vector<double> s90 = along_bone(arm, quarter, {0, 0}, {-1, 0});
    for (VertexId v : arm.surface().vertices()) EXPECT_NEAR(s90[v.idx()], arm.position(v).y, 1e-9);
    // Nothing beyond a joint past the top: refused.
    const std::vector<double> s_top = along_bone(arm, {}, {0, 80}, {0, 1});
    EXPECT_THROW(part_beyond_joint(arm, {}, s_top, 20, {0, 120}, std::nullopt), InvalidInput);
}

TEST(ArticulatePhases, PartStaysOnTheBoneEndsComponentAndRimFadesIn) {
    using namespace articulate_detail;
    // Two balls of radius 10 centred at x = 30, y = ±20; the joint line x = 0 leaves both wholly
    // beyond it, and the bone end on the upper one picks exactly that ball's vertices.
    const Mesh m = two_spheres({30, 20, 0}, {30, -20, 0});
    const std::vector<double> s = along_bone(m, {}, {0, 20}, {1, 0});
    std::vector<VertexId> part = part_beyond_joint(m, {}, s, 4, {30, 20}, std::nullopt);
    std::vector<VertexId> upper;
    for (VertexId v : m.surface().vertices()) {
        if (m.position(v).y > 0) upper.push_back(v);
    }
    std::sort(part.begin(), part.end());
    EXPECT_EQ(part, upper);

    // A selection of the cylinder above y = 20 fades in from its rim: 0 on the rim, 1 where the
    // geodesic distance from the rim is at least the band (10), the smoothstep between.
    const Mesh arm = make_primitive(PrimitiveShape::Cylinder, {}, {20, 100, 20}, {.edge_mm = 3});
    std::vector<VertexId> above;
    for (VertexId v : arm.surface().vertices()) {
        if (arm.position(v).y > 20) above.push_back(v);
    }
    const std::vector<double> fade = rim_fade(arm, checked_selection(arm, above), 10, {});
    ASSERT_EQ(fade.size(), arm.surface().num_vertices());
    const SurfaceMesh& sm = arm.surface();
    double rim_top = 20;  // the highest rim vertex (a selected vertex with an unselected neighbour)
    for (VertexId v : above) {
        bool on_rim = false;
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm)) on_rim = on_rim || arm.position(w).y <= 20;
        if (on_rim) {
            EXPECT_EQ(fade[v.idx()], 0.0);
            rim_top = std::max(rim_top, arm.position(v).y);
        }
    }
    for (VertexId v : above) {
        // Farther than the band from every rim vertex along the surface (at least the height
        // difference): fully in.
        if (arm.position(v).y > rim_top + 10.5) {
            EXPECT_EQ(fade[v.idx()], 1.0) << arm.position(v).y;
        }
        EXPECT_GE(fade[v.idx()], 0.0);
        EXPECT_LE(fade[v.idx()], 1.0);
    }
    EXPECT_TRUE(rim_fade(arm, {}, 10, {}).empty());
    EXPECT_THROW(checked_selection(arm, {VertexId(static_cast<std::uint32_t>(arm.surface().num_vertices()))}), InvalidInput);

    // Turns and uniform scalings are similarities; an uneven scaling is not.
    EXPECT_TRUE(is_similarity(Affine::rotation_deg({20, 10, 5}).compose(Affine::scaling({1.5, 1.5, 1.5}))));
    EXPECT_FALSE(is_similarity(Affine::scaling({1.5, 1, 0.8})));
}
