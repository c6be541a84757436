// Seams: cutting a mesh along seams into patches (projection and the silhouette seam:
// seam_project_test.cpp). Expected values come from the analytic shapes: a sphere of radius R has
// area 4πR² and great circles of length 2πR; a spherical cap of angular radius α has area
// 2πR²(1 − cos α); a cylinder's side is 2πR·H; a torus cut once round its tube is a tube.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

#include "seam_test_support.h"
#include "core/mesh/io.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/pattern_check.h"
#include "core/pattern/seam_project.h"
#include "core/util/errors.h"

using namespace easytoy;
using namespace easytoy::test;

TEST(SeamCut, EquatorSplitsSphereIntoTwoEqualHemispheres) {
    const MeshPicker picker(sphere());
    const std::vector<Seam> seams{equator(picker)};
    const SeamCut cut = cut_along_seams(sphere(), seams);
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    const double a0 = patch_area(cut.patches[0]), a1 = patch_area(cut.patches[1]);
    for (std::size_t i = 0; i < 2; ++i) {
        const Patch& p = cut.patches[i];
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        EXPECT_TRUE(cut.topology[i].message.empty());
        EXPECT_NEAR(patch_area(p), 2 * kPi * R * R, 0.01 * 2 * kPi * R * R);
        ASSERT_EQ(p.boundary_loops.size(), 1u);
        EXPECT_NEAR(loop_length(p, p.boundary_loops[0]), 2 * kPi * R, 0.01 * 2 * kPi * R);
        for (int s : p.boundary_seam[0]) EXPECT_EQ(s, 0);
        // The patch lies on the left of its boundary seen from outside: the northern patch's
        // boundary runs counter-clockwise seen from +y (increasing longitude goes from +x to +z,
        // which is clockwise seen from +y), so the signed area in the (z, x) plane is positive.
        double signed_area = 0;
        const auto& loop = p.boundary_loops[0];
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const Vec3 a = p.positions[loop[k]], b = p.positions[loop[(k + 1) % loop.size()]];
            signed_area += a.z * b.x - b.z * a.x;
        }
        const bool north = p.positions[p.triangles[0][0]].y > 0;
        EXPECT_EQ(signed_area > 0, north);
    }
    EXPECT_NEAR(a0, a1, 0.01 * a0);
    // Seam vertices lie exactly on the equator plane.
    ASSERT_GE(cut.seam_vertices[0].size(), 40u);
    for (std::uint32_t v : cut.seam_vertices[0]) EXPECT_NEAR(cut.mesh.position(VertexId(v)).y, 0, 1e-9);
    for (std::size_t e = 0; e < cut.edge_seam.size(); ++e)
        if (cut.edge_seam[e] == 0) {
            const SurfaceMesh& sm = cut.mesh.surface();
            const HalfedgeId h = sm.halfedge(EdgeId(static_cast<SurfaceMesh::size_type>(e)));
            EXPECT_NEAR(cut.mesh.position(sm.source(h)).y, 0, 1e-9);
            EXPECT_NEAR(cut.mesh.position(sm.target(h)).y, 0, 1e-9);
        }
    // Both sides share the seam's cut-mesh vertices.
    std::set<std::uint32_t> s0, s1;
    for (std::uint32_t v : cut.patches[0].boundary_loops[0]) s0.insert(cut.patches[0].source_vertex[v]);
    for (std::uint32_t v : cut.patches[1].boundary_loops[0]) s1.insert(cut.patches[1].source_vertex[v]);
    EXPECT_EQ(s0, s1);
    EXPECT_EQ(s0.size(), cut.seam_vertices[0].size());
}

