// Merge (union with exact predicates), its refusals, copy, and the stress test of random
// placements.
#include <gtest/gtest.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <random>

#include "boolean_test_support.h"
#include "core/mesh/pick.h"
#include "core/model/inflate.h"
#include "core/model/primitive.h"
#include "core/ops/boolean.h"
#include "core/ops/corefine_nodes.h"
#include "core/util/errors.h"

using namespace easytoy;
using namespace easytoy::test;
using nlohmann::json;

namespace {

Mesh sphere(double diameter, Vec3 centre = {}, double edge = 0) {
    PrimitiveOptions o;
    o.edge_mm = edge;
    return make_primitive(PrimitiveShape::Sphere, centre, {diameter, diameter, diameter}, o);
}

Mesh cube(double size, Vec3 centre = {}, double edge = 0) {
    PrimitiveOptions o;
    o.edge_mm = edge;
    return make_primitive(PrimitiveShape::Cube, centre, {size, size, size}, o);
}

// The mirror image of `m` across the horizontal plane through its highest vertex: the two touch
// at that vertex exactly (mirroring and the translation are exact in doubles there).
Mesh mirrored_on_top(const Mesh& m) {
    double top = -1e300;
    for (VertexId v : m.surface().vertices()) top = std::max(top, m.position(v).y);
    Mesh b = m;
    Affine a = Affine::scaling({1, -1, 1});
    a.t = {0, 2 * top, 0};
    b.transform(a);
    return b;
}

}  // namespace

TEST(Merge, TwoSpheresGiveTheirUnionWithTheLensVolume) {
    const double r1 = 30, r2 = 20, d = 40;
    const Mesh a = sphere(2 * r1, {}, 1.0), b = sphere(2 * r2, {0, d, 0}, 1.0);
    MergeOptions o;
    o.blend = false;
    const MergeResult r = merge(a, b, o);
    expect_valid(r.mesh, "union");
    EXPECT_EQ(validate(r.mesh).components, 1u);
    EXPECT_GT(r.curve_edges, 50u);
    EXPECT_FALSE(r.blended);
    // Against the analytic lens: the meshes' own volumes, minus the lens.
    const double expected = mesh_volume(a) + mesh_volume(b) - lens_volume(r1, r2, d);
    EXPECT_NEAR(validate(r.mesh).volume, expected, 0.005 * expected);
    // And against an independent CGAL intersection.
    const double vi = mesh_volume(intersect(a, b));
    EXPECT_NEAR(vi, lens_volume(r1, r2, d), 0.01 * lens_volume(r1, r2, d));
    EXPECT_NEAR(validate(r.mesh).volume, mesh_volume(a) + mesh_volume(b) - vi, 1e-6 * expected);
}

TEST(Merge, BlendMakesAValidFilletCloseToTheSharpUnion) {
    const Mesh a = sphere(60, {}, 1.5), b = sphere(40, {0, 40, 0}, 1.5);
    const MergeResult sharp = merge(a, b, {.blend = false});
    const MergeResult blended = merge(a, b);
    ASSERT_TRUE(blended.blended) << (blended.notes.empty() ? "" : blended.notes[0]);
    expect_valid(blended.mesh, "blended union");
    // The fillet fills the crease a little: more volume, but within 1%.
    const double vs = mesh_volume(sharp.mesh), vb = mesh_volume(blended.mesh);
    EXPECT_GT(vb, vs);
    EXPECT_LT(vb, 1.01 * vs);
    // Smooth: no dihedral angle of the blended mesh near the neck is as sharp as the sharp crease.
    auto max_dihedral_near = [](const Mesh& m, double y0, double half) {
        const SurfaceMesh& sm = m.surface();
        double worst = 0;
        for (EdgeId e : sm.edges()) {
            const HalfedgeId h = sm.halfedge(e);
            const Vec3 p = m.position(sm.source(h)), q = m.position(sm.target(h));
            if (std::abs(0.5 * (p.y + q.y) - y0) > half) continue;
            auto normal = [&](FaceId f) {
                auto c = m.corners(f);
                return normalized(cross(m.position(c[1]) - m.position(c[0]), m.position(c[2]) - m.position(c[0])));
            };
            const double cosine = dot(normal(sm.face(h)), normal(sm.face(sm.opposite(h))));
            worst = std::max(worst, std::acos(std::clamp(cosine, -1.0, 1.0)));
        }
        return worst * 180 / std::numbers::pi;
    };
    // The circles meet at y = (d² + r1² − r2²) / 2d = 26.25.
    const double crease_sharp = max_dihedral_near(sharp.mesh, 26.25, 3);
    const double crease_blended = max_dihedral_near(blended.mesh, 26.25, 3);
    EXPECT_GT(crease_sharp, 40);
    EXPECT_LT(crease_blended, 0.5 * crease_sharp) << crease_sharp;
}

