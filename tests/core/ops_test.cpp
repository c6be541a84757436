// The smoothness operations (issue 5): region lasso, QEM simplification, umbrella smoothing, 1:4
// refinement. Every mutation is followed by validate(); locality is checked bit for bit; quality
// by a sampled two-sided distance; expected values come from geometry, not from the code.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/mesh/validate.h"
#include "core/ops/refine.h"
#include "core/ops/region.h"
#include "core/ops/simplify.h"
#include "core/ops/smooth.h"
#include "ops_test_support.h"

using namespace easytoy;
using namespace easytoy::test;

namespace {

void expect_valid(const Mesh& m) {
    const MeshReport r = validate(m);
    EXPECT_TRUE(r.ok) << r.to_json().dump();
}

double rms_radial_deviation(const Mesh& m, double radius) {
    double s = 0;
    for (VertexId v : m.surface().vertices()) {
        const double d = norm(m.position(v)) - radius;
        s += d * d;
    }
    return std::sqrt(s / static_cast<double>(m.num_vertices()));
}

// The front-view lasso circle of radius r about (cx, cy) on a mesh placed at the origin.
Region front_lasso(const Mesh& m, Vec2 c, double r, bool through = false) {
    Camera front;
    return select_region(m, Affine{}, front, circle_stroke(c, r), {.through = through});
}

std::set<std::uint32_t> region_vertices(const Mesh& m, const Region& region) {
    std::set<std::uint32_t> s;
    for (std::uint32_t f : region.faces)
        for (VertexId v : m.corners(FaceId(f))) s.insert(static_cast<std::uint32_t>(v.idx()));
    return s;
}

}  // namespace

// --- region ---

TEST(Region, FrontLassoOnASphereIsTheVisibleCap) {
    const double R = 50;
    const Mesh m = icosphere(5, R);  // 20480 faces
    const Region region = front_lasso(m, {0, 0}, R / 2);
    double area = 0;
    for (std::uint32_t f : region.faces) {
        auto c = m.corners(FaceId(f));
        const Vec3 a = m.position(c[0]), b = m.position(c[1]), d = m.position(c[2]);
        const Vec3 centroid = (1.0 / 3) * (a + b + d);
        EXPECT_GT(centroid.z, 0) << "a face on the back was selected";
        EXPECT_LE(std::hypot(centroid.x, centroid.y), R / 2 + 1e-9);
        area += 0.5 * norm(cross(b - a, d - a));
    }
    // The cap seen through a circle of radius R/2: polar angle θ with sin θ = 1/2.
    const double cap = 2 * std::numbers::pi * R * R * (1 - std::cos(std::asin(0.5)));
    EXPECT_NEAR(area / cap, 1.0, 0.03);
    // Through the object both caps count.
    const Region both = front_lasso(m, {0, 0}, R / 2, true);
    EXPECT_NEAR(static_cast<double>(both.faces.size()) / static_cast<double>(region.faces.size()), 2.0, 0.05);
}

TEST(Region, HiddenFacesAreNotSelectedUnlessThrough) {
    // Two spheres, one behind the other, as one mesh: the lasso sees only the front one.
    TriangleSoup a = subdivide(subdivide(subdivide(icosahedron_soup(20), 20), 20), 20);
    TriangleSoup both = a;
    for (const Vec3& p : a.vertices) both.vertices.push_back(p + Vec3{0, 0, -100});
    const auto n = static_cast<std::uint32_t>(a.vertices.size());
    for (const auto& t : a.triangles) both.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
    const Mesh m = Mesh::from_soup(both);
    const Region visible = front_lasso(m, {0, 0}, 30);
    for (std::uint32_t f : visible.faces) EXPECT_LT(f, a.triangles.size()) << "a face of the hidden sphere";
    EXPECT_NEAR(static_cast<double>(visible.faces.size()), a.triangles.size() / 2.0, a.triangles.size() * 0.05);
    const Region through = front_lasso(m, {0, 0}, 30, true);
    EXPECT_EQ(through.faces.size(), 2 * a.triangles.size());
}