TEST(SeamCut, SixMeridiansCutSixGores) {
    const MeshPicker picker(sphere());
    std::vector<Seam> seams;
    for (int k = 0; k < 6; ++k) seams.push_back(meridian(picker, 60.0 * k, std::string("ABCDEF").substr(static_cast<std::size_t>(k), 1)));
    const SeamCut cut = cut_along_seams(sphere(), seams);
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
        const Patch& p = cut.patches[i];
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        EXPECT_NEAR(patch_area(p), 4 * kPi * R * R / 6, 0.02 * 4 * kPi * R * R / 6);
        // Two half meridians of length πR each.
        EXPECT_NEAR(boundary_length(p), 2 * kPi * R, 0.01 * 2 * kPi * R);
        const std::set<int> on(p.boundary_seam[0].begin(), p.boundary_seam[0].end());
        EXPECT_EQ(on.size(), 2u);
    }
    // Every seam vertex lies on its meridian's plane (through the y axis at its longitude).
    for (int k = 0; k < 6; ++k) {
        const Vec3 n = cross(direction(0, 60.0 * k), {0, 1, 0});
        for (std::uint32_t v : cut.seam_vertices[k]) EXPECT_NEAR(dot(cut.mesh.position(VertexId(v)), n), 0, 1e-9);
    }
}

TEST(SeamCut, CrossingSeamsEquatorAndMeridiansCutTwelvePieces) {
    const MeshPicker picker(sphere());
    std::vector<Seam> seams{equator(picker)};
    for (int k = 0; k < 6; ++k) seams.push_back(meridian(picker, 30.0 + 60.0 * k, std::string("ABCDEF").substr(static_cast<std::size_t>(k), 1)));
    const SeamCut cut = cut_along_seams(sphere(), seams);
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 12u);
    for (std::size_t i = 0; i < cut.patches.size(); ++i) {
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        EXPECT_NEAR(patch_area(cut.patches[i]), 4 * kPi * R * R / 12, 0.03 * 4 * kPi * R * R / 12);
        // Two quarter meridians (πR/2 each) and a sixth of the equator (πR/3).
        EXPECT_NEAR(boundary_length(cut.patches[i]), kPi * R + kPi * R / 3, 0.01 * 4 * kPi * R / 3);
    }
}

TEST(SeamCut, SlitStaysInOnePatchAndItsBoundaryGoesRoundIt) {
    const MeshPicker picker(sphere());
    Seam slit;
    slit.id = "S";
    for (double lat : {-30.0, -15.0, 0.0, 15.0, 30.0}) slit.path.push_back(sphere_anchor(picker, lat, 20));
    const SeamCut cut = cut_along_seams(sphere(), {slit});
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 1u);
    const Patch& p = cut.patches[0];
    EXPECT_TRUE(cut.topology[0].is_disk) << cut.topology[0].message;
    ASSERT_EQ(p.boundary_loops.size(), 1u);
    // Both sides of a slit of length R·π/3 (60° of a great circle).
    EXPECT_NEAR(loop_length(p, p.boundary_loops[0]), 2 * kPi * R / 3, 0.01 * 2 * kPi * R / 3);
    // Interior vertices are duplicated, the two tips are not.
    const std::size_t chain = cut.seam_vertices[0].size();
    EXPECT_EQ(p.positions.size(), cut.mesh.num_vertices() + chain - 2);
    EXPECT_EQ(p.boundary_loops[0].size(), 2 * (chain - 1));
}

TEST(SeamCut, DartFromTheEquatorLengthensTheNorthernBoundary) {
    const MeshPicker picker(sphere());
    const Seam e = equator(picker);
    Seam dart;
    dart.id = "D";
    dart.path.push_back(e.path[0]);  // starts exactly on the equator seam's anchor at longitude 0
    for (double lat : {15.0, 30.0, 45.0}) dart.path.push_back(sphere_anchor(picker, lat, 0));
    const SeamCut cut = cut_along_seams(sphere(), {e, dart});
    expect_valid_cut(sphere(), cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const Patch& p = cut.patches[i];
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        const bool north = p.positions[p.triangles[0][0]].y > 0;
        const double expected = 2 * kPi * R + (north ? 2 * kPi * R / 4 : 0);
        EXPECT_NEAR(boundary_length(p), expected, 0.01 * expected);
        const std::set<int> on(p.boundary_seam[0].begin(), p.boundary_seam[0].end());
        EXPECT_EQ(on.size(), north ? 2u : 1u);
    }
}