// Two equal fine spheres placed symmetrically: the intersection circle passes (almost) through
// rings of vertices of both, and the corefinement left zero-area slivers there, which used to
// refuse the merge as "meet tangentially" before the blend could re-mesh them (seen in the window
// at 0.6-0.8 mm edges). The union must exist and be the analytic lens union.
TEST(Merge, SymmetricFineSpheresBlendTheirRoundingSlivers) {
    const double r = 40, d = 60;
    const Mesh a = sphere(2 * r, {}, 0.8), b = sphere(2 * r, {0, d, 0}, 0.8);
    const MergeResult m = merge(a, b);
    expect_valid(m.mesh, "blended union");
    EXPECT_TRUE(m.blended);
    const double expected = mesh_volume(a) + mesh_volume(b) - lens_volume(r, r, d);
    // The fillet adds a little volume in the crease: within 1 %.
    EXPECT_NEAR(validate(m.mesh).volume, expected, 0.01 * expected);
}

TEST(Merge, RefusesPlacementsThatCannotGiveACleanSolid) {
    const Mesh a = sphere(40, {}, 3);
    auto refused = [](const Mesh& x, const Mesh& y, const std::string& part) {
        try {
            merge(x, y);
            ADD_FAILURE() << "not refused (" << part << ")";
        } catch (const TopologyError& e) {
            std::printf("refused: %s\n", e.what());
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    refused(a, sphere(40, {100, 0, 0}, 3), "do not meet — move one so they overlap");
    refused(a, sphere(40, {30, 30, 0}, 3), "do not meet");  // boxes overlap, surfaces do not
    refused(a, sphere(10, {2, 1, 0}, 2), "lies entirely inside");
    refused(a, mirrored_on_top(a), "only touch — move one so they overlap");  // at one vertex
    // Face to face, partly overlapping faces (coplanar contact, no shared volume).
    const Mesh c = cube(20, {}, 4);
    refused(c, cube(20, {20, 5, 5}, 4), "only touch");
    // Edge to edge.
    refused(c, cube(20, {20, 20, 0}, 4), "only touch");
    // A sliver of overlap (tangential): less than 1/1000 of the smaller part.
    refused(c, cube(20, {19.99, 3, 3}, 4), "only touch");
}

TEST(Merge, CoplanarOverlapIsDecidedExactly) {
    // Two cubes sharing four face planes: the union is a 30×20×20 box.
    const Mesh c = cube(20, {}, 4);
    MergeResult r = merge(c, cube(20, {10, 0, 0}, 4), {.blend = false});
    expect_valid(r.mesh, "coplanar union");
    EXPECT_NEAR(mesh_volume(r.mesh), 30 * 20 * 20, 1e-6);
    // The same part twice is refused: nothing to merge.
    try {
        merge(c, c);
        ADD_FAILURE() << "identical parts not refused";
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("same shape in the same place"), std::string::npos) << e.what();
    }
    // A cube inside another, sharing one face: the union is the outer cube.
    r = merge(c, cube(10, {5, 0, 0}, 2), {.blend = false});
    expect_valid(r.mesh, "nested, sharing a face");
    EXPECT_NEAR(mesh_volume(r.mesh), 20 * 20 * 20, 1e-6);
    // With the blend on, still valid.
    r = merge(c, cube(20, {10, 7, 3}, 4));
    expect_valid(r.mesh, "coplanar union, blended");
}

TEST(Merge, RefusesInputsThatAreNotSolids) {
    // One input made of two spheres that cross each other: it intersects itself along a circle
    // (x = 12.5, radius 15.6 about the x axis), and the other part sits on that circle.
    Mesh twin;
    {
        TriangleSoup s = sphere(40, {}, 4).to_soup(), t = sphere(40, {25, 0, 0}, 4).to_soup();
        const auto offset = static_cast<std::uint32_t>(s.vertices.size());
        s.vertices.insert(s.vertices.end(), t.vertices.begin(), t.vertices.end());
        for (auto tri : t.triangles) s.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
        twin = Mesh::from_soup(s);
    }
    try {
        merge(twin, sphere(10, {12.5, 15.6, 0}, 2));
        ADD_FAILURE() << "self-intersecting input not refused";
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos) << e.what();
    }
    // A sphere folded through itself (its top vertex pushed out through the bottom), the other
    // part far from the fold: the whole check finds it.
    Mesh folded = sphere(40, {}, 4);
    VertexId top;
    double y = -1e300;
    for (VertexId v : folded.surface().vertices())
        if (folded.position(v).y > y) y = folded.position(v).y, top = v;
    folded.set_position(top, {0, -30, 0});
    ASSERT_FALSE(validate(folded).ok);
    try {
        MergeOptions o;
        o.check_whole_inputs = true;
        merge(folded, sphere(20, {25, 0, 0}, 3), o);
        ADD_FAILURE() << "folded input not refused by the whole check";
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos) << e.what();
    }
    // Open.
    Mesh open = sphere(40, {}, 4);
    CGAL::Euler::remove_face(open.surface().halfedge(*open.surface().faces().begin()), open.surface());
    EXPECT_THROW(merge(open, sphere(20, {20, 0, 0}, 3)), TopologyError);
}