TEST(Region, FollowsTheObjectTransformAndRefusesMisses) {
    const Mesh m = icosphere(3, 10);
    Camera front;
    const Affine moved = Affine::translation({100, 0, 0});
    EXPECT_THROW(select_region(m, moved, front, circle_stroke({0, 0}, 15)), InvalidInput);
    EXPECT_FALSE(select_region(m, moved, front, circle_stroke({100, 0}, 15)).faces.empty());
    EXPECT_THROW(select_region(m, {}, front, {{0, 0}, {1, 1}}), InvalidInput);
    EXPECT_THROW(select_region(m, {}, front, {{0, 0}, {1, 1}, {2, 2}}), InvalidInput);  // no area
}

// --- refine ---

TEST(Refine, IcosahedronSplitsOneToFourWithMidpoints) {
    Mesh m = Mesh::from_soup(icosahedron_soup(1));
    const Mesh before = m;
    refine(m);
    expect_valid(m);
    EXPECT_EQ(m.num_faces(), 80u);
    EXPECT_EQ(m.num_vertices(), 12u + 30u);  // V + E
    for (std::uint32_t i = 0; i < 12; ++i) EXPECT_EQ(m.position(VertexId(i)), before.position(VertexId(i)));
    // Midpoint splitting does not change the surface: same volume, every new point is the
    // midpoint of an old edge, so it is at distance cos(half the edge angle) from the centre.
    EXPECT_NEAR(validate(m).volume, validate(before).volume, 1e-12);
    const double edge = norm(before.position(VertexId(0)) - before.position(VertexId(11)));
    for (std::uint32_t i = 12; i < 42; ++i)
        EXPECT_NEAR(norm(m.position(VertexId(i))), std::sqrt(1 - edge * edge / 4), 1e-12);
}

TEST(Refine, LoopPositionsConvergeToTheLoopLimit) {
    const TriangleSoup ico = icosahedron_soup(1);
    // Neighbours of vertex 0 in the icosahedron: the vertices of its five faces.
    std::vector<Vec3> ring;
    for (std::uint32_t i : {1u, 5u, 7u, 10u, 11u}) ring.push_back(ico.vertices[i]);
    const Vec3 limit = loop_limit_position(ico.vertices[0], ring);
    Mesh m = Mesh::from_soup(ico);
    double previous = norm(m.position(VertexId(0)) - limit);
    for (int step = 1; step <= 6; ++step) {
        refine(m, {}, {.loop_positions = true});
        expect_valid(m);
        EXPECT_EQ(m.num_faces(), 20u << (2 * step));
        const double error = norm(m.position(VertexId(0)) - limit);
        // Vertex 0 keeps its index; it moves towards its limit point, geometrically.
        EXPECT_LT(error, 0.6 * previous) << "step " << step;
        previous = error;
    }
    EXPECT_LT(previous, 1e-3);
    // By symmetry every old vertex has the same limit radius; so do they here.
    for (std::uint32_t i = 0; i < 12; ++i) EXPECT_NEAR(norm(m.position(VertexId(i))), norm(limit), 1e-3);
}

TEST(Refine, LocalIsConformingAndLeavesTheRestAlone) {
    Mesh m = icosphere(4, 50);  // 5120 faces
    const Mesh before = m;
    const Region region = front_lasso(m, {10, 5}, 20);
    const std::set<std::uint32_t> touched = region_vertices(m, region);
    refine(m, region);
    expect_valid(m);  // closed and manifold: a T-junction would leave an open edge
    EXPECT_GE(m.num_faces(), before.num_faces() + 3 * region.faces.size());
    EXPECT_LE(m.num_faces(), before.num_faces() + 3 * region.faces.size() + 3 * 200);
    EXPECT_NEAR(validate(m).volume, validate(before).volume, 1e-9 * validate(before).volume);
    // Faces that touch no region vertex are exactly there still.
    const std::set<FaceKey> after = face_keys(m);
    std::size_t kept = 0;
    for (FaceId f : before.surface().faces()) {
        bool near = false;
        for (VertexId v : before.corners(f)) near = near || touched.count(static_cast<std::uint32_t>(v.idx()));
        if (near) continue;
        ++kept;
        EXPECT_TRUE(after.count(face_key(before, f))) << "face " << f.idx() << " changed";
    }
    EXPECT_GT(kept, before.num_faces() / 2);
}

