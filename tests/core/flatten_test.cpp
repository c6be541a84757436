// tests/core/flatten_test.cpp — pattern/flatten, pattern/strain, pattern/suggest_cut (issue 9).
// Expected values come from the geometry (a developable cylinder unrolls to 2πR x H, a plane is
// its own flattening, the two sides of a seam are one curve in 3D), not from the program.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <optional>

#include "core/pattern/flatten.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/pattern_check.h"
#include "core/pattern/strain.h"
#include "core/pattern/suggest_cut.h"
#include "core/util/parallel.h"
#include "pattern_test_support.h"

using namespace easytoy;

namespace {

constexpr double pi = std::numbers::pi;

double angle_at(Vec2 corner, Vec2 a, Vec2 b) {
    const Vec2 u = a - corner, v = b - corner;
    return std::atan2(std::abs(cross(u, v)), dot(u, v));
}

void expect_clean(const Patch& p, const FlatPatch& f) {
    const LayoutCheck c = check_layout(p, f.uv);
    EXPECT_EQ(c.flipped_triangles, 0u);
    EXPECT_EQ(c.boundary_crossings, 0u);
    EXPECT_FALSE(f.boundary_overlaps);
    EXPECT_FALSE(test::boundary_self_intersects(p, f.uv));
    for (const auto& t : p.triangles) ASSERT_GT(test::flat_area(f.uv, t), 0.0);
}

}  // namespace

// Issue 9 targets on a sphere of radius 100 mm cut into 6 gores along meridians, 22,912 faces a
// gore: mean edge strain <= 1.3 %, the two sides of every seam within 0.3 % of each other.
TEST(Flatten, SixSphereGoresMeetTheTargets) {
    std::vector<Patch> gores;
    for (int k = 0; k < 6; ++k) gores.push_back(test::sixth_gore(k));
    ASSERT_EQ(gores[0].triangles.size(), 22912u);
    const std::vector<FlatPatch> flat = flatten_patches(gores);
    ASSERT_EQ(flat.size(), 6u);
    for (int k = 0; k < 6; ++k) {
        SCOPED_TRACE(k);
        expect_clean(gores[k], flat[k]);
        EXPECT_LE(flat[k].mean_edge_strain, 0.013);
        EXPECT_NEAR(test::mean_edge_strain(gores[k], flat[k].uv), flat[k].mean_edge_strain, 1e-12);
    }
    // Seam k is the east side of gore k−1 and the west side of gore k; both are the same
    // meridian of length πR in 3D.
    for (int s = 0; s < 6; ++s) {
        const auto [w3, w2] = test::seam_lengths(gores[s], flat[s].uv, s);
        const auto [e3, e2] = test::seam_lengths(gores[(s + 5) % 6], flat[(s + 5) % 6].uv, s);
        EXPECT_NEAR(w3, e3, 1e-9);
        EXPECT_NEAR(w3, pi * 100, 0.01 * pi * 100);  // the polygon is a little shorter than πR
        EXPECT_LE(std::abs(w2 / e2 - 1), 0.003) << "seam " << s;
    }
}