TEST(MergeCommand, KeepsTheFirstEndsIdAndUndoRestoresBothParts) {
    Document doc;
    step(doc, prim("body", "sphere", {0, 0, 0}, {60, 60, 60}, 3));
    step(doc, prim("head", "sphere", {0, 45, 0}, {40, 40, 40}, 3));
    step(doc, {{"op", "paint_base"}, {"object", "head"}, {"color", "#336699"}});
    const auto before = snapshot(doc);
    // First end on the head: the result is "head", with the head's colour.
    step(doc, {{"op", "merge"}, {"stroke", {{0, 35}, {0, 20}}}});
    ASSERT_EQ(doc.objects().size(), 1u);
    EXPECT_EQ(doc.objects()[0].id, "head");
    EXPECT_EQ(to_string(doc.objects()[0].base_color), "#336699");
    expect_valid(doc.objects()[0].world_mesh(), "merged");
    EXPECT_EQ(doc.history().undo_count(), 4u);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(snapshot(doc), before);
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(doc.objects().size(), 1u);
}

TEST(MergeCommand, RefusalsLeaveTheSceneUnchanged) {
    Document doc;
    step(doc, prim("a", "cube", {0, 0, 0}, {20, 20, 20}, 4));
    step(doc, prim("b", "cube", {20, 5, 0}, {20, 20, 20}, 4));
    step(doc, prim("far", "sphere", {100, 0, 0}, {20, 20, 20}, 4));
    expect_refused<TopologyError>(doc, {{"op", "merge"}, {"stroke", {{5, 0}, {15, 5}}}}, "only touch");
    expect_refused<TopologyError>(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {100, 0}}}}, "do not meet");
    expect_refused<InvalidInput>(doc, {{"op", "merge"}, {"stroke", {{0, 0}, {200, 0}}}}, "second end is not on any object");
    expect_refused<InvalidInput>(doc, {{"op", "merge"}, {"stroke", {{-200, 0}, {0, 0}}}}, "first end is not on any object");
    expect_refused<InvalidInput>(doc, {{"op", "merge"}, {"stroke", {{-5, 0}, {5, 3}}}}, "both ends of the stroke are on \"a\"");
    expect_refused<InvalidInput>(doc, {{"op", "merge"}, {"stroke", {{5, 0}, {15, 5}}}, {"blend", "yes"}}, "blend");
    expect_refused<InvalidInput>(doc, {{"op", "merge"}, {"stroke", {{5, 0}, {15, 5}}}, {"keep", "a"}}, "unknown field");
}

