// tests/core/suggest_seams_test.cpp — "Suggest seams" (pattern/suggest_seams.h): the proposals
// are cut and flattened again here by the ordinary pipeline (seam_cut + flatten_patches) and the
// pieces measured against bounds reasoned from the shapes:
//  - Sphere. A gore of a sphere between meridians Δλ apart strains like K·w² (K = 1/R², w its
//    width): issue 9 measured 1.27 % mean edge strain for 6 gores (60°), so 4 lunes of 90° come
//    to ≈ 1.27 · (90/60)² ≈ 2.9 % and 3 lunes of 120° ≈ 5 %. A hemisphere (the best two-piece
//    layout) is far over: its rim of 2πR must lie round a disk whose radius, the distance from
//    pole to rim, is πR/2, i.e. 2πR against π²R, 57 % apart before the stretch is shared out.
//    So 3 % needs at least 3 pieces, and halving pieces (4 lunes, then up to 8 octant-sized
//    pieces of ≤ 90° each way, ≈ 1.5 %) needs at most 8.
//  - Elongated ellipsoid (semi-axes 20, 20, 60). Its curvature is mostly far lower than a
//    sphere's: on the equator K = 1/(20 · 180) (the meridian's radius of curvature there is
//    c²/a = 180 mm), so a front or back half, about w = π·20 mm wide, has K·w² ≈ 1.1 against
//    (π/2)² ≈ 2.5 for the sphere's 90° lune (≈ 2.9 %): ≈ 1.3 % in its long middle, more in the
//    small, round tips (radius of curvature a²/c = 6.7 mm). So the front/back split (two pieces,
//    the least any closed surface needs) is about enough; at most 4 pieces.
//  - Cylinder with caps: creases at the rims, two flat caps (strain 0, area πr²) and a side that
//    opens into a rectangle (developable: strain ≈ 0, area 2πrh): exactly 3 pieces.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <set>

#include "core/mesh/io.h"
#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/ops/boolean.h"
#include "core/pattern/pattern_check.h"
#include "core/pattern/seam_project.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/suggest_seams.h"
#include "core/util/errors.h"
#include "seam_test_support.h"

namespace easytoy {
namespace {

constexpr double kPi = std::numbers::pi;

struct Check {
    SeamCut cut;
    std::vector<FlatPatch> flats;
    double worst = 0;
};

// The proposals (plus `existing`) cut and flattened by the ordinary pipeline.
Check recut(const Mesh& mesh, const std::vector<Seam>& existing, const SuggestSeamsResult& r) {
    std::vector<Seam> all = existing;
    all.insert(all.end(), r.seams.begin(), r.seams.end());
    Check c;
    c.cut = cut_along_seams(mesh, all);
    const MeshReport rep = validate(c.cut.mesh);
    EXPECT_TRUE(rep.ok) << (rep.problems.empty() ? "" : rep.problems.front());
    for (std::size_t i = 0; i < c.cut.topology.size(); ++i)
        EXPECT_TRUE(c.cut.topology[i].is_disk) << c.cut.topology[i].message;
    c.flats = flatten_patches(c.cut.patches);
    for (const FlatPatch& f : c.flats) {
        c.worst = std::max(c.worst, f.mean_edge_strain);
        EXPECT_FALSE(f.boundary_overlaps);
    }
    return c;
}

void expect_named(const SuggestSeamsResult& r, const std::vector<Seam>& existing) {
    std::set<std::string> ids;
    for (const Seam& s : existing) ids.insert(s.id);
    for (const Seam& s : r.seams) {
        EXPECT_FALSE(s.id.empty());
        EXPECT_TRUE(ids.insert(s.id).second) << "duplicate seam id " << s.id;
        EXPECT_GE(s.path.size(), 2u);
    }
}

// An open proposal ends on a seam: on the user's `seam`, at one of its own anchors, or on another
// proposal (a dart's tip is free: only checked when there are no darts).
void expect_ends_on_seams(const SuggestSeamsResult& r, const Seam& seam) {
    for (const Seam& s : r.seams) {
        if (s.closed) continue;
        for (const SurfaceAnchor& end : {s.path.front(), s.path.back()}) {
            bool on = false;
            for (const SurfaceAnchor& a : seam.path) on = on || a == end;
            for (const Seam& t : r.seams)
                if (&t != &s)
                    for (const SurfaceAnchor& a : t.path) on = on || a == end;
            EXPECT_TRUE(on || r.darts > 0) << "seam " << s.id << " ends off every other seam";
        }
    }
}

TEST(SuggestSeams, SphereReachesThreePercentWithAFewGores) {
    const Mesh sphere = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {100, 100, 100}, {.edge_mm = 3});
    std::vector<double> seen;
    const Progress progress = [&](double f) {
        seen.push_back(f);
        return true;
    };
    const SuggestSeamsResult r = suggest_seams(sphere, {}, {.progress = progress});
    std::cout << "sphere, " << sphere.num_faces() << " faces: " << r.message << ", " << r.darts << " darts\n";
    EXPECT_TRUE(r.reached) << r.message;
    EXPECT_GE(r.pieces, 3) << r.message;
    EXPECT_LE(r.pieces, 8) << r.message;
    expect_named(r, {});
    const Check c = recut(sphere, {}, r);
    EXPECT_EQ(static_cast<int>(c.cut.patches.size()), r.pieces);
    EXPECT_LE(c.worst, 0.03) << r.message;
    ASSERT_EQ(r.piece_strain.size(), c.flats.size());
    // The pieces cover the sphere: their areas sum to the mesh's, up to the seam vertices welded
    // along the seams (each moves by under 20 % of an edge along a chord of the sphere: 4e-6 of
    // the area here).
    double area = 0;
    for (const Patch& p : c.cut.patches) area += test::patch_area(p);
    EXPECT_NEAR(area, test::mesh_area(sphere), 2e-5 * area);
    // Progress ran forwards from 0 to 1.
    ASSERT_FALSE(seen.empty());
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i] + 1e-12, seen[i - 1]);
}