// Unequal gores (40° and 80° wide) stretch their sides differently when flattened alone; the
// common seam ratio brings both sides of each seam together.
TEST(Flatten, UnequalGoresGetEqualSeamSides) {
    std::vector<Patch> gores;
    double lon = 0;
    for (int k = 0; k < 4; ++k) {
        const double width = (k % 2 ? 120.0 : 60.0) * pi / 180;
        gores.push_back(test::sphere_gore(100, lon, width, 90, k % 2 ? 64 : 32, k, (k + 1) % 4));
        gores.back().index = k;
        lon += width;
    }
    FlattenOptions plain;
    plain.keep_seam_lengths = false;
    const FlatPatch narrow = flatten(gores[0], plain), wide = flatten(gores[1], plain);
    const double r_narrow = test::seam_lengths(gores[0], narrow.uv, 1).second / test::seam_lengths(gores[0], narrow.uv, 1).first;
    const double r_wide = test::seam_lengths(gores[1], wide.uv, 1).second / test::seam_lengths(gores[1], wide.uv, 1).first;
    EXPECT_GT(r_wide - r_narrow, 0.01);  // alone, they would not sew together

    const std::vector<FlatPatch> flat = flatten_patches(gores);
    for (int s = 0; s < 4; ++s) {
        const auto [w3, w2] = test::seam_lengths(gores[s], flat[s].uv, s);
        const auto [e3, e2] = test::seam_lengths(gores[(s + 3) % 4], flat[(s + 3) % 4].uv, s);
        EXPECT_NEAR(w3, e3, 1e-9);
        EXPECT_LE(std::abs(w2 / e2 - 1), 0.003) << "seam " << s;
    }
    for (int k = 0; k < 4; ++k) {
        expect_clean(gores[k], flat[k]);
        std::printf("unequal gore %d: alone mean strain %.3f%%, tied %.3f%%\n", k,
                    100 * (k % 2 ? wide : narrow).mean_edge_strain, 100 * flat[k].mean_edge_strain);
    }
    std::printf("seam ratio alone: narrow %+.3f%%, wide %+.3f%%\n", 100 * (r_narrow - 1), 100 * (r_wide - 1));
}

// With the springs at full weight and ratio 1, every side keeps its 3D length (at the price of a
// higher interior strain: a sphere cannot have both, see flatten_patches).
TEST(Flatten, GoreSidesKeepTheir3DLengthOnRequest) {
    const Patch g = test::sphere_gore(100, 0, pi / 3, 90, 32);
    const FlatPatch f = flatten(g);
    expect_clean(g, f);
    for (int s = 0; s < 2; ++s) {
        const auto [l3, l2] = test::seam_lengths(g, f.uv, s);
        EXPECT_LE(std::abs(l2 / l3 - 1), 0.003) << "side " << s;
    }
}

// A cylinder side cut along one generator unrolls to a rectangle 2πR x H, corners square.
TEST(Flatten, CylinderSideUnrollsToARectangle) {
    const double r = 30, h = 80;
    const int segs = 96, rows = 40;
    const Patch c = test::cylinder_side(r, h, segs, rows);
    const FlatPatch f = flatten(c);
    expect_clean(c, f);
    EXPECT_LE(f.max_edge_strain, 0.001);
    auto at = [&](int i, int j) { return f.uv[static_cast<std::size_t>(i * (segs + 1) + j)]; };
    const double perimeter = segs * 2 * r * std::sin(pi / segs);  // of the 96-gon
    EXPECT_NEAR(perimeter, 2 * pi * r, 2 * pi * r * 2e-4);
    EXPECT_NEAR(norm(at(0, segs) - at(0, 0)), perimeter, perimeter * 1e-3);
    EXPECT_NEAR(norm(at(rows, 0) - at(0, 0)), h, h * 1e-3);
    const double right = pi / 2, tol = 0.1 * pi / 180;
    EXPECT_NEAR(angle_at(at(0, 0), at(0, 1), at(1, 0)), right, tol);
    EXPECT_NEAR(angle_at(at(0, segs), at(0, segs - 1), at(1, segs)), right, tol);
    EXPECT_NEAR(angle_at(at(rows, 0), at(rows, 1), at(rows - 1, 0)), right, tol);
    EXPECT_NEAR(angle_at(at(rows, segs), at(rows, segs - 1), at(rows - 1, segs)), right, tol);
    // The unrolled rows stay straight: the far corners are a rectangle's.
    EXPECT_NEAR(norm(at(rows, segs) - at(0, 0)), std::hypot(perimeter, h), 1e-3 * h);
}

TEST(Flatten, UnfoldingStartReachesTheSameGore) {
    const Patch g = test::sphere_gore(100, 0, pi / 3, 90, 32);
    FlattenOptions a, b;
    a.keep_seam_lengths = b.keep_seam_lengths = false;
    b.start = FlattenStart::Unfold;
    a.tolerance = b.tolerance = 1e-7;
    const FlatPatch fa = flatten(g, a), fb = flatten(g, b);
    expect_clean(g, fb);
    EXPECT_NEAR(fa.mean_edge_strain, fb.mean_edge_strain, 0.02 * fa.mean_edge_strain);
}