TEST(MergeCommand, WorksInTheObjectsOwnPlacement) {
    // The parts are moved and rotated by their transforms; the merged object keeps the first
    // one's transform and the union sits where both were in the world.
    Document doc;
    step(doc, prim("a", "cube", {0, 0, 0}, {20, 20, 20}, 3));
    step(doc, prim("b", "cylinder", {0, 0, 0}, {10, 30, 10}, 2));
    step(doc, {{"op", "transform"}, {"object", "a"}, {"rotate_deg", {0, 30, 0}}, {"translate", {5, 0, 0}}});
    step(doc, {{"op", "transform"}, {"object", "b"}, {"rotate_deg", {0, 0, 90}}, {"translate", {15, 2, 0}}});
    const Affine ta = doc.object("a").transform;
    const double va = validate(doc.object("a").world_mesh()).volume, vb = validate(doc.object("b").world_mesh()).volume;
    const double vi = mesh_volume(intersect(doc.object("a").world_mesh(), doc.object("b").world_mesh()));
    step(doc, {{"op", "merge"}, {"stroke", {{5, 5}, {25, 2}}}, {"blend", false}});
    ASSERT_EQ(doc.objects().size(), 1u);
    EXPECT_TRUE(doc.objects()[0].transform == ta);
    const Mesh w = doc.objects()[0].world_mesh();
    expect_valid(w, "merged");
    EXPECT_NEAR(validate(w).volume, va + vb - vi, 0.005 * (va + vb - vi));
}

TEST(CopyCommand, DuplicatesEverythingTheObjectCarries) {
    Document doc;
    step(doc, {{"op", "sketch"}, {"id", "c"}, {"closed", true},
               {"points", {{-20, -10}, {20, -10}, {25, 10}, {0, 20}, {-25, 10}}}});
    step(doc, {{"op", "inflate"}, {"id", "bean"}, {"curve", "c"}, {"thickness", 0.6}, {"edge_mm", 3}, {"color", "#aa3311"}});
    step(doc, {{"op", "copy"}, {"object", "bean"}, {"id", "bean2"}, {"translate", {0, 0, 40}}});
    const SceneObject& a = doc.object("bean");
    const SceneObject& b = doc.object("bean2");
    EXPECT_EQ(a.mesh.get(), b.mesh.get());  // shared until edited
    EXPECT_EQ(b.base_color, a.base_color);
    EXPECT_EQ(b.source_curve, "c");
    EXPECT_EQ(b.hole_curves, a.hole_curves);
    EXPECT_EQ(b.thickness, a.thickness);
    EXPECT_EQ(b.edge_mm, a.edge_mm);
    EXPECT_EQ(b.visible, a.visible);
    EXPECT_TRUE(b.transform == Affine::translation({0, 0, 40}).compose(a.transform));
}