// --- smooth ---

TEST(Smooth, NoisySphereComesBackToTheSphere) {
    const double R = 50;
    Mesh m = icosphere(4, R);
    radial_noise(m, 1.0, 7);
    const double volume = validate(m).volume;
    const double before = rms_radial_deviation(m, R);
    smooth(m);
    expect_valid(m);
    // Uniform noise ±1 mm has rms 1/√3 = 0.58 mm; ten umbrella steps leave a small fraction.
    EXPECT_NEAR(before, 1 / std::sqrt(3.0), 0.05);
    EXPECT_LT(rms_radial_deviation(m, R), before / 4);
    EXPECT_NEAR(validate(m).volume / volume, 1.0, 1e-3);  // volume preservation
}

TEST(Smooth, WithoutVolumePreservationItShrinks) {
    Mesh a = icosphere(3, 50), b = a;
    smooth(a, {}, {.iterations = 20, .preserve_volume = false});
    smooth(b, {}, {.iterations = 20, .preserve_volume = true});
    expect_valid(a);
    expect_valid(b);
    EXPECT_LT(validate(a).volume, 0.995 * validate(b).volume);
}

TEST(Smooth, TangentialEvensEdgesAndKeepsTheShape) {
    const double R = 50;
    Mesh m = icosphere(4, R);
    // Jitter the vertices within the sphere: uneven edges, same shape.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    for (VertexId v : m.surface().vertices())
        m.set_position(v, R * normalized(m.position(v) + Vec3{u(rng), u(rng), u(rng)}));
    auto edge_cv = [](const Mesh& x) {
        double s = 0, s2 = 0;
        for (EdgeId e : x.surface().edges()) {
            const double l = norm(x.position(x.surface().vertex(e, 0)) - x.position(x.surface().vertex(e, 1)));
            s += l, s2 += l * l;
        }
        const double n = static_cast<double>(x.num_edges()), mean = s / n;
        return std::sqrt(s2 / n - mean * mean) / mean;
    };
    const double cv = edge_cv(m);
    smooth(m, {}, {.iterations = 10, .tangential = true});
    expect_valid(m);
    EXPECT_LT(edge_cv(m), 0.7 * cv);
    // Tangential steps move along the surface: the shape stays within a tenth of a millimetre.
    for (VertexId v : m.surface().vertices()) EXPECT_NEAR(norm(m.position(v)), R, 0.1);
}

TEST(Smooth, LocalChangesOnlyTheInsideAndFades) {
    const double R = 50;
    Mesh m = icosphere(4, R);
    radial_noise(m, 1.0, 11);
    const Mesh before = m;
    const Region region = front_lasso(m, {0, 0}, 30);
    const std::vector<std::uint8_t> cls = region_vertex_classes(m, region);
    smooth(m, region);
    expect_valid(m);
    double inside_before = 0, inside_after = 0;
    int inside = 0;
    for (VertexId v : m.surface().vertices()) {
        if (cls[v.idx()] != 2) {
            EXPECT_EQ(m.position(v), before.position(v)) << "vertex " << v.idx() << " outside or on the border moved";
            continue;
        }
        ++inside;
        inside_before += std::abs(norm(before.position(v)) - R);
        inside_after += std::abs(norm(m.position(v)) - R);
    }
    ASSERT_GT(inside, 100);
    EXPECT_LT(inside_after, 0.6 * inside_before);
}

// --- simplify ---