TEST(SeamCut, TorusCutOnceIsATubeAndIsRefusedWithAMessage) {
    const Mesh t = torus(60, 30);
    const MeshPicker picker(t);
    const double a0 = kPi / 60;  // half a grid step: the seam crosses edges
    const Vec3 radial{std::cos(a0), 0, std::sin(a0)};
    Seam s;
    s.id = "T";
    s.closed = true;
    for (int k = 0; k < 8; ++k) {
        const double b = 2 * kPi * k / 8;
        const Vec3 d = std::cos(b) * radial + Vec3{0, std::sin(b), 0};
        s.path.push_back(ray_anchor(picker, 60 * radial, d, d));
    }
    const SeamCut cut = cut_along_seams(t, {s});
    expect_valid_cut(t, cut);
    ASSERT_EQ(cut.patches.size(), 1u);
    const DiskCheck& top = cut.topology[0];
    EXPECT_FALSE(top.is_disk);
    EXPECT_EQ(top.euler, 0);
    EXPECT_EQ(top.boundary_loops, 2);
    EXPECT_NE(top.message.find("piece 0"), std::string::npos) << top.message;
    EXPECT_NE(top.message.find("is a tube: add a seam from one of its borders to the other"), std::string::npos)
        << top.message;
    EXPECT_NE(top.message.find("mm)"), std::string::npos) << top.message;
    // Both borders are the tube's circle of radius 25.
    for (const auto& loop : cut.patches[0].boundary_loops)
        EXPECT_NEAR(loop_length(cut.patches[0], loop), 2 * kPi * 25, 0.02 * 2 * kPi * 25);
}

TEST(SeamCut, NoSeamLeavesAClosedPieceWithAMessage) {
    const SeamCut cut = cut_along_seams(sphere(), {});
    ASSERT_EQ(cut.patches.size(), 1u);
    EXPECT_FALSE(cut.topology[0].is_disk);
    EXPECT_EQ(cut.topology[0].euler, 2);
    EXPECT_NE(cut.topology[0].message.find("is closed: add a seam"), std::string::npos) << cut.topology[0].message;
}

TEST(SeamCut, CylinderWithTwoCapSeamsAndASideSeamGivesThreeDisks) {
    const double Rc = 30, H = 100;
    const Mesh cyl = make_primitive(PrimitiveShape::Cylinder, {0, 0, 0}, {2 * Rc, H, 2 * Rc});
    const SurfaceMesh& sm = cyl.surface();
    std::vector<Seam> seams;
    std::vector<VertexId> start_of(2);
    for (int side = 0; side < 2; ++side) {
        const double y = side == 0 ? H / 2 : -H / 2;
        std::vector<std::pair<double, VertexId>> rim;
        for (VertexId v : sm.vertices()) {
            const Vec3 p = cyl.position(v);
            if (std::abs(p.y - y) < 1e-9 && std::hypot(p.x, p.z) > 0.99 * Rc) rim.push_back({std::atan2(p.z, p.x), v});
        }
        std::sort(rim.begin(), rim.end());
        ASSERT_GE(rim.size(), 12u);
        Seam s;
        s.id = side == 0 ? "top" : "bottom";
        s.closed = true;
        for (auto [angle, v] : rim) {
            const Vec3 p = cyl.position(v);
            s.path.push_back(vertex_anchor(cyl, v, normalized(Vec3{p.x, 0, p.z}) + Vec3{0, y > 0 ? 1.0 : -1.0, 0}));
        }
        // The prism's first rim vertex is at angle 0, (R, ±H/2, 0).
        auto zero = std::min_element(rim.begin(), rim.end(),
                                     [](auto& a, auto& b) { return std::abs(a.first) < std::abs(b.first); });
        ASSERT_NEAR(zero->first, 0, 1e-12);
        start_of[side] = zero->second;
        seams.push_back(s);
    }
    const MeshPicker picker(cyl);
    Seam side;
    side.id = "side";
    side.path.push_back(vertex_anchor(cyl, start_of[0], {1, 1, 0}));
    for (double y : {30.0, 10.0, -10.0, -30.0}) side.path.push_back(ray_anchor(picker, {0, y, 0}, {1, 0, 0}, {1, 0, 0}));
    side.path.push_back(vertex_anchor(cyl, start_of[1], {1, -1, 0}));
    seams.push_back(side);

    const SeamCut cut = cut_along_seams(cyl, seams);
    expect_valid_cut(cyl, cut);
    ASSERT_EQ(cut.patches.size(), 3u);
    int caps = 0, sides = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        const Patch& p = cut.patches[i];
        EXPECT_TRUE(cut.topology[i].is_disk) << cut.topology[i].message;
        const double area = patch_area(p);
        if (area < 2 * kPi * Rc * Rc) {
            ++caps;
            EXPECT_NEAR(area, kPi * Rc * Rc, 0.01 * kPi * Rc * Rc);
            EXPECT_NEAR(boundary_length(p), 2 * kPi * Rc, 0.01 * 2 * kPi * Rc);
        } else {
            ++sides;
            EXPECT_NEAR(area, 2 * kPi * Rc * H, 0.01 * 2 * kPi * Rc * H);
            // Rectangle: two rims and both sides of the side seam.
            EXPECT_NEAR(boundary_length(p), 4 * kPi * Rc + 2 * H, 0.01 * (4 * kPi * Rc + 2 * H));
        }
    }
    EXPECT_EQ(caps, 2);
    EXPECT_EQ(sides, 1);
    // The side seam runs straight down the line x = R, z = 0.
    for (std::uint32_t v : cut.seam_vertices[2]) EXPECT_NEAR(cut.mesh.position(VertexId(v)).z, 0, 1e-9);
}