TEST(Flatten, RepairsAFoldedLayout) {
    const Patch p = test::planar_sheet(60, 60, 12);
    FlattenOptions o;
    o.max_iterations = 0;  // only the repair acts on the given layout
    // The exact layout (the sheet's own coordinates), with one interior vertex pushed across
    // its neighbours so that its triangles fold over.
    o.initial_uv.resize(p.positions.size());
    for (int i = 0; i <= 12; ++i)
        for (int j = 0; j <= 12; ++j) o.initial_uv[i * 13 + j] = {5.0 * j, 5.0 * i};
    o.initial_uv[6 * 13 + 6] = {5.0 * 6 + 12, 5.0 * 6 + 1};
    ASSERT_GT(check_layout(p, o.initial_uv).flipped_triangles, 0u);
    const FlatPatch f = flatten(p, o);
    EXPECT_GT(f.flips_repaired, 0);
    expect_clean(p, f);
}

// A layout with a triangle squashed onto one of its edges (not turned over, so the fold repair
// does not see it: the teddy's body had three such, by its seams) comes out with every triangle
// open again: pattern_check finds no degenerate flat triangle, and nothing folded.
TEST(Flatten, OpensATriangleSquashedOntoItsEdge) {
    const Patch p = test::planar_sheet(60, 60, 12);
    FlattenOptions o;
    o.max_iterations = 0;  // only the final clean-up acts on the given layout
    o.initial_uv.resize(p.positions.size());
    for (int i = 0; i <= 12; ++i)
        for (int j = 0; j <= 12; ++j) o.initial_uv[i * 13 + j] = {5.0 * j, 5.0 * i};
    // An interior vertex moved to a hair's breadth from the middle of the edge opposite it in one
    // of its triangles, on the side that keeps that triangle counter-clockwise.
    const std::uint32_t v = 6 * 13 + 6;
    const auto tri = std::find_if(p.triangles.begin(), p.triangles.end(), [&](const auto& t) { return t[0] == v; });
    ASSERT_NE(tri, p.triangles.end());
    const Vec2 a = o.initial_uv[(*tri)[1]], b = o.initial_uv[(*tri)[2]];
    const Vec2 e = (1.0 / norm(b - a)) * (b - a);
    o.initial_uv[v] = 0.5 * (a + b) + 1e-7 * Vec2{-e.y, e.x};
    ASSERT_EQ(check_layout(p, o.initial_uv).flipped_triangles, 0u);
    FlatPatch before;
    before.uv = o.initial_uv;
    const StageCheck squashed = check_flats({p}, {before});
    ASSERT_FALSE(squashed.ok());
    EXPECT_NE(squashed.message().find("1 degenerate flat triangle"), std::string::npos) << squashed.message();

    const FlatPatch f = flatten(p, o);
    expect_clean(p, f);
    // (Its edges to the other side stay stretched: that is the given layout's, not a sliver's.)
    const std::string after = check_flats({p}, {f}).message();
    EXPECT_EQ(after.find("degenerate"), std::string::npos) << after;
    EXPECT_EQ(after.find("flipped"), std::string::npos) << after;
    // Only that corner moved, and only off the edge it lay on: a local fix.
    for (std::uint32_t w = 0; w < p.positions.size(); ++w) {
        if (w == v) continue;
        EXPECT_EQ(f.uv[w], o.initial_uv[w]) << w;
    }
    EXPECT_NEAR(dot(f.uv[v] - o.initial_uv[v], e), 0.0, 1e-9);
}

TEST(Flatten, PlanarPatchIsIsometric) {
    const Patch p = test::planar_sheet(120, 70, 24);
    const FlatPatch f = flatten(p);
    expect_clean(p, f);
    EXPECT_LT(f.max_edge_strain, 1e-9);
    EXPECT_LT(f.mean_edge_strain, 1e-9);
}