TEST(SuggestSeams, ElongatedEllipsoidReachesTheTarget) {
    const Mesh egg = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {40, 40, 120}, {.edge_mm = 2});
    const SuggestSeamsResult r = suggest_seams(egg, {});
    std::cout << "ellipsoid, " << egg.num_faces() << " faces: " << r.message << ", " << r.darts << " darts\n";
    EXPECT_TRUE(r.reached) << r.message;
    EXPECT_GE(r.pieces, 2) << r.message;
    EXPECT_LE(r.pieces, 4) << r.message;
    const Check c = recut(egg, {}, r);
    EXPECT_LE(c.worst, 0.03) << r.message;
}

// A toy symmetric about one plane only (x = 0: a bent, tapered egg, like a symmetrized body)
// gets mirrored seams, so every piece is its own mirror image or has a twin: the piece whose
// centroid is its centroid mirrored, of the same area. Mirror symmetry maps pieces onto pieces
// of equal area; the sphere's triangulation is not mirror-exact, so the seams' images fall on
// other edges (hence 1 %, where symmetrize's exact mirror gives twins within 0.5 %). Without the
// mirroring this toy's pieces are 6 mm and 9 % of their area off their images.
TEST(SuggestSeams, SymmetricObjectGetsTwinPieces) {
    Mesh egg = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {50, 40, 110}, {.edge_mm = 2.5});
    for (VertexId v : egg.surface().vertices()) {
        const Vec3 p = egg.position(v);
        // Bent forwards along its length and wider at the bottom: no symmetry but x = 0.
        egg.set_position(v, {p.x * (1 - 0.004 * p.z), p.y + 0.006 * p.z * p.z, p.z});
    }
    // Splits only, to a low target: 8 pieces, most of them off the plane (with darts, or at 3 %,
    // the greedy search happens to stay symmetric on this shape even without the mirroring).
    SuggestSeamsOptions options;
    options.darts = false;
    options.max_strain = 0.012;
    const SuggestSeamsResult r = suggest_seams(egg, {}, options);
    std::cout << "bent egg, " << egg.num_faces() << " faces: " << r.message << ", " << r.darts << " darts\n";
    const Check c = recut(egg, {}, r);
    ASSERT_GE(c.cut.patches.size(), 2u);
    struct Piece {
        Vec3 centroid;
        double area;
    };
    std::vector<Piece> pieces;
    for (const Patch& p : c.cut.patches) {
        Vec3 sum{0, 0, 0};
        double area = 0;
        for (const auto& t : p.triangles) {
            const Vec3 a = p.positions[t[0]], b = p.positions[t[1]], q = p.positions[t[2]];
            const double w = 0.5 * norm(cross(b - a, q - a));
            sum = sum + (w / 3) * (a + b + q), area += w;
        }
        pieces.push_back({(1 / area) * sum, area});
    }
    int twins = 0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Vec3 image{-pieces[i].centroid.x, pieces[i].centroid.y, pieces[i].centroid.z};
        std::size_t j = 0;
        for (std::size_t k = 1; k < pieces.size(); ++k)
            if (norm(pieces[k].centroid - image) < norm(pieces[j].centroid - image)) j = k;
        EXPECT_LT(norm(pieces[j].centroid - image), 1.0) << "piece " << i + 1 << " has no mirror image";
        EXPECT_NEAR(pieces[j].area, pieces[i].area, 0.01 * pieces[i].area) << "pieces " << i + 1 << " and " << j + 1;
        twins += j != i;
    }
    EXPECT_GE(twins, 2) << "no piece off the plane: the test shape is too simple";
}