TEST(Simplify, SphereStaysOnTheSphere) {
    const double R = 50;
    Mesh m = icosphere(5, R);  // 20480 faces
    const Mesh before = m;
    simplify(m, {}, {.target_faces = 2000});
    expect_valid(m);
    EXPECT_LE(m.num_faces(), 2000u);
    EXPECT_GE(m.num_faces(), 1990u);
    // 2000 faces of a 50 mm sphere have edges of about 6 mm: a chord's sagitta is h²/8R ≈ 0.09 mm.
    for (VertexId v : m.surface().vertices()) EXPECT_NEAR(norm(m.position(v)), R, 0.25);
    const Distance d = two_sided(before, m);
    EXPECT_LT(d.max, 0.3);
    EXPECT_LT(d.max / diagonal(before), 0.002);
}

TEST(Simplify, SpotKeepsItsShape) {
    Mesh m = spot();
    const Mesh before = m;
    const SimplifyResult r = simplify(m, {}, {.target_faces = 1500});
    ASSERT_TRUE(r.reached_target);
    expect_valid(m);
    EXPECT_EQ(validate(m).genus, validate(before).genus);
    const Distance d = two_sided(before, m);
    EXPECT_LT(d.max / diagonal(before), 0.01) << d.max;
    EXPECT_NEAR(validate(m).volume / validate(before).volume, 1.0, 0.01);
}

TEST(Simplify, NoisyRefinedSpotTenToOneWithinTheTarget) {
    // The target case: spot refined to 93,696 faces with a little noise, down to 10,000.
    Mesh m = spot();
    refine(m);
    refine(m);
    radial_noise(m, 1e-4 * diagonal(m), 5, {0, 0, 0});
    const Mesh before = m;
    simplify(m, {}, {.target_faces = 10000});
    expect_valid(m);
    EXPECT_LE(m.num_faces(), 10000u);
    const Distance d = two_sided(before, m, 1);
    std::printf("spot 93.7k -> %zu faces: two-sided distance max %.4f%%, mean %.5f%% of the diagonal\n", m.num_faces(),
                100 * d.max / diagonal(before), 100 * d.mean / diagonal(before));
    EXPECT_LE(d.max / diagonal(before), 0.002) << "two-sided distance " << d.max / diagonal(before) * 100 << "%";
}

TEST(Simplify, LocalChangesOnlyTheRegion) {
    Mesh m = icosphere(5, 50);
    const Mesh before = m;
    const Region region = front_lasso(m, {0, 0}, 30);
    simplify(m, region, {.ratio = 0.25});
    expect_valid(m);
    const std::size_t removed = before.num_faces() - m.num_faces();
    EXPECT_NEAR(static_cast<double>(removed), 0.75 * region.faces.size(), 2.0);
    // Every face outside the region is still there, corner positions bit for bit.
    std::vector<char> in(before.num_faces(), 0);
    for (std::uint32_t f : region.faces) in[f] = 1;
    const std::set<FaceKey> after = face_keys(m);
    for (FaceId f : before.surface().faces())
        if (!in[f.idx()]) {
            ASSERT_TRUE(after.count(face_key(before, f))) << "face " << f.idx() << " outside changed";
        }
    EXPECT_LT(two_sided(before, m).max, 0.5);
}

TEST(Simplify, RefusesBadTargetsAndOpenMeshes) {
    Mesh m = icosphere(2, 10);
    EXPECT_THROW(simplify(m, {}, {.target_faces = 100000}), InvalidInput);
    EXPECT_THROW(simplify(m, {}, {.target_faces = 2}), InvalidInput);
    EXPECT_THROW(simplify(m, {}, {.ratio = 0}), InvalidInput);
    EXPECT_THROW(simplify(m, {.faces = {999999}}, {}), InvalidInput);
    TriangleSoup open = icosahedron_soup(1);
    open.triangles.pop_back();
    Mesh o = Mesh::from_soup(open);
    EXPECT_THROW(simplify(o), TopologyError);
    EXPECT_THROW(smooth(o), TopologyError);
    EXPECT_THROW(refine(o), TopologyError);
}