// 1,000 random placements of pairs of primitives and inflated shapes, with touching and coplanar
// cases on purpose. Every merge is a valid closed 2-manifold or a clean refusal (a TopologyError
// that says "Wrong placement" or names a part), never a crash, and a refusal leaves the scene
// unchanged. Every sharp union's volume is vol(A) + vol(B) − vol(A ∩ B) within 0.5%.
// The union of the faces near the other part only (the default, issue 25) is CGAL's union of the
// whole parts (the same triangles, the points to 1e-9 mm), or the same refusal; random placements of shapes with curved and
// flat sides, and faces coplanar with the other part (cubes on a grid: the fallback).
TEST(Merge, NearFacesGiveTheWholeCorefinementsUnion) {
    const std::vector<Mesh> shapes{sphere(30, {}, 2), cube(24, {}, 3), sphere(20, {}, 1.5),
                                   make_primitive(PrimitiveShape::Cylinder, {}, {20, 30, 20}, {.edge_mm = 3})};
    std::mt19937 rng(25);
    std::uniform_real_distribution<double> unit(0, 1);
    int same = 0, bitwise = 0, refused = 0;
    for (int trial = 0; trial < 60; ++trial) {
        Mesh a = shapes[static_cast<std::size_t>(trial) % shapes.size()];
        Mesh b = shapes[static_cast<std::size_t>(trial / 4) % shapes.size()];
        if (trial % 10 == 9) a = b = shapes[1];  // two cubes on the grid: coplanar faces
        if (trial % 5 == 4) {
            b.transform(Affine::translation({std::round(20 * unit(rng) - 10), std::round(20 * unit(rng) - 10), 0}));
        } else {
            a.transform(Affine::rotation_deg({360 * unit(rng), 360 * unit(rng), 360 * unit(rng)}));
            b.transform(Affine::translation({30 * unit(rng) - 15, 30 * unit(rng) - 15, 30 * unit(rng) - 15})
                            .compose(Affine::rotation_deg({360 * unit(rng), 360 * unit(rng), 360 * unit(rng)})));
        }
        const bool blend = trial % 3 == 0;
        std::string near_error, whole_error;
        MergeResult near, whole;
        try {
            near = merge(a, b, {.blend = blend});
        } catch (const TopologyError& e) {
            near_error = e.what();
        }
        try {
            whole = merge(a, b, {.blend = blend, .whole_corefinement = true});
        } catch (const TopologyError& e) {
            whole_error = e.what();
        }
        EXPECT_EQ(near_error, whole_error) << "trial " << trial;
        if (!whole_error.empty()) {
            ++refused;
            continue;
        }
        // The same points but for a few crossings (where the corefinement's rounded point is kept,
        // corefine_nodes.h) a few ulps apart, each path giving its own bits in every run; an ulp
        // can swap two vertices in the canonical order, and the blend then walks another mesh.
        const TriangleSoup x = near.mesh.to_soup(), y = whole.mesh.to_soup();
        EXPECT_EQ(near.curve_edges, whole.curve_edges) << "trial " << trial;
        EXPECT_NEAR(mesh_volume(near.mesh), mesh_volume(whole.mesh), 1e-4 * mesh_volume(whole.mesh)) << "trial " << trial;
        if (!blend) {
            ASSERT_EQ(x.vertices.size(), y.vertices.size()) << "trial " << trial;
            EXPECT_EQ(x.triangles.size(), y.triangles.size()) << "trial " << trial;
            double apart = 0;
            for (const Vec3& p : x.vertices) {
                double nearest = 1e300;
                for (const Vec3& q : y.vertices) nearest = std::min(nearest, norm(p - q));
                apart = std::max(apart, nearest);
            }
            EXPECT_LT(apart, 1e-9) << "trial " << trial;
        }
        bitwise += x.vertices == y.vertices;
        ++same;
    }
    EXPECT_GT(same, 30);
    std::printf("near faces vs whole corefinement: %d the same union (%d bit for bit), %d refused alike\n", same,
                bitwise, refused);
}