TEST(SeamCut, BadInputIsRefusedNamingTheSeam) {
    const MeshPicker picker(sphere());
    Seam empty;
    empty.id = "X";
    try {
        cut_along_seams(sphere(), {empty});
        FAIL() << "an empty seam was accepted";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("seam \"X\""), std::string::npos) << e.what();
    }
    Seam bad = equator(picker);
    bad.path[3].face = static_cast<std::uint32_t>(sphere().num_faces() + 5);
    try {
        cut_along_seams(sphere(), {bad});
        FAIL() << "an anchor on a missing face was accepted";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("anchor 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("face"), std::string::npos) << e.what();
    }
    Seam short_loop = equator(picker);
    short_loop.path.resize(2);
    EXPECT_THROW(cut_along_seams(sphere(), {short_loop}), InvalidInput);
    Seam nan_weights = equator(picker);
    nan_weights.path[0].barycentric = {std::nan(""), 0, 1};
    EXPECT_THROW(cut_along_seams(sphere(), {nan_weights}), InvalidInput);
}

TEST(SeamCut, AnchorsOnTwoSeparatePartsCannotBeJoined) {
    // Two spheres 200 mm apart in one mesh: no path on the surface joins them.
    TriangleSoup a = sphere().to_soup(), b = sphere().to_soup();
    const auto offset = static_cast<std::uint32_t>(a.vertices.size());
    for (const Vec3& p : b.vertices) a.vertices.push_back(p + Vec3{200, 0, 0});
    for (auto t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    const Mesh two = Mesh::from_soup(a);
    const MeshPicker picker(two);
    Seam s;
    s.id = "J";
    s.path.push_back(ray_anchor(picker, {0, 0, 2 * R}, {0, 0, -1}, {0, 0, 1}));
    s.path.push_back(ray_anchor(picker, {200, 0, 2 * R}, {0, 0, -1}, {0, 0, 1}));
    try {
        cut_along_seams(two, {s});
        FAIL() << "a seam between two parts was accepted";
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("seam \"J\" between anchors 0 and 1"), std::string::npos) << e.what();
    }
}