// A ball with a hooked tail held out towards the viewer (a tube 14 mm thick rising 45 mm from
// the ball, then bending sideways for 60 mm), cut front from back along the ball's outline: the
// whole tail is on the front piece. A closed finger on a piece cannot lie flat (a tube has to be
// opened along its length), and laid out whole it collapses. Opened along its own length and cut
// from the ball, a tube is developable (strain ≈ 0 but at its round ends) and the rest is a
// sphere's: the 3 % target is reached like the ball's (≥ 3 pieces, and a few for the tail), with
// no degenerate flat triangle and no sliver.
TEST(SuggestSeams, AHookedTailOnOnePieceIsOpenedAlongItsLength) {
    const double edge = 3.5;
    const Mesh ball = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {80, 80, 80}, {.edge_mm = edge});
    const Mesh rise = make_primitive(PrimitiveShape::Sphere, {22, 0, 45}, {14, 14, 72}, {.edge_mm = edge});
    const Mesh bend = make_primitive(PrimitiveShape::Sphere, {48, 0, 75}, {66, 14, 14}, {.edge_mm = edge});
    const Mesh toy = merge(merge(ball, rise).mesh, bend).mesh;
    ASSERT_TRUE(validate(toy).ok);
    const Seam outline = test::outline_along(outline_seam(toy, {}, Camera{}), "A");
    for (const SurfaceAnchor& a : outline.path) ASSERT_LT(a.point.z, 12) << "the outline runs along the tail";
    SuggestSeamsOptions splits;  // no darts: a dart could only nibble at the tail's collapse
    splits.darts = false;
    const SuggestSeamsResult r = suggest_seams(toy, {outline}, splits);
    std::cout << "ball with a hooked tail, " << toy.num_faces() << " faces: " << r.message << ", " << r.darts << " darts\n";
    EXPECT_TRUE(r.reached) << r.message;
    EXPECT_LE(r.pieces, 16) << r.message;
    const Check c = recut(toy, {outline}, r);
    EXPECT_LE(c.worst, 0.03) << r.message;
    const StageCheck patches = check_patches(c.cut.patches);
    EXPECT_TRUE(patches.ok()) << patches.message();
    const StageCheck flats = check_flats(c.cut.patches, c.flats);
    EXPECT_TRUE(flats.ok()) << flats.message();
}

