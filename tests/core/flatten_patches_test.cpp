// flatten_patches: the two sides of a seam sew together edge by edge. Both sides of a seam edge
// are the same edge of the cut surface (seam_cut duplicates its vertices, Patch::source_vertex
// keeps them), so whatever ratio the flattening gives a seam along its length, the two pieces
// must come out with that edge at the same flat length: then notches placed at equal arc length
// meet, and the whole seam matches. Spot seen from the side has an outline with concave bends
// (between the legs, under the neck, at the ears), where one ratio for the whole seam used to
// push the extra length in and fold the outline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "seam_test_support.h"
#include "core/mesh/io.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/seam_project.h"

using namespace easytoy;

namespace {

struct SideLengths {
    double l3 = 0;
    std::vector<double> l2;
};

// Every seam edge of the cut, by the cut surface's edge: its 3D length and each side's flat one.
std::map<std::uint64_t, SideLengths> seam_edges(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats) {
    std::map<std::uint64_t, SideLengths> out;
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const Patch& p = patches[i];
        for (std::size_t l = 0; l < p.boundary_loops.size(); ++l) {
            const auto& loop = p.boundary_loops[l];
            for (std::size_t k = 0; k < loop.size(); ++k) {
                if (p.boundary_seam[l][k] < 0) continue;
                const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
                const std::uint32_t sa = p.source_vertex[a], sb = p.source_vertex[b];
                SideLengths& e = out[(std::uint64_t{std::min(sa, sb)} << 32) | std::max(sa, sb)];
                e.l3 = norm(p.positions[a] - p.positions[b]);
                e.l2.push_back(norm(flats[i].uv[a] - flats[i].uv[b]));
            }
        }
    }
    return out;
}

}  // namespace

TEST(FlattenPatches, SpotsTwoSidesSewTogetherEdgeByEdge) {
    // Spot at 150 mm, as the corpus imports it (the file is about a unit across).
    Mesh spot = read_mesh(std::filesystem::path(EASYTOY_TESTDATA) / "spot.obj").mesh;
    const auto [lo, hi] = spot.bounds();
    spot.transform(Affine::scaling(Vec3{1, 1, 1} * (150.0 / std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}))));
    Camera view;
    view.preset = ViewPreset::Right;
    const Seam s = test::outline_along(outline_seam(spot, {}, view), "A");
    const SeamCut cut = cut_along_seams(spot, {s});
    ASSERT_EQ(cut.patches.size(), 2u);
    const std::vector<FlatPatch> flats = flatten_patches(cut.patches);
    const auto edges = seam_edges(cut.patches, flats);
    ASSERT_GT(edges.size(), 50u);
    double side[2] = {0, 0}, worst = 0;
    for (const auto& [key, e] : edges) {
        ASSERT_EQ(e.l2.size(), 2u) << "a seam edge with " << e.l2.size() << " sides";
        side[0] += e.l2[0], side[1] += e.l2[1];
        worst = std::max(worst, std::abs(e.l2[0] - e.l2[1]) / e.l3);
    }
    // Edge by edge within 2 % of the edge (the springs' targets are equal; ARAP pulls a little),
    // and the whole seam within the 0.3 % goal of issue 19.
    EXPECT_LE(worst, 0.02);
    EXPECT_LE(std::abs(side[0] / side[1] - 1), 0.003) << side[0] << " vs " << side[1];
    // Neither outline crosses itself.
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(check_layout(cut.patches[i], flats[i].uv).boundary_crossings, 0u) << "piece " << i + 1;
}

// The patches of each pass are laid out on both cores; the result must be the one one core gives,
// to the bit (the seams' shared ratios are summed in patch order either way).
TEST(FlattenPatches, SameLayoutOnOneCoreAsOnTwo) {
    Mesh spot = read_mesh(std::filesystem::path(EASYTOY_TESTDATA) / "spot.obj").mesh;
    const auto [lo, hi] = spot.bounds();
    spot.transform(Affine::scaling(Vec3{1, 1, 1} * (150.0 / std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}))));
    Camera front, right;
    right.preset = ViewPreset::Right;
    const SeamCut cut = cut_along_seams(spot, {test::outline_along(outline_seam(spot, {}, right), "A"),
                                               test::outline_along(outline_seam(spot, {}, front), "B")});
    ASSERT_GE(cut.patches.size(), 3u);
    FlattenOptions two;
    two.threads = 2;
    const std::vector<FlatPatch> a = flatten_patches(cut.patches, two);
    // flatten_patches remembers its last two results: two other calls push this one out.
    (void)flatten_patches({cut.patches[0]});
    (void)flatten_patches({cut.patches[1]});
    FlattenOptions one;
    one.threads = 1;
    const std::vector<FlatPatch> b = flatten_patches(cut.patches, one);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].uv.size(), b[i].uv.size());
        for (std::size_t v = 0; v < a[i].uv.size(); ++v) {
            ASSERT_EQ(a[i].uv[v].x, b[i].uv[v].x) << "piece " << i << " vertex " << v;
            ASSERT_EQ(a[i].uv[v].y, b[i].uv[v].y) << "piece " << i << " vertex " << v;
        }
    }
}