namespace easytoy::test {
namespace {

// A seam that passes close to the mesh's vertices splits the edges beside them into short
// pieces, and the sliver triangles beside those became the flat pieces' worst edges (thousands of
// % on the corpus). Rings at several latitudes meet the sphere's vertices at every distance from
// 0 to half an edge; each cut must give two caps that pass every stage's check: disks, no
// sliver, no flipped or degenerate flat triangle, no edge over 50 % strain, sides that match.
void expect_caps_pass_the_stage_checks(std::initializer_list<double> latitudes) {
    const MeshPicker picker(sphere());
    for (double lat : latitudes) {
        const SeamCut cut = cut_along_seams(sphere(), {ring(picker, lat, "A")});
        expect_valid_cut(sphere(), cut);
        ASSERT_EQ(cut.patches.size(), 2u) << lat;
        const StageCheck patches = check_patches(cut.patches);
        EXPECT_TRUE(patches.ok()) << "ring at latitude " << lat << ": " << patches.message();
        const std::vector<FlatPatch> flats = flatten_patches(cut.patches);
        const StageCheck flat = check_flats(cut.patches, flats);
        EXPECT_TRUE(flat.ok()) << "ring at latitude " << lat << ": " << flat.message();
        const StageCheck pairs = check_pairs(cut.patches, flats);
        EXPECT_TRUE(pairs.ok()) << "ring at latitude " << lat << ": " << pairs.message();
    }
}

}  // namespace

TEST(SeamCut, SeamPassingCloseToVerticesLeavesPiecesThatPassTheStageChecks) {
    expect_caps_pass_the_stage_checks({0.4, 1.5, 3.1, 7.7});
}

// Known open defect (issue 19): a ring at 21° cuts a cap larger than a hemisphere, whose flat
// border has to shrink; flatten_patches then leaves the two sides of the seam 380.3 and 383.2 mm,
// 0.75 % apart, over the 0.5 % rule. Disabled until the tied flattening reaches it.
TEST(SeamCut, DISABLED_CapLargerThanAHemisphereHasMatchingSides) { expect_caps_pass_the_stage_checks({21.0}); }

}  // namespace easytoy::test

namespace easytoy::test {

// The sphere with `n` caps of the kind an exact union leaves where two parts meet: a vertex
// inserted into a triangle a hair (1e-3 of the edge) from one of its edges, so the triangle on
// that edge has an angle near 180°. Every fifth cap is put in a triangle that touches the
// equator band (|y| < 4 mm), where the seam runs.
Mesh sphere_with_caps(int n) {
    TriangleSoup soup = sphere().to_soup();
    const std::size_t faces = soup.triangles.size();
    int made = 0;
    for (std::size_t f = 0; f < faces && made < n; f += 37) {
        const auto t = soup.triangles[f];
        const Vec3 a = soup.vertices[t[0]], b = soup.vertices[t[1]], c = soup.vertices[t[2]];
        const bool near_equator = std::abs((a.y + b.y + c.y) / 3) < 4;
        if (near_equator != (made % 5 == 4)) continue;
        const Vec3 mid = 0.5 * (a + b);
        const Vec3 p = mid + 1e-3 * (c - mid);
        const auto v = static_cast<std::uint32_t>(soup.vertices.size());
        soup.vertices.push_back(p);
        soup.triangles[f] = {t[0], t[1], v};  // the cap
        soup.triangles.push_back({t[1], t[2], v});
        soup.triangles.push_back({t[2], t[0], v});
        ++made;
    }
    EXPECT_EQ(made, n);
    return Mesh::from_soup(soup);
}

double max_angle_deg(const Patch& p) {
    double worst = 0;
    for (const auto& t : p.triangles)
        for (int k = 0; k < 3; ++k) {
            const Vec3 o = p.positions[t[k]], u = p.positions[t[(k + 1) % 3]] - o, w = p.positions[t[(k + 2) % 3]] - o;
            worst = std::max(worst, std::acos(std::clamp(dot(u, w) / (norm(u) * norm(w)), -1.0, 1.0)) * 180 / kPi);
        }
    return worst;
}

}  // namespace easytoy::test