TEST(Ops, CancelLeavesTheMeshAsItWas) {
    Mesh m = icosphere(5, 50);
    const TriangleSoup before = m.to_soup();
    auto stop = [](double) { return false; };
    EXPECT_THROW(simplify(m, {}, {.target_faces = 1000, .progress = stop}), OperationCancelled);
    EXPECT_THROW(smooth(m, {}, {.progress = stop}), OperationCancelled);
    EXPECT_THROW(refine(m, {}, {.progress = stop}), OperationCancelled);
    const TriangleSoup after = m.to_soup();
    EXPECT_EQ(after.triangles, before.triangles);
    EXPECT_TRUE(after.vertices == before.vertices);
}

// --- the recipe ops ---

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/project_file.h"

namespace {

void run_step(Document& doc, const nlohmann::json& s) {
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
    for (const SceneObject& o : doc.objects()) ASSERT_TRUE(validate(o.world_mesh()).ok) << o.id;
}

void add_ball(Document& doc) {
    SceneObject o;
    o.id = "ball";
    o.mesh = std::make_shared<const Mesh>(icosphere(4, 30));
    o.transform = Affine::translation({40, 0, 0});
    o.base_color = {10, 20, 30};
    doc.insert_object(o, 0);
}

}  // namespace

TEST(OpsCommands, EachOpKeepsTheObjectAndUndoes) {
    Document doc;
    add_ball(doc);
    const auto start = project_to_bytes(doc);
    const nlohmann::json lasso = nlohmann::json::array({{30, -10}, {50, -10}, {50, 10}, {30, 10}});
    run_step(doc, {{"op", "refine"}, {"object", "ball"}, {"region", lasso}});
    const std::size_t refined = doc.object("ball").mesh->num_faces();
    EXPECT_GT(refined, 5120u);
    run_step(doc, {{"op", "smooth"}, {"object", "ball"}, {"iterations", 5}, {"region", lasso}, {"through", true}});
    run_step(doc, {{"op", "simplify"}, {"object", "ball"}, {"ratio", 0.5}});
    EXPECT_NEAR(static_cast<double>(doc.object("ball").mesh->num_faces()), refined / 2.0, 2.0);
    run_step(doc, {{"op", "refine"}, {"object", "ball"}, {"loop", true}});
    run_step(doc, {{"op", "simplify"}, {"object", "ball"}, {"target_faces", 3000}, {"region", lasso}});
    const SceneObject& o = doc.object("ball");
    EXPECT_EQ(o.base_color, (Color{10, 20, 30}));
    EXPECT_EQ(o.transform, Affine::translation({40, 0, 0}));
    while (doc.undo()) {
    }
    EXPECT_EQ(project_to_bytes(doc), start);
}