TEST(Flatten, HemisphereHasNoFlipsNoOverlap) {
    const Patch cap = test::spherical_cap(50, pi / 2, 30, 96);
    FlattenOptions plain;
    plain.keep_seam_lengths = false;
    FlattenOptions unfold;
    unfold.start = FlattenStart::Unfold;
    for (const FlattenOptions& o : {plain, FlattenOptions{}, unfold}) {
        SCOPED_TRACE(o.keep_seam_lengths);
        const FlatPatch f = flatten(cap, o);
        expect_clean(cap, f);
        EXPECT_EQ(f.face_strain.size(), cap.triangles.size());
        // A flat piece of a hemisphere cannot be isometric; its strain is a few % (much more if
        // its rim must also keep its 3D length 2πR: that is what darts are for).
        EXPECT_GT(f.mean_edge_strain, 0.005);
        EXPECT_LT(f.mean_edge_strain, o.keep_seam_lengths ? 0.5 : 0.2);
        if (o.keep_seam_lengths) {
            double rim = 0;
            const auto& loop = cap.boundary_loops[0];
            for (std::size_t k = 0; k < loop.size(); ++k) rim += norm(f.uv[loop[k]] - f.uv[loop[(k + 1) % loop.size()]]);
            const double polygon = 96 * 2 * 50 * std::sin(pi / 96);
            EXPECT_NEAR(rim, polygon, 0.01 * polygon);
        }
    }
}

TEST(Flatten, RefusesAnAnnulusNamingWhereTheSeamGoes) {
    const Patch a = test::annulus(20, 40, 4, 48);
    ASSERT_EQ(a.boundary_loops.size(), 2u);
    try {
        flatten(a);
        FAIL() << "an annulus was flattened";
    } catch (const TopologyError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("2 boundary loops"), std::string::npos) << m;
        EXPECT_NE(m.find("seam joining them"), std::string::npos) << m;
        // The joining seam is suggested between the loops: from radius 20 to radius 40 (or back).
        EXPECT_NE(m.find("mm to ("), std::string::npos) << m;
    }
}

TEST(Flatten, RefusesAClosedSphere) {
    const Patch s = test::closed_sphere(50, 12, 24);
    ASSERT_TRUE(s.boundary_loops.empty());
    try {
        flatten(s);
        FAIL() << "a closed sphere was flattened";
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("closed (no boundary): it needs a seam"), std::string::npos) << e.what();
    }
}

TEST(Flatten, RefusesBadIndices) {
    Patch p = test::planar_sheet(10, 10, 2);
    p.triangles[0][1] = 999;
    EXPECT_THROW(flatten(p), InvalidInput);
}

TEST(Flatten, CancelLeavesNoResult) {
    const Patch g = test::sphere_gore(100, 0, pi / 3, 60, 24);
    int calls = 0;
    double last = -1;
    bool monotone = true;
    const Progress cancel = [&](double f) {
        ++calls;
        monotone = monotone && f >= last && f <= 1.0;
        last = f;
        return f < 0.3;
    };
    std::optional<FlatPatch> result;
    FlattenOptions cancelling;
    cancelling.progress = cancel;
    EXPECT_THROW(result = flatten(g, cancelling), OperationCancelled);
    EXPECT_FALSE(result.has_value());
    EXPECT_GT(calls, 1);
    EXPECT_TRUE(monotone);
    // flatten_patches too, from inside its second patch.
    std::vector<Patch> two{g, g};
    int seen = 0;
    const Progress later = [&](double f) { return ++seen < 5 || f < 0.4; };
    std::vector<FlatPatch> all;
    FlattenOptions stopping;
    stopping.progress = later;
    EXPECT_THROW(all = flatten_patches(two, stopping), OperationCancelled);
    EXPECT_TRUE(all.empty());
}

