// tests/core/untangle_seams_test.cpp — pattern/untangle_seams: proposals taken out again where
// they leave a piece that cannot be cut out.
#include <gtest/gtest.h>

#include <cmath>

#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/untangle_seams.h"
#include "core/util/errors.h"
#include "seam_test_support.h"

namespace easytoy {
namespace {

using test::kPi;

// An open seam spiralling from the equator (longitude 0) up to latitude `top_deg`, `turns` times
// round the sphere: anchors every 10° of longitude.
Seam spiral(const MeshPicker& picker, double turns, double top_deg, const std::string& id) {
    Seam s;
    s.id = id;
    const int n = static_cast<int>(std::lround(36 * turns));
    for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        s.path.push_back(test::sphere_anchor(picker, top_deg * t, 360.0 * turns * t + 3.1));
    }
    return s;
}

struct Laid {
    SeamCut cut;
    std::vector<FlatPatch> flats;
};
Laid laid(const Mesh& mesh, std::vector<Seam> seams) {
    Laid l;
    l.cut = cut_along_seams(mesh, seams);
    l.flats = flatten_patches(l.cut.patches);
    return l;
}

// A short open seam from the equator down to latitude -40° at longitude `lon_deg`: a dart into the
// southern hemisphere (positive curvature: laid flat its sides open, they do not overlap).
Seam south_dart(const MeshPicker& picker, double lon_deg, const std::string& id) {
    Seam s;
    s.id = id;
    for (double lat : {0.0, -10.0, -20.0, -30.0, -40.0}) s.path.push_back(test::sphere_anchor(picker, lat, lon_deg));
    return s;
}

// A seam spiralling 2.5 turns round the northern hemisphere slits it into a strip that, laid flat,
// curls over itself (an apple peel); the hemisphere alone lies flat as a disk.
TEST(UntangleSeams, TakesOutTheSeamThatMakesAPieceOverlapItself) {
    const Mesh& sphere = test::sphere();
    const MeshPicker picker(sphere);
    const std::vector<Seam> existing = {test::equator(picker)};
    const std::vector<Seam> proposals = {south_dart(picker, 200, "A"), spiral(picker, 2.5, 80, "B")};
    std::vector<Seam> all = existing;
    all.insert(all.end(), proposals.begin(), proposals.end());
    Laid l = laid(sphere, all);
    ASSERT_EQ(l.cut.patches.size(), 2u);
    ASSERT_EQ(crossing_pieces(l.cut.patches, l.flats), 1) << "the spiral no longer curls: this test needs another";
    const UntangleResult u = untangle_seams(sphere, existing, proposals, std::move(l.cut), std::move(l.flats),
                                            std::nullopt, {});
    EXPECT_EQ(u.crossing_before, 1);
    EXPECT_EQ(u.crossing_after, 0);
    ASSERT_EQ(u.removed, (std::vector<std::size_t>{1}));  // the spiral; the dart is on the other piece
    EXPECT_EQ(u.darts_left, 1);                              // the southern dart, inside its piece
    ASSERT_EQ(u.proposals.size(), 1u);
    EXPECT_EQ(u.proposals[0].id, "A");
    // What is returned is the cut and layout of what is kept: two hemispheres, neither crossing.
    ASSERT_EQ(u.cut.patches.size(), 2u);
    EXPECT_EQ(crossing_pieces(u.cut.patches, u.flats), 0);
    const double hemisphere = 2 * kPi * test::R * test::R;
    for (const Patch& p : u.cut.patches) EXPECT_NEAR(patch_area(p), hemisphere, 0.01 * hemisphere);
}

// Two spheres of radius R side by side (centres x = ∓60 mm): an object symmetric about x = 0.
Mesh two_spheres() {
    TriangleSoup soup;
    for (double x : {-60.0, 60.0}) {
        const TriangleSoup one = make_primitive(PrimitiveShape::Sphere, {x, 0, 0}, {2 * test::R, 2 * test::R, 2 * test::R}).to_soup();
        const auto base = static_cast<std::uint32_t>(soup.vertices.size());
        soup.vertices.insert(soup.vertices.end(), one.vertices.begin(), one.vertices.end());
        for (auto t : one.triangles) soup.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    return Mesh::from_soup(soup);
}

// Seam `s` of the sphere at the origin moved onto the sphere centred at `centre`, mirrored in x
// when `mirror`.
Seam moved(const MeshPicker& picker, Seam s, Vec3 centre, bool mirror) {
    for (SurfaceAnchor& a : s.path) {
        Vec3 d = normalized(a.point);
        if (mirror) d.x = -d.x;
        a = test::ray_anchor(picker, centre + (test::R + 5) * d, -1.0 * d, d);  // from outside it, not inside the other
    }
    return s;
}

// A proposal goes with its mirror image: the spiral on the left sphere and its image about x = 0
// on the right one are taken out in one trial.
TEST(UntangleSeams, AProposalGoesWithItsMirrorImage) {
    const Mesh mesh = two_spheres();
    const MeshPicker picker(mesh);
    const MeshPicker unit(test::sphere());
    const Vec3 left{-60, 0, 0}, right{60, 0, 0};
    const std::vector<Seam> existing = {moved(picker, test::equator(unit), left, false),
                                        moved(picker, test::equator(unit), right, true)};
    const Seam curl = spiral(unit, 2.5, 80, "A");
    Seam image = moved(picker, curl, right, true);
    image.id = "C";
    const std::vector<Seam> proposals = {moved(picker, curl, left, false), moved(picker, south_dart(unit, 200, "B"), left, false),
                                         image};
    std::vector<Seam> all = existing;
    all.insert(all.end(), proposals.begin(), proposals.end());
    const Laid l = laid(mesh, all);
    ASSERT_EQ(l.cut.patches.size(), 4u);
    ASSERT_EQ(crossing_pieces(l.cut.patches, l.flats), 2);
    const SymmetryPlane mid{.axis = 0, .offset = 0, .fraction = 1};
    // One trial: with the plane both spirals go; without it only the first piece's.
    const UntangleResult paired = untangle_seams(mesh, existing, proposals, l.cut, l.flats, mid, {}, 1);
    EXPECT_EQ(paired.removed, (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(paired.crossing_after, 0);
    const UntangleResult alone = untangle_seams(mesh, existing, proposals, l.cut, l.flats, std::nullopt, {}, 1);
    EXPECT_EQ(alone.removed.size(), 1u);
    EXPECT_EQ(alone.crossing_after, 1);
    // Given more trials, it takes out the other too; the dart stays.
    const UntangleResult more = untangle_seams(mesh, existing, proposals, l.cut, l.flats, std::nullopt, {});
    EXPECT_EQ(more.removed, (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(more.crossing_after, 0);
}

// Nothing crosses: nothing is tried, everything comes back as it was given.
TEST(UntangleSeams, LeavesPiecesThatCanBeCutOutAlone) {
    const Mesh& sphere = test::sphere();
    const MeshPicker picker(sphere);
    const std::vector<Seam> existing = {test::equator(picker)};
    const std::vector<Seam> proposals = {south_dart(picker, 30, "A"), south_dart(picker, 210, "B")};
    std::vector<Seam> all = existing;
    all.insert(all.end(), proposals.begin(), proposals.end());
    Laid l = laid(sphere, all);
    ASSERT_EQ(crossing_pieces(l.cut.patches, l.flats), 0);
    const std::vector<FlatPatch> flats = l.flats;
    const UntangleResult u = untangle_seams(sphere, existing, proposals, std::move(l.cut), std::move(l.flats),
                                            std::nullopt, {});
    EXPECT_TRUE(u.removed.empty());
    ASSERT_EQ(u.proposals.size(), 2u);
    EXPECT_TRUE(u.proposals[0].path == proposals[0].path && u.proposals[1].path == proposals[1].path);
    ASSERT_EQ(u.flats.size(), flats.size());
    for (std::size_t i = 0; i < flats.size(); ++i) EXPECT_TRUE(u.flats[i].uv == flats[i].uv);
}

// A short dart from the equator into the northern hemisphere at longitude `lon_deg`, up to
// latitude 10° (below the spiral's first turn there).
Seam north_dart(const MeshPicker& picker, double lon_deg, const std::string& id) {
    Seam s;
    s.id = id;
    for (double lat : {0.0, 5.0, 10.0}) s.path.push_back(test::sphere_anchor(picker, lat, lon_deg));
    return s;
}

// The user's seams are never taken out, even when they make the piece that crosses: taking out
// the search's dart on that piece is tried, and does not part it.
TEST(UntangleSeams, NeverTakesOutTheUsersSeams) {
    const Mesh& sphere = test::sphere();
    const MeshPicker picker(sphere);
    const std::vector<Seam> existing = {test::equator(picker), spiral(picker, 2.5, 80, "S")};
    const std::vector<Seam> proposals = {south_dart(picker, 200, "A"), north_dart(picker, 200, "B")};
    std::vector<Seam> all = existing;
    all.insert(all.end(), proposals.begin(), proposals.end());
    Laid l = laid(sphere, all);
    ASSERT_EQ(l.cut.patches.size(), 2u);
    ASSERT_EQ(crossing_pieces(l.cut.patches, l.flats), 1);
    int calls = 0;
    FlattenOptions counted;
    counted.progress = [&calls](double) { return ++calls > 0; };
    const UntangleResult u = untangle_seams(sphere, existing, proposals, std::move(l.cut), std::move(l.flats),
                                            std::nullopt, counted);
    EXPECT_GT(calls, 0);             // a trial was flattened
    EXPECT_TRUE(u.removed.empty());  // and refused: the user's spiral still curls
    EXPECT_EQ(u.crossing_after, 1);
    EXPECT_EQ(u.proposals.size(), 2u);
}

// Cancelling (the progress callback returns false) stops it with OperationCancelled.
TEST(UntangleSeams, CancelThrowsOperationCancelled) {
    const Mesh& sphere = test::sphere();
    const MeshPicker picker(sphere);
    const std::vector<Seam> existing = {test::equator(picker)};
    const std::vector<Seam> proposals = {spiral(picker, 2.5, 80, "A")};
    std::vector<Seam> all = existing;
    all.insert(all.end(), proposals.begin(), proposals.end());
    Laid l = laid(sphere, all);
    ASSERT_EQ(crossing_pieces(l.cut.patches, l.flats), 1);
    FlattenOptions stop;
    stop.progress = [](double) { return false; };
    EXPECT_THROW(untangle_seams(sphere, existing, proposals, std::move(l.cut), std::move(l.flats), std::nullopt, stop),
                 OperationCancelled);
}

}  // namespace
}  // namespace easytoy