TEST(SuggestSeams, CylinderComesOutAsSideAndTwoCaps) {
    const double radius = 30, height = 100;
    const Mesh cyl = make_primitive(PrimitiveShape::Cylinder, {0, 0, 0}, {2 * radius, height, 2 * radius}, {.edge_mm = 3});
    const SuggestSeamsResult r = suggest_seams(cyl, {});
    std::cout << "cylinder, " << cyl.num_faces() << " faces: " << r.message << ", " << r.darts << " darts\n";
    EXPECT_TRUE(r.reached) << r.message;
    EXPECT_EQ(r.pieces, 3) << r.message;
    EXPECT_EQ(r.darts, 0);
    const Check c = recut(cyl, {}, r);
    ASSERT_EQ(c.cut.patches.size(), 3u);
    int caps = 0, sides = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        const double a = test::patch_area(c.cut.patches[i]);
        // The polygonal rim loses a little area against the circle (edge 3 mm on r = 30: < 1 %).
        if (std::abs(a / (kPi * radius * radius) - 1) < 0.02) {
            ++caps;
            EXPECT_LT(c.flats[i].mean_edge_strain, 0.001);
        } else if (std::abs(a / (2 * kPi * radius * height) - 1) < 0.02) {
            ++sides;
            EXPECT_LT(c.flats[i].mean_edge_strain, 0.005);
        }
    }
    EXPECT_EQ(caps, 2);
    EXPECT_EQ(sides, 1);
}

TEST(SuggestSeams, KeepsExistingSeamsAndJoinsThem) {
    // The user's equator splits the sphere into two hemispheres; the proposals cut them further
    // and end on the equator at its own anchors.
    const Mesh& sphere = test::sphere();
    MeshPicker picker(sphere);
    std::vector<Seam> existing{test::equator(picker, 48)};
    const SuggestSeamsResult r = suggest_seams(sphere, existing, {.creases = false});
    std::cout << "sphere with an equator: " << r.message << ", " << r.darts << " darts\n";
    EXPECT_TRUE(r.reached) << r.message;
    expect_named(r, existing);
    const Check c = recut(sphere, existing, r);
    EXPECT_LE(c.worst, 0.03);
    EXPECT_GE(c.cut.patches.size(), 4u);  // each hemisphere cut at least once
    EXPECT_LE(c.cut.patches.size(), 8u);
    expect_ends_on_seams(r, existing[0]);
}

TEST(SuggestSeams, CoarseSearchGivesSeamsOnTheMeshItself) {
    // A 20k-face sphere (edge 1.9 mm) is searched on a 3,000-face copy (search_faces) and the
    // seams carried back. The same bounds as above hold (3 % needs 3 to 8 lune-like pieces, here
    // 4 to 8 with the user's equator), and what comes back is a seam of this mesh: every anchor on
    // one of its faces, where its barycentric weights put it, and every open proposal ending on
    // the equator at one of the equator's own anchors or on another proposal.
    const Mesh fine = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {2 * test::R, 2 * test::R, 2 * test::R},
                                     {.edge_mm = 1.9});
    ASSERT_GT(fine.num_faces(), 2 * SuggestSeamsOptions{}.search_faces);
    MeshPicker picker(fine);
    const std::vector<Seam> existing{test::equator(picker, 48)};
    const SuggestSeamsResult r = suggest_seams(fine, existing, {.creases = false});
    std::cout << "20k sphere with an equator, coarse search: " << r.message << ", " << r.darts << " darts, found on "
              << r.searched_faces << " faces\n";
    EXPECT_TRUE(r.reached) << r.message;
    EXPECT_LT(r.searched_faces, fine.num_faces() / 2);  // the copy's seams were used, not a search on the mesh
    expect_named(r, existing);
    for (const Seam& s : r.seams)
        for (const SurfaceAnchor& a : s.path) {
            ASSERT_LT(a.face, fine.num_faces());
            const auto c = fine.corners(FaceId(a.face));
            const Vec3 at = a.barycentric.x * fine.position(c[0]) + a.barycentric.y * fine.position(c[1]) +
                            a.barycentric.z * fine.position(c[2]);
            EXPECT_LT(norm(at - a.point), 1e-6) << "seam " << s.id;
            EXPECT_NEAR(norm(a.point), test::R, 0.1) << "seam " << s.id;  // on the sphere (chord error ~0.01 mm)
        }
    const Check c = recut(fine, existing, r);
    EXPECT_LE(c.worst, 0.03);
    EXPECT_GE(c.cut.patches.size(), 4u);
    EXPECT_LE(c.cut.patches.size(), 8u);
    expect_ends_on_seams(r, existing[0]);
}