TEST(Strain, HeatMapAndEnergy) {
    const Patch p = test::planar_sheet(10, 10, 2);
    FlatPatch f = flatten(p);
    // Stretch the layout by 2 % along x: the x edges strain 2 %, the y edges none.
    for (Vec2& q : f.uv) q.x *= 1.02;
    measure_strain(p, f);
    EXPECT_GT(f.max_edge_strain, 0.0);
    EXPECT_LE(f.max_edge_strain, 0.02 + 1e-9);
    const std::vector<float> heat = strain_heat(f, 0.03);
    EXPECT_EQ(heat.size(), 3 * p.triangles.size());
    const auto cold = strain_color(0), hot = strain_color(0.03), over = strain_color(1);
    EXPECT_EQ(cold, (std::array<float, 3>{0, 0, 1}));
    EXPECT_EQ(hot, (std::array<float, 3>{1, 0, 0}));
    EXPECT_EQ(over, hot);
    const std::vector<double> e = vertex_strain_energy(p, f);
    EXPECT_EQ(e.size(), p.positions.size());
    for (double x : e) EXPECT_GE(x, 0.0);
    f.uv.pop_back();
    EXPECT_THROW(measure_strain(p, f), InvalidInput);
}

// A grid of n × n unit squares (two triangles each) laid flat stretched 2 % along x: each
// triangle has a horizontal edge (strain 0.02), a vertical one (0) and a diagonal of 3D length
// √2 and flat length √(1.02² + 1), strain √(1.0202) − 1. So every face strain is their mean, the
// largest edge strain 0.02, and the length-weighted mean over the n(n+1) horizontal, n(n+1)
// vertical and n² diagonal edges (Σ l3D · strain / Σ l3D) follows. The grid is big enough that
// two threads split both of measure_strain's parallel phases (≥ 2 × 4096 faces, ≥ 2 × 2048
// vertices): the results must be the same bits on one thread and on two.
TEST(Strain, MeasureGivesTheSameBitsOnOneAndTwoThreads) {
    const int n = 72;
    const Patch p = test::grid_patch(n, n, [](int i, int j) { return Vec3{double(j), double(i), 0}; });
    FlatPatch one, two;
    one.uv.clear();
    for (const Vec3& q : p.positions) one.uv.push_back({1.02 * q.x, q.y});
    two.uv = one.uv;
    set_parallel_threads(1);
    measure_strain(p, one);
    set_parallel_threads(2);
    measure_strain(p, two);
    set_parallel_threads(0);
    const double diag = std::sqrt(1.0202) - 1;
    const double N = n, expected_mean = (N * (N + 1) * 0.02 + N * N * std::sqrt(2.0) * diag) /
                                        (2 * N * (N + 1) + N * N * std::sqrt(2.0));
    ASSERT_EQ(one.face_strain.size(), p.triangles.size());
    for (double s : one.face_strain) EXPECT_NEAR(s, (0.02 + diag) / 3, 1e-12);
    EXPECT_NEAR(one.max_edge_strain, 0.02, 1e-12);
    EXPECT_NEAR(one.mean_edge_strain, expected_mean, 1e-12);
    EXPECT_EQ(one.face_strain, two.face_strain);
    EXPECT_EQ(one.mean_edge_strain, two.mean_edge_strain);
    EXPECT_EQ(one.max_edge_strain, two.max_edge_strain);
}