TEST(OpsCommands, BadInputNamesTheProblemAndChangesNothing) {
    Document doc;
    add_ball(doc);
    const auto start = project_to_bytes(doc);
    auto refused = [&](const nlohmann::json& s, const std::string& words) {
        StepContext ctx;
        try {
            doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
            ADD_FAILURE() << "accepted " << s.dump();
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
        EXPECT_EQ(project_to_bytes(doc), start) << s.dump();
    };
    refused({{"op", "smooth"}, {"object", "nope"}}, "nope");
    refused({{"op", "smooth"}, {"object", "ball"}, {"iterations", 0}}, "iterations");
    refused({{"op", "smooth"}, {"object", "ball"}, {"colour", "#ff0000"}}, "colour");
    refused({{"op", "simplify"}, {"object", "ball"}}, "target_faces");
    refused({{"op", "simplify"}, {"object", "ball"}, {"target_faces", 999999}}, "5120");
    refused({{"op", "simplify"}, {"object", "ball"}, {"ratio", 1.5}}, "ratio");
    refused({{"op", "refine"}, {"object", "ball"}, {"through", true}}, "region");
    // A lasso beside the object (it sits at x = 40) selects nothing.
    refused({{"op", "refine"}, {"object", "ball"}, {"region", {{-20, -5}, {-10, -5}, {-10, 5}}}}, "region");
    refused({{"op", "smooth"}, {"object", "ball"}, {"region", {{0, 0}, {1, 1}}}}, "region");
}

TEST(OpsCommands, AnInflatedObjectIsBakedByTheEdit) {
    Document doc;
    run_step(doc, {{"op", "sketch"}, {"id", "c"}, {"closed", true},
                   {"points", {{0, -30}, {30, 0}, {0, 30}, {-30, 0}}}});
    run_step(doc, {{"op", "inflate"}, {"id", "body"}, {"curve", "c"}});
    run_step(doc, {{"op", "smooth"}, {"object", "body"}, {"iterations", 3}});
    EXPECT_TRUE(doc.object("body").source_curve.empty());
    // The sketch is inside the part now: remembered as drawn from, so it is not shown as a free curve.
    EXPECT_EQ(doc.object("body").drawn_from, std::vector<std::string>{"c"});
    const auto after_smooth = doc.object("body").mesh;
    // A later curve edit no longer regenerates (and so undoes) the smoothed shape.
    run_step(doc, {{"op", "curve_edit"}, {"curve", "c"}, {"move", 0}, {"to", {0, -40}}});
    EXPECT_EQ(doc.object("body").mesh, after_smooth);
    doc.undo();
    doc.undo();
    EXPECT_EQ(doc.object("body").source_curve, "c");
    EXPECT_TRUE(doc.object("body").drawn_from.empty());
}

// A merge bakes both parts: the merged object was drawn from both sketches (saved and read back),
// and a new curve does not take the name of one of them.
TEST(OpsCommands, AMergeRemembersBothSketches) {
    Document doc;
    run_step(doc, {{"op", "sketch"}, {"id", "a"}, {"closed", true},
                   {"points", {{-40, -20}, {0, -20}, {0, 20}, {-40, 20}}}});
    run_step(doc, {{"op", "sketch"}, {"id", "b"}, {"closed", true},
                   {"points", {{-10, -15}, {30, -15}, {30, 15}, {-10, 15}}}});
    run_step(doc, {{"op", "inflate"}, {"id", "left"}, {"curve", "a"}, {"edge_mm", 3}});
    run_step(doc, {{"op", "inflate"}, {"id", "right"}, {"curve", "b"}, {"edge_mm", 3}});
    run_step(doc, {{"op", "merge"}, {"stroke", {{-30, 0}, {20, 0}}}});
    ASSERT_EQ(doc.objects().size(), 1u);
    const SceneObject& merged = doc.objects().front();
    EXPECT_TRUE(merged.source_curve.empty());
    EXPECT_EQ(merged.drawn_from, (std::vector<std::string>{"a", "b"}));
    const std::vector<std::uint8_t> bytes = project_to_bytes(doc);
    Document back;
    load_project_from_bytes(back, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                            "merged.etoy");
    EXPECT_EQ(back.objects().front().drawn_from, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(project_to_bytes(back), bytes);
    EXPECT_NE(doc.unique_id("a"), "a");
}

TEST(OpsCommands, CancellingThroughTheContextThrowsAndChangesNothing) {
    Document doc;
    add_ball(doc);
    StepContext ctx;
    ctx.progress = [](double) { return false; };
    EXPECT_THROW(CommandRegistry::builtin().make({{"op", "smooth"}, {"object", "ball"}}, doc, ctx), OperationCancelled);
    EXPECT_THROW(CommandRegistry::builtin().make({{"op", "refine"}, {"object", "ball"}}, doc, ctx), OperationCancelled);
    EXPECT_THROW(CommandRegistry::builtin().make({{"op", "simplify"}, {"object", "ball"}, {"ratio", 0.1}}, doc, ctx),
                 OperationCancelled);
}