// The same proposals (ids and paths, bit for bit) and pieces.
void expect_same_seams(const SuggestSeamsResult& a, const SuggestSeamsResult& b) {
    ASSERT_EQ(a.seams.size(), b.seams.size());
    for (std::size_t i = 0; i < a.seams.size(); ++i) {
        EXPECT_EQ(a.seams[i].id, b.seams[i].id);
        EXPECT_TRUE(a.seams[i].path == b.seams[i].path) << "seam " << a.seams[i].id;
    }
    EXPECT_EQ(a.pieces, b.pieces);
}

// Step 3 tries its candidates on both cores; which finishes first must not change the choice.
TEST(SuggestSeams, SameSeamsOnOneCoreAsOnTwo) {
    const Mesh mesh = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {80, 60, 160}, {.edge_mm = 4});
    SuggestSeamsOptions one, two;
    one.threads = 1;
    two.threads = 2;
    one.search_faces = two.search_faces = 0;  // the search itself, on the mesh
    const SuggestSeamsResult a = suggest_seams(mesh, {}, one);
    const SuggestSeamsResult b = suggest_seams(mesh, {}, two);
    ASSERT_GE(a.seams.size(), 2u);  // more than the front/back split: step 3 ran
    expect_same_seams(a, b);
    EXPECT_EQ(a.worst_strain, b.worst_strain);
}

TEST(SuggestSeams, SecondSearchFromWhereItPartsGivesTheSameSeamsAsFromTheStart) {
    // The corpus's imported bear (CGAL's bear_bis, 20k triangles) at 200 mm: its first search
    // leaves a piece whose outline crosses itself, so step 5 searches again. Going on from where
    // that search parts from the first must give what searching again from the start gives, bit
    // for bit.
    Mesh bear = read_mesh(std::filesystem::path(EASYTOY_SOURCE_DIR) / "tests/corpus/data/bear_bis.off").mesh;
    const auto [lo, hi] = bear.bounds();
    bear.transform(Affine::scaling(Vec3{1, 1, 1} * (200.0 / std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}))));
    SuggestSeamsOptions resumed, fresh;
    fresh.resume_second_search = false;
    const SuggestSeamsResult a = suggest_seams(bear, {}, resumed);
    const SuggestSeamsResult b = suggest_seams(bear, {}, fresh);
    ASSERT_EQ(a.searches, 2) << "the bear's first search no longer crosses: this test needs another toy";
    EXPECT_EQ(b.searches, 2);
    expect_same_seams(a, b);
    EXPECT_EQ(a.darts, b.darts);
    EXPECT_EQ(a.worst_strain, b.worst_strain);
    EXPECT_EQ(a.piece_strain, b.piece_strain);
    EXPECT_EQ(a.message, b.message);
}

TEST(SuggestSeams, CancelThrowsOperationCancelled) {
    const Mesh& sphere = test::sphere();
    int calls = 0;
    const Progress stop = [&](double) { return ++calls < 5; };
    EXPECT_THROW(suggest_seams(sphere, {}, {.progress = stop}), OperationCancelled);
}

TEST(SuggestSeams, BadInputIsRefusedClearly) {
    EXPECT_THROW(
        {
            try {
                suggest_seams(Mesh{}, {});
            } catch (const InvalidInput& e) {
                EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
                throw;
            }
        },
        InvalidInput);
    // An open mesh: the sphere without one triangle.
    TriangleSoup soup = test::sphere().to_soup();
    soup.triangles.pop_back();
    const Mesh open = Mesh::from_soup(soup);
    EXPECT_THROW(
        {
            try {
                suggest_seams(open, {});
            } catch (const TopologyError& e) {
                EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
                throw;
            }
        },
        TopologyError);
    EXPECT_THROW(suggest_seams(test::sphere(), {}, {.max_strain = 0}), InvalidInput);
    EXPECT_THROW(suggest_seams(test::sphere(), {}, {.max_strain = 1.5}), InvalidInput);
    EXPECT_THROW(suggest_seams(test::sphere(), {}, {.max_pieces = 1}), InvalidInput);
    // A bad existing seam is named as seam_cut names it.
    Seam bad;
    bad.id = "Q";
    bad.path.resize(1);
    EXPECT_THROW(suggest_seams(test::sphere(), {bad}), InvalidInput);
}

}  // namespace
}  // namespace easytoy