// Suggest cut on a flattened hemisphere: the dart starts on the rim and ends where the strain
// is highest; cutting a slit of that depth along a meridian (by symmetry any meridian will do)
// lowers the piece's mean strain by more than half. (Not its largest edge strain: a slit that
// opens into a dart concentrates strain at its tip, like a crack.)
TEST(SuggestCut, HemisphereDartRelievesStrain) {
    const double radius = 50;
    const int rings = 24, segs = 72;
    const Patch cap = test::spherical_cap(radius, pi / 2, rings, segs);
    FlattenOptions plain;  // the free outline: the strain a dart can relieve
    plain.keep_seam_lengths = false;
    const FlatPatch flat = flatten(cap, plain);
    const SuggestedCut cut = suggest_cut(cap, flat);
    ASSERT_GE(cut.path.size(), 2u);
    // Straightened: the vertex walk from the rim to the pole crosses all 24 rings (25 vertices at
    // least); kept within half a mean edge e ≈ (πR/2)/48 of it, a 90° meridian arc needs segments
    // of about 2·sqrt(2e/R) ≈ 0.51 rad, so 4, or a few more if the walk wanders.
    EXPECT_LE(cut.path.size(), 10u);
    // Starts on the rim (z = 0) and goes up.
    EXPECT_NEAR(cut.path.front().position.z, 0.0, 1e-9);
    EXPECT_GT(cut.path.back().position.z, cut.path.front().position.z);
    for (const CutPoint& c : cut.path) {
        EXPECT_NEAR(norm(c.position), radius, 1e-9);
        const auto& t = cap.triangles[c.face];
        const Vec3 q = c.barycentric.x * cap.positions[t[0]] + c.barycentric.y * cap.positions[t[1]] +
                       c.barycentric.z * cap.positions[t[2]];
        EXPECT_LT(norm(q - c.position), 1e-9);
    }
    // The strain of a flattened hemisphere rises towards the rim (stretched round) and towards the
    // pole (squeezed), with a trough between; the dart goes into the interior peak, at the pole.
    const std::vector<double> e = vertex_strain_energy(cap, flat);
    EXPECT_GT(e[0], e[1 + (rings / 2) * segs]);
    EXPECT_LT(std::acos(cut.path.back().position.z / radius), 2.5 * (pi / 2) / rings);
    // Its depth, in rings from the rim.
    const double tip_theta = std::acos(std::clamp(cut.path.back().position.z / radius, -1.0, 1.0));
    const int tip_ring = std::max(1, static_cast<int>(std::lround(tip_theta / (pi / 2) * rings)));
    ASSERT_LT(tip_ring, rings);
    const Patch slit = test::spherical_cap_with_slit(radius, pi / 2, rings, segs, tip_ring);
    ASSERT_EQ(slit.boundary_loops.size(), 1u);
    const FlatPatch relieved = flatten(slit, plain);
    expect_clean(slit, relieved);
    auto p99 = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() * 99 / 100];
    };
    EXPECT_LT(relieved.mean_edge_strain, 0.6 * flat.mean_edge_strain);
    std::printf("hemisphere: dart of %zu points, %.1f mm, tip at ring %d of %d; p99 face strain %.2f%% -> %.2f%%, "
                "mean %.2f%% -> %.2f%%, max %.2f%% -> %.2f%%\n",
                cut.path.size(), cut.length, tip_ring, rings, 100 * p99(flat.face_strain), 100 * p99(relieved.face_strain),
                100 * flat.mean_edge_strain, 100 * relieved.mean_edge_strain, 100 * flat.max_edge_strain,
                100 * relieved.max_edge_strain);
}


// Diagnostic, not run by default: one gore with FLAT_W (seam weight, 0 = plain ARAP) and
// FLAT_IT (max iterations) from the environment, printing time and quality.
TEST(Flatten, DISABLED_ExploreGore) {
    const Patch g = test::sixth_gore(0);
    const double w = std::getenv("FLAT_W") ? std::atof(std::getenv("FLAT_W")) : 0.0;
    FlattenOptions o;
    o.seam_weight = w;
    o.keep_seam_lengths = w > 0;
    if (std::getenv("FLAT_IT")) o.max_iterations = std::atoi(std::getenv("FLAT_IT"));
    if (std::getenv("FLAT_TOL")) o.tolerance = std::atof(std::getenv("FLAT_TOL"));
    const std::clock_t c0 = std::clock();
    const FlatPatch f = flatten(g, o);
    const double cpu = 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC;
    const auto [w3, w2] = test::seam_lengths(g, f.uv, 0);
    const auto [e3, e2] = test::seam_lengths(g, f.uv, 1);
    std::printf("w %g: cpu %.1f ms, it %d, mean %.4f%%, max %.3f%%, west %+.3f%%, east %+.3f%%, flips %d\n", w, cpu,
                f.iterations, 100 * f.mean_edge_strain, 100 * f.max_edge_strain, 100 * (w2 / w3 - 1), 100 * (e2 / e3 - 1),
                f.flips_repaired);
}
