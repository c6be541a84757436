// Tests of cut_along_seams' phases (pattern/seam_cut_phases.h), each run on its own on the
// sphere of seam_test_support.h (radius R = 50 mm). Expected values come from the sphere: a
// great circle halves its area (2πR² each side) and has length 2πR; the cap above latitude φ has
// area 2πR²(1 − sin φ).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/pattern/seam_cut_phases.h"
#include "core/util/errors.h"
#include "seam_test_support.h"

namespace easytoy::test {
namespace {

using namespace seam_cut_detail;

TEST(SeamCutPhases, InputFacesAreNumberedInOrderAndBadSeamsRefused) {
    const MeshPicker picker(sphere());
    const InputFaces faces = checked_input(sphere(), {equator(picker)});
    ASSERT_EQ(faces.id.size(), sphere().num_faces());
    for (std::uint32_t i = 0; i < faces.id.size(); ++i) EXPECT_EQ(faces.index[faces.id[i]], i);
    Seam two = equator(picker);
    two.path.resize(2);  // a closed seam of two anchors encloses nothing
    EXPECT_THROW(checked_input(sphere(), {equator(picker), two}), InvalidInput);
}

TEST(SeamCutPhases, AnAnchorOnAVertexTakesItAndOneInsideAFaceAddsOne) {
    const InputFaces faces = checked_input(sphere(), {});
    CutMesh cut(sphere());
    const std::size_t n0 = cut.num_vertices();
    EXPECT_EQ(n0, sphere().num_vertices());
    Seam s;
    s.id = "S";
    s.path.resize(2);
    s.path[0].face = 0;
    s.path[0].barycentric = {1, 0, 0};  // exactly a corner of face 0
    s.path[1].face = 7;
    s.path[1].barycentric = {1.0 / 3, 1.0 / 3, 1.0 / 3};  // its centroid: far from every corner and edge
    const auto anchors = anchor_vertices(cut, {s}, faces);
    ASSERT_EQ(anchors.size(), 1u);
    ASSERT_EQ(anchors[0].size(), 2u);
    EXPECT_LT(anchors[0][0], n0);   // an existing vertex
    EXPECT_EQ(anchors[0][1], n0);   // the one new vertex
    EXPECT_EQ(cut.num_vertices(), n0 + 1);
    // The centroid of face 7, from the input's own corners.
    const auto corners = sphere().corners(FaceId(7));
    const Vec3 c = (1.0 / 3) * (sphere().position(corners[0]) + sphere().position(corners[1]) + sphere().position(corners[2]));
    EXPECT_NEAR(norm(cut.position(n0) - c), 0, 1e-12 * R);
}

TEST(SeamCutPhases, TracedEquatorLiesInItsPlaneAndIsLabelledAllRound) {
    const MeshPicker picker(sphere());
    const std::vector<Seam> seams{equator(picker)};
    const InputFaces faces = checked_input(sphere(), seams);
    CutMesh cut(sphere());
    const auto anchors = anchor_vertices(cut, seams, faces);
    auto chains = trace_seams(cut, seams, anchors);
    auto expect_on_equator = [&](const std::vector<std::uint32_t>& chain) {
        ASSERT_GE(chain.size(), 40u);
        EXPECT_NE(chain.front(), chain.back());  // closed: the first vertex is not repeated
        double length = 0;
        for (std::size_t k = 0; k < chain.size(); ++k) {
            const std::uint32_t a = chain[k], b = chain[(k + 1) % chain.size()];
            EXPECT_NEAR(cut.position(a).y, 0, 1e-9);
            EXPECT_EQ(cut.edge_label(a, b), 0) << "edge " << k;
            length += norm(cut.position(b) - cut.position(a));
        }
        // An inscribed polygon of the great circle: a little under 2πR.
        EXPECT_LT(length, 2 * kPi * R);
        EXPECT_GT(length, 0.99 * 2 * kPi * R);
    };
    ASSERT_EQ(chains.size(), 1u);
    expect_on_equator(chains[0]);
    // Tidying welds and moves vertices only along the seam: it stays on the equator.
    tidy_seams(cut, seams, chains);
    expect_on_equator(chains[0]);
}

TEST(SeamCutPhases, AssembleSplitsTheSphereAtTheEquatorIntoTwoHalfDisks) {
    const MeshPicker picker(sphere());
    const std::vector<Seam> seams{equator(picker)};
    const InputFaces faces = checked_input(sphere(), seams);
    CutMesh cut(sphere());
    auto chains = trace_seams(cut, seams, anchor_vertices(cut, seams, faces));
    tidy_seams(cut, seams, chains);
    const SeamCut result = assemble(cut, chains, faces.id);
    ASSERT_EQ(result.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(result.topology[i].is_disk) << result.topology[i].message;
        EXPECT_NEAR(patch_area(result.patches[i]), 2 * kPi * R * R, 0.01 * 2 * kPi * R * R);
        ASSERT_EQ(result.patches[i].boundary_loops.size(), 1u);
        EXPECT_EQ(result.patches[i].boundary_loops[0].size(), chains[0].size());
    }
}

TEST(SeamCutPhases, MergeSliversJoinsASmallCapToItsNeighbour) {
    // The equator, a ring at 80° and a seam down a meridian from the ring to the equator (so the
    // band between them is a disk): three disks. The cap above 80° has 2πR²(1 − sin 80°) ≈ 239
    // mm², under 1 % of the sphere (314 mm²): a sliver. Uncutting the ring joins it to the band,
    // and the northern hemisphere with a slit down the meridian is still a disk.
    const MeshPicker picker(sphere());
    Seam down;
    down.id = std::string("M");
    for (double lat : {80.0, 60.0, 30.0, 0.0}) down.path.push_back(sphere_anchor(picker, lat, 7.3));
    const std::vector<Seam> seams{equator(picker), ring(picker, 80, "C"), down};
    const InputFaces faces = checked_input(sphere(), seams);
    CutMesh cut(sphere());
    auto chains = trace_seams(cut, seams, anchor_vertices(cut, seams, faces));
    tidy_seams(cut, seams, chains);
    SeamCut result = assemble(cut, chains, faces.id);
    ASSERT_EQ(result.patches.size(), 3u);
    const double cap = 2 * kPi * R * R * (1 - std::sin(80 * kPi / 180));
    double smallest = 1e300;
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_TRUE(result.topology[i].is_disk) << result.topology[i].message;
        smallest = std::min(smallest, patch_area(result.patches[i]));
    }
    EXPECT_NEAR(smallest, cap, 0.03 * cap);
    merge_slivers(cut, result, faces.id);
    EXPECT_EQ(result.slivers_merged, 1);
    ASSERT_EQ(result.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(result.topology[i].is_disk) << result.topology[i].message;
        EXPECT_NEAR(patch_area(result.patches[i]), 2 * kPi * R * R, 0.01 * 2 * kPi * R * R);
    }
    // The ring's edges are no longer cut: only the equator and the meridian border the pieces.
    for (const Patch& p : result.patches)
        for (const auto& loop : p.boundary_seam)
            for (int s : loop) EXPECT_NE(s, 1);
}

TEST(SeamCutPhases, EverySliverIsMergedUnlessTheSearchsLimitSaysStop) {
    // The equator (12 anchors, 30° apart) and twelve lenses on it: each an open seam from one
    // equator anchor to the next, bulging 3 mm north, so it cuts off a lens of about
    // (2/3)·26 mm·3 mm ≈ 52 mm², a sliver, and leaves every piece a disk. The patterns join
    // every lens back; the search's trial cuts stop after kSearchSliverMerges (eight), leaving
    // four.
    const MeshPicker picker(sphere());
    std::vector<Seam> seams{equator(picker)};
    const double bulge_deg = 3.0 / R * 180 / kPi;
    for (int k = 0; k < 12; ++k) {
        Seam lens;
        lens.id = seam_label(static_cast<std::size_t>(k) + 1);
        lens.path.push_back(seams[0].path[static_cast<std::size_t>(k)]);
        for (double f : {0.25, 0.5, 0.75}) lens.path.push_back(sphere_anchor(picker, bulge_deg * std::sin(kPi * f), 30.0 * (k + f)));
        lens.path.push_back(seams[0].path[static_cast<std::size_t>((k + 1) % 12)]);
        seams.push_back(std::move(lens));
    }
    auto small = [](const SeamCut& c) {
        int n = 0;
        for (const Patch& p : c.patches) n += patch_area(p) < 100;
        return n;
    };
    const SeamCut all = cut_along_seams(sphere(), seams);
    EXPECT_EQ(all.slivers_merged, 12);
    EXPECT_EQ(small(all), 0);
    double total = 0;
    for (std::size_t i = 0; i < all.patches.size(); ++i) {
        EXPECT_TRUE(all.topology[i].is_disk) << all.topology[i].message;
        total += patch_area(all.patches[i]);
    }
    EXPECT_NEAR(total, 4 * kPi * R * R, 0.01 * 4 * kPi * R * R);
    const SeamCut search = cut_along_seams(sphere(), seams, kSearchSliverMerges);
    EXPECT_EQ(search.slivers_merged, 8);
    EXPECT_EQ(small(search), 4);
}

}  // namespace
}  // namespace easytoy::test