TEST(MergeStress, ThousandRandomPlacements) {
    std::vector<Mesh> shapes;
    shapes.push_back(sphere(30, {}, 4));
    shapes.push_back(cube(24, {}, 4));
    shapes.push_back(make_primitive(PrimitiveShape::Cylinder, {}, {20, 30, 20}, {.edge_mm = 4}));
    shapes.push_back(make_primitive(PrimitiveShape::Cone, {}, {24, 30, 24}, {.edge_mm = 4}));
    {
        InflateRegion bean;
        for (int i = 0; i < 60; ++i) {
            const double t = 2 * std::numbers::pi * i / 60;
            bean.outer.push_back({22 * std::cos(t), 12 * std::sin(t) + 4 * std::cos(2 * t)});
        }
        shapes.push_back(inflate(bean, {.thickness = 0.8, .edge_mm = 4}));
        InflateRegion ring = bean;
        for (int i = 59; i >= 0; --i) {
            const double t = 2 * std::numbers::pi * i / 60;
            ring.holes.resize(1);
            ring.holes[0].push_back({6 * std::cos(t), 4 * std::sin(t)});
        }
        shapes.push_back(inflate(ring, {.thickness = 0.7, .edge_mm = 3}));
    }
    for (const Mesh& s : shapes) ASSERT_TRUE(validate(s).ok);

    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> unit(0, 1);
    auto pick_shape = [&] { return static_cast<std::size_t>(unit(rng) * static_cast<double>(shapes.size())) % shapes.size(); };
    auto random_rotation = [&] { return Affine::rotation_deg({360 * unit(rng), 360 * unit(rng), 360 * unit(rng)}); };

    int merged = 0, refused = 0, by_kind[6] = {}, volume_checked = 0, doc_checked = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int trial = 0; trial < 1000; ++trial) {
        const std::size_t ia = pick_shape(), ib = pick_shape();
        Affine ta, tb;
        const int kind = trial % 6;
        ++by_kind[kind];
        switch (kind) {
            case 0:  // random rotation and offset: mostly crossing, some apart
            case 1:
                ta = random_rotation();
                tb = Affine::translation({40 * unit(rng) - 20, 40 * unit(rng) - 20, 40 * unit(rng) - 20})
                         .compose(random_rotation());
                break;
            case 2:  // axis-aligned on a 1 mm grid: coplanar faces and edges among cubes and cylinders
                tb = Affine::translation({std::round(30 * unit(rng) - 15), std::round(30 * unit(rng) - 15),
                                          std::round(30 * unit(rng) - 15)});
                break;
            case 3:  // the same shape, same place or shifted along one axis (coplanar overlap)
                tb = Affine::translation({unit(rng) < 0.3 ? 0.0 : std::round(20 * unit(rng)), 0, 0});
                break;
            case 4:  // touching at a vertex: B is A mirrored across a plane through A's top vertex
                break;
            case 5:  // nearly touching: B just above A's top, or just sunk in
                ta = random_rotation();
                break;
        }
        Mesh a = shapes[ia];
        a.transform(ta);
        Mesh b = kind == 3 ? a : shapes[ib];
        if (kind == 3) b.transform(tb);
        else if (kind == 4) b = mirrored_on_top(a);
        else if (kind == 5) {
            b.transform(random_rotation());
            auto [la, ha] = a.bounds();
            auto [lb, hb] = b.bounds();
            const double gap = (unit(rng) - 0.7) * 0.5;  // from 0.35 mm into A to 0.15 mm above it
            b.transform(Affine::translation({0.5 * (la.x + ha.x - lb.x - hb.x), ha.y - lb.y + gap,
                                             0.5 * (la.z + ha.z - lb.z - hb.z)}));
        } else {
            b.transform(tb);
        }

        // Through the Document: the stroke runs from a point where A is in front to one where B is.
        Document doc;
        add_object(doc, "a", a);
        add_object(doc, "b", b);
        const Camera& cam = doc.camera();
        const MeshPicker pa(a), pb(b);
        auto front_point = [&](const Mesh& m, const MeshPicker& mine, const MeshPicker& other) -> std::optional<Vec2> {
            auto [lo, hi] = m.bounds();
            for (int i = 1; i < 8; ++i)
                for (int j = 1; j < 8; ++j) {
                    const Vec2 uv{lo.x + (hi.x - lo.x) * i / 8.0, lo.y + (hi.y - lo.y) * j / 8.0};
                    const auto h = mine.first_hit(cam.ray(uv));
                    const auto o = other.first_hit(cam.ray(uv));
                    if (h && (!o || h->distance < o->distance - 1e-6)) return uv;
                }
            return std::nullopt;
        };
        const auto ua = front_point(a, pa, pb), ub = front_point(b, pb, pa);
        const bool blend = trial % 2 == 1;
        bool ok = false;
        std::string message;
        if (ua && ub) {
            ++doc_checked;
            const auto before = snapshot(doc);
            try {
                step(doc, {{"op", "merge"}, {"stroke", {{ua->x, ua->y}, {ub->x, ub->y}}}, {"blend", blend}});
                ok = true;
            } catch (const TopologyError& e) {
                message = e.what();
                EXPECT_EQ(snapshot(doc), before) << "trial " << trial << ": the scene changed on refusal";
                EXPECT_EQ(doc.objects().size(), 2u);
            }
        }
        Mesh result;
        if (ok) {
            ASSERT_EQ(doc.objects().size(), 1u) << "trial " << trial;
            EXPECT_EQ(doc.objects()[0].id, "a");
            result = doc.objects()[0].world_mesh();
        } else if (!ua || !ub) {
            try {
                result = merge(a, b, {.blend = blend}).mesh;
                ok = true;
            } catch (const TopologyError& e) {
                message = e.what();
            }
        }
        if (ok) {
            ++merged;
            const MeshReport r = validate(result);
            EXPECT_TRUE(r.ok) << "trial " << trial << " kind " << kind << ": " << r.to_json().dump();
            EXPECT_EQ(r.components, 1u) << "trial " << trial;
            if (!blend) {
                try {
                    const double vi = mesh_volume(intersect(a, b));
                    const double expected = mesh_volume(a) + mesh_volume(b) - vi;
                    EXPECT_NEAR(r.volume, expected, 0.005 * expected) << "trial " << trial;
                    ++volume_checked;
                } catch (const TopologyError&) {
                    // The intersection alone may pinch where the union does not; rare.
                }
            }
        } else {
            ++refused;
            EXPECT_FALSE(message.empty());
            EXPECT_TRUE(message.find("Wrong placement") != std::string::npos ||
                        message.find("intersects itself") != std::string::npos)
                << "trial " << trial << ": " << message;
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("stress: %d merged, %d refused, %d volume-checked, %d through the document, %.1f s\n", merged, refused,
                volume_checked, doc_checked, seconds);
    EXPECT_EQ(merged + refused, 1000);
    EXPECT_GT(merged, 300);
    EXPECT_GT(refused, 100);   // the touching kinds are refused
    EXPECT_GT(volume_checked, 150);
    EXPECT_GT(doc_checked, 600);
}

// corefine_nodes.h: a crossing's point depends on the geometry only, not on which end of the edge
// or which corner of the face the corefinement happened to list first (that order follows memory
// addresses, and the merged bunny's patterns differed in 1 run of 4 because of it).
TEST(CorefineNodes, EdgeFacePointIsTheCrossingWhateverTheOrder) {
    // x = 1, y = 2 crossing the plane z = 1: exactly (1, 2, 1).
    const Vec3 p{1, 2, -3}, q{1, 2, 5};
    const std::array<Vec3, 3> t{Vec3{0, 0, 1}, Vec3{4, 0, 1}, Vec3{0, 4, 1}};
    const auto x = canonical_edge_face_point(p, q, t[0], t[1], t[2]);
    ASSERT_TRUE(x.has_value());
    EXPECT_EQ(*x, (Vec3{1, 2, 1}));
    // A skew crossing: every order of the ends and of the corners gives the same bits, on the
    // segment and on the plane.
    const Vec3 a{0.1, 0.3, 0.7}, b{10.3, -1.7, 2.9}, c{-3.3, 8.1, 1.1};
    const Vec3 s{2.7, 1.9, -4.3}, e{1.1, 2.3, 9.7};
    const auto ref = canonical_edge_face_point(s, e, a, b, c);
    ASSERT_TRUE(ref.has_value());
    const Vec3 n = normalized(cross(b - a, c - a));
    EXPECT_NEAR(dot(n, *ref - a), 0.0, 1e-12);
    EXPECT_NEAR(norm(cross(*ref - s, e - s)), 0.0, 1e-11);
    std::array<Vec3, 3> corners{a, b, c};
    std::sort(corners.begin(), corners.end(), [](Vec3 u, Vec3 v) { return u.x < v.x; });
    do {
        for (bool flip : {false, true}) {
            const auto y = flip ? canonical_edge_face_point(e, s, corners[0], corners[1], corners[2])
                                : canonical_edge_face_point(s, e, corners[0], corners[1], corners[2]);
            ASSERT_TRUE(y.has_value());
            EXPECT_EQ(*y, *ref);
        }
    } while (std::next_permutation(corners.begin(), corners.end(), [](Vec3 u, Vec3 v) { return u.x < v.x; }));
    // Parallel to the plane: no crossing to recompute.
    EXPECT_FALSE(canonical_edge_face_point({0, 0, 2}, {1, 1, 2}, t[0], t[1], t[2]).has_value());
}

TEST(CorefineNodes, EdgeEdgePointIsTheCrossingWhateverTheOrder) {
    // The diagonals of a square meet at its centre.
    const auto x = canonical_edge_edge_point({0, 0, 0}, {2, 2, 0}, {0, 2, 0}, {2, 0, 0});
    ASSERT_TRUE(x.has_value());
    EXPECT_EQ(*x, (Vec3{1, 1, 0}));
    const Vec3 p1{0.3, 0.1, 0.2}, q1{7.9, 3.3, 1.7}, p2{5.1, -2.2, 0.4}, q2{1.3, 4.9, 1.3};
    const auto ref = canonical_edge_edge_point(p1, q1, p2, q2);
    ASSERT_TRUE(ref.has_value());
    for (int k = 0; k < 8; ++k) {
        Vec3 a = p1, b = q1, c = p2, d = q2;
        if (k & 1) std::swap(a, b);
        if (k & 2) std::swap(c, d);
        const auto y = (k & 4) ? canonical_edge_edge_point(c, d, a, b) : canonical_edge_edge_point(a, b, c, d);
        ASSERT_TRUE(y.has_value());
        EXPECT_EQ(*y, *ref);
    }
    EXPECT_FALSE(canonical_edge_edge_point({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}).has_value());
}

// The same merge, again and again with the heap in another state each time (the corefinement's
// order follows addresses): the same bytes every time.
TEST(CorefineNodes, MergeGivesTheSameBytesWhateverTheHeap) {
    const Mesh a = sphere(40, {}, 2.0), b = sphere(30, {7, 25, 3}, 1.5);
    std::vector<Vec3> first;
    std::vector<std::unique_ptr<char[]>> ballast;
    std::mt19937 rng(7);
    for (int run = 0; run < 6; ++run) {
        for (int k = 0; k < 50; ++k) ballast.emplace_back(new char[std::uniform_int_distribution<int>(1, 5000)(rng)]);
        const Mesh ca = a, cb = b;
        const MergeResult r = merge(ca, cb, {.blend = false});
        std::vector<Vec3> pos;
        for (VertexId v : r.mesh.surface().vertices()) pos.push_back(r.mesh.position(v));
        if (run == 0)
            first = pos;
        else
            ASSERT_TRUE(pos == first) << "run " << run << " moved a vertex";
        if (run % 2) ballast.erase(ballast.begin(), ballast.begin() + static_cast<long>(ballast.size() / 2));
    }
}