// Caps (an angle near 180°: a vertex almost on the opposite edge) have a large negative cotangent
// weight, and flat they folded the teddy's outline at its armpits. The cut flips their long edge
// when no seam runs along it: the pieces have no angle over 160°, the surface keeps its area (a
// cap is 1e-3 of an edge high, so the flips move it by about that), and the caps near the seam do
// not spoil its sides.
TEST(SeamCut, CapsLeftByAUnionAreFlippedAway) {
    const Mesh capped = sphere_with_caps(20);
    double worst_before = 0;
    {
        Patch whole;
        const TriangleSoup s = capped.to_soup();
        whole.positions = s.vertices;
        whole.triangles = s.triangles;
        worst_before = max_angle_deg(whole);
    }
    EXPECT_GT(worst_before, 179.0);
    const MeshPicker picker(capped);
    const SeamCut cut = cut_along_seams(capped, {equator(picker)});
    expect_valid_cut(capped, cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    double area = 0;
    for (const Patch& p : cut.patches) {
        EXPECT_LE(max_angle_deg(p), 160.0);
        area += patch_area(p);
    }
    EXPECT_NEAR(area, mesh_area(capped), 1e-4 * mesh_area(capped));
    const std::vector<FlatPatch> flats = flatten_patches(cut.patches);
    EXPECT_TRUE(check_flats(cut.patches, flats).ok()) << check_flats(cut.patches, flats).message();
    EXPECT_TRUE(check_pairs(cut.patches, flats).ok()) << check_pairs(cut.patches, flats).message();
}

// A cone tip one triangle from a seam (a cone ear's point that a section passed beside) is put
// on the seam: flat, a tip inside a piece must open to 360° and crushes the triangles round it.
// A vertex of the sphere a fraction of an edge from the great circle z = 0 is made the tip of a
// cone; the seam is that great circle, whose walk crosses the tip's ring. Expected:
// the tip is on the seam, where it was, and the two halves flatten with no edge more than 50 %
// off (pattern_check's limit).
TEST(SeamCut, ConeTipBesideASeamIsPutOnIt) {
    TriangleSoup soup = sphere().to_soup();
    double edge = 0;
    for (const auto& t : soup.triangles) edge += norm(soup.vertices[t[1]] - soup.vertices[t[0]]);
    edge /= static_cast<double>(soup.triangles.size());
    // The vertex above 60° of latitude nearest the plane, but not on it (a crossing within 5 % of
    // an edge would move it onto the seam).
    std::uint32_t tip = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t v = 0; v < soup.vertices.size(); ++v) {
        const Vec3 p = soup.vertices[v];
        if (p.y > R * std::sin(kPi / 3) && std::abs(p.z) > 0.2 * edge && std::abs(p.z) < best) best = std::abs(p.z), tip = v;
    }
    ASSERT_LT(best, edge);
    // A cone ear: every vertex within 0.25 rad of the tip's direction pushed out along its radius
    // by 40 mm × (1 − angle / 0.25), so the tip is the apex of a cone of slant ≈ 42 mm on a base
    // of radius 12.5 mm (its triangles' angles at the tip sum to 157°, under the 180° of a tip).
    // Without putting it on the seam, one half flattens with an edge 63 % off.
    const Vec3 dir = normalized(soup.vertices[tip]);
    for (Vec3& p : soup.vertices) {
        const double angle = std::acos(std::clamp(dot(normalized(p), dir), -1.0, 1.0));
        if (angle < 0.25) p = p + 40 * (1 - angle / 0.25) * normalized(p);
    }
    const Vec3 spike = soup.vertices[tip];
    const Mesh spiked = Mesh::from_soup(soup);
    const MeshPicker picker(spiked);
    Seam circle;
    circle.id = "C";
    circle.closed = true;
    for (int k = 0; k < 12; ++k) {
        const double a = 2 * kPi * k / 12;
        const Vec3 d{std::cos(a), std::sin(a), 0};
        circle.path.push_back(ray_anchor(picker, 2 * R * d, -d, d));
    }
    const SeamCut cut = cut_along_seams(spiked, {circle});
    expect_valid_cut(spiked, cut);
    ASSERT_EQ(cut.patches.size(), 2u);
    const auto& chain = cut.seam_vertices[0];
    EXPECT_TRUE(std::any_of(chain.begin(), chain.end(), [&](std::uint32_t w) {
        return norm(cut.mesh.position(VertexId(w)) - spike) < 1e-9;
    })) << "the tip is not on the seam";
    const std::vector<FlatPatch> flats = flatten_patches(cut.patches);
    const StageCheck check = check_flats(cut.patches, flats);
    EXPECT_TRUE(check.ok()) << check.message();
    for (const FlatPatch& f : flats) EXPECT_LT(f.max_edge_strain, 0.5);
}
