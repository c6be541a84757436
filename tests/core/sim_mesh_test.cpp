// The stuffed preview's own simulation mesh (issue 20): pieces re-meshed at the preview's
// resolution and sewn point for point. Expected values come from the sphere of radius R: area
// 4πR², an equator of length 2πR resampled at `edge` into ceil(2πR / edge) points, vertices on
// the design (inside the sphere by at most the design's sagitta), and a felt sphere sewn from six
// gores that stuffs to within 3 % of R.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "seam_test_support.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/sim_mesh.h"
#include "core/util/errors.h"

using namespace easytoy;
using namespace easytoy::test;

namespace {

struct Sewn {
    SeamCut cut;
    std::vector<FlatPatch> flats;
};

Sewn sewn(const std::vector<Seam>& seams) {
    Sewn s{cut_along_seams(sphere(), seams), {}};
    s.flats = flatten_patches(s.cut.patches);
    return s;
}

double min_angle_deg(const SewnShell& shell) {
    double worst = 180;
    for (const auto& r : shell.rest)
        for (int k = 0; k < 3; ++k) {
            const Vec2 u = r[(k + 1) % 3] - r[k], w = r[(k + 2) % 3] - r[k];
            worst = std::min(worst, std::acos(std::clamp(dot(u, w) / (norm(u) * norm(w)), -1.0, 1.0)) * 180 / kPi);
        }
    return worst;
}

}  // namespace

TEST(SimMesh, HemispheresAreRemeshedAndSewnAtTheEquator) {
    const MeshPicker picker(sphere());
    const Sewn s = sewn({equator(picker)});
    const double edge = 5;
    const SewnShell shell = sim_mesh(s.cut.patches, s.flats, {edge});  // validated inside
    // Far fewer triangles than the design's, near area / (0.43 edge²).
    const double area = 4 * kPi * R * R;
    EXPECT_LT(shell.triangles.size(), sphere().num_faces());
    EXPECT_NEAR(double(shell.triangles.size()), area / (0.433 * edge * edge), 0.25 * area / (0.433 * edge * edge));
    double a3 = 0, a2 = 0, flat = 0;
    for (std::size_t t = 0; t < shell.triangles.size(); ++t) {
        const auto& tri = shell.triangles[t];
        a3 += 0.5 * norm(cross(shell.positions[tri[1]] - shell.positions[tri[0]], shell.positions[tri[2]] - shell.positions[tri[0]]));
        a2 += 0.5 * cross(shell.rest[t][1] - shell.rest[t][0], shell.rest[t][2] - shell.rest[t][0]);
    }
    for (std::size_t i = 0; i < s.flats.size(); ++i)
        for (const auto& t : s.cut.patches[i].triangles)
            flat += 0.5 * cross(s.flats[i].uv[t[1]] - s.flats[i].uv[t[0]], s.flats[i].uv[t[2]] - s.flats[i].uv[t[0]]);
    EXPECT_NEAR(a3, area, 0.03 * area);  // chords of 5 mm on a 50 mm sphere
    EXPECT_NEAR(a2, flat, 0.02 * flat);  // the fabric is the pattern's
    // On the design: the design's vertices are on the sphere, its faces at most its sagitta inside.
    for (const Vec3& p : shell.positions) {
        EXPECT_LE(norm(p), R + 1e-9);
        EXPECT_GE(norm(p), R - 0.5);
    }
    // The equator: one corner and equal-arc samples, ceil(2πR / edge) points on y = 0, shared.
    std::size_t on_equator = 0;
    for (const Vec3& p : shell.positions) on_equator += std::abs(p.y) < 1e-9;
    EXPECT_EQ(on_equator, static_cast<std::size_t>(std::ceil(2 * kPi * R / edge)));
    EXPECT_GT(min_angle_deg(shell), 15.0);
}

TEST(SimMesh, SixGoresStuffToTheSphereInFelt) {
    const MeshPicker picker(sphere());
    std::vector<Seam> seams;
    for (int k = 0; k < 6; ++k) seams.push_back(meridian(picker, 60.0 * k, std::string("ABCDEF").substr(static_cast<std::size_t>(k), 1)));
    const Sewn s = sewn(seams);
    const SewnShell shell = sim_mesh(s.cut.patches, s.flats, {6});
    // The poles are corners where all six seams meet; each half meridian is a stretch.
    std::size_t on_axis = 0;
    for (const Vec3& p : shell.positions) on_axis += std::hypot(p.x, p.z) < 1e-9;
    EXPECT_EQ(on_axis, 2u);
    const SimulationResult r = simulate(shell, {});
    EXPECT_TRUE(r.converged);
    double mean = 0;
    for (const Vec3& p : r.positions) mean += norm(p);
    mean /= double(r.positions.size());
    EXPECT_NEAR(mean, R, 0.03 * R);
}

// The local-global solver (issue 20) on the same six gores: within 3 % of R too, and at Newton's
// equilibrium: every vertex as far from the centroid as Newton's, within 0.1 % of R (both stop at
// a residual of 1e-4).
TEST(SimMesh, SixGoresStuffToTheSameSphereWithTheLocalGlobalSolver) {
    const MeshPicker picker(sphere());
    std::vector<Seam> seams;
    for (int k = 0; k < 6; ++k) seams.push_back(meridian(picker, 60.0 * k, std::string("ABCDEF").substr(static_cast<std::size_t>(k), 1)));
    const Sewn s = sewn(seams);
    const SewnShell shell = sim_mesh(s.cut.patches, s.flats, {6});
    const SimulationResult newton = simulate(shell, {});
    const SimulationResult lg = simulate(shell, {.solver = LinearSolver::LocalGlobal});
    ASSERT_TRUE(newton.converged);
    EXPECT_TRUE(lg.converged) << "residual " << lg.residual << " after " << lg.iterations;
    // Nothing holds the sphere's place and orientation: each vertex's distance from the
    // centroid is compared (a rigid motion keeps it).
    Vec3 c_lg{0, 0, 0}, c_newton{0, 0, 0};
    for (std::size_t i = 0; i < lg.positions.size(); ++i) {
        c_lg = c_lg + lg.positions[i];
        c_newton = c_newton + newton.positions[i];
    }
    c_lg = (1.0 / double(lg.positions.size())) * c_lg;
    c_newton = (1.0 / double(lg.positions.size())) * c_newton;
    double mean = 0, apart = 0;
    for (std::size_t i = 0; i < lg.positions.size(); ++i) {
        mean += norm(lg.positions[i]);
        apart = std::max(apart, std::abs(norm(lg.positions[i] - c_lg) - norm(newton.positions[i] - c_newton)));
    }
    mean /= double(lg.positions.size());
    EXPECT_NEAR(mean, R, 0.03 * R);
    EXPECT_LT(apart, 1e-3 * R);
    std::printf("six gores, %zu triangles: Newton %d iterations %.3f s, local-global %d iterations %.3f s\n",
                shell.triangles.size(), newton.iterations, newton.stats.solve_total_s, lg.iterations, lg.stats.solve_total_s);
}

TEST(SimMesh, BadInputIsRefused) {
    const MeshPicker picker(sphere());
    const Sewn s = sewn({equator(picker)});
    for (double edge : {0.0, -1.0, -0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e-300, 1e-3})
        EXPECT_THROW(sim_mesh(s.cut.patches, s.flats, {edge}), InvalidInput) << edge;
    // A huge edge: every stretch at its fewest segments, no lattice point: a closed shell of a
    // few triangles, or a refusal, never a crash.
    try {
        const SewnShell tiny = sim_mesh(s.cut.patches, s.flats, {1e300});
        EXPECT_LE(tiny.triangles.size(), 8u);
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("sim"), std::string::npos) << e.what();
    }
    std::vector<FlatPatch> one(s.flats.begin(), s.flats.begin() + 1);
    EXPECT_THROW(sim_mesh(s.cut.patches, one, {5}), InvalidInput);
    std::vector<Patch> open = s.cut.patches;
    open[0].boundary_seam[0][0] = -1;
    EXPECT_THROW(sim_mesh(open, s.flats, {5}), InvalidInput);
}

TEST(SimMesh, EdgeForAnAreaAimsAtATriangleCount) {
    // 2,500 equilateral triangles of edge e cover 2500·(√3/4)e².
    const double e = sim_edge_for(10000);
    EXPECT_NEAR(2500 * std::sqrt(3.0) / 4 * e * e, 10000, 1e-6);
    EXPECT_EQ(sim_edge_for(1), 1.5);  // never finer than 1.5 mm
    EXPECT_EQ(sim_edge_for(0), 1.5);
}

// A flat triangle that is degenerate or turned over is no rest shape: the design triangle laid
// flat takes its place (same edge lengths); a good one is kept as it is.
TEST(SimMesh, UsableRestKeepsGoodFlatTrianglesAndLaysFlatTheDesignOtherwise) {
    const std::array<Vec3, 3> design{Vec3{0, 0, 0}, Vec3{3, 0, 4}, Vec3{0, 5, 0}};
    const std::array<Vec2, 3> good{Vec2{0, 0}, Vec2{5, 0}, Vec2{0, 5}};
    EXPECT_EQ(usable_rest(design, good)[1].x, 5.0);
    for (const std::array<Vec2, 3>& bad : {std::array<Vec2, 3>{Vec2{0, 0}, Vec2{5, 0}, Vec2{10, 1e-9}},
                                          std::array<Vec2, 3>{Vec2{0, 0}, Vec2{0, 5}, Vec2{5, 0}}}) {
        const auto r = usable_rest(design, bad);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(norm(r[(k + 1) % 3] - r[k]), norm(design[(k + 1) % 3] - design[k]), 1e-12) << k;
        EXPECT_GT(cross(r[1] - r[0], r[2] - r[0]), 0);
    }
}

// Where the design triangle is itself a needle or a point (two corners at one place) and the flat
// one is no better, the rest is still one the simulation accepts: counter-clockwise, as long as
// the design's longest edge, with a small height; validate_sewn_shell takes a shell of it.
TEST(SimMesh, UsableRestOfADegenerateDesignTriangleIsStillAValidRest) {
    const std::array<Vec2, 3> flat_point{Vec2{1, 1}, Vec2{1, 1}, Vec2{1, 1}};
    for (const std::array<Vec3, 3>& design : {std::array<Vec3, 3>{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{4, 0, 0}},
                                              std::array<Vec3, 3>{Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{4, 0, 0}},
                                              std::array<Vec3, 3>{Vec3{1, 2, 3}, Vec3{1, 2, 3}, Vec3{1, 2, 3}}}) {
        const auto r = usable_rest(design, flat_point);
        const double longest = std::max({norm(r[1] - r[0]), norm(r[2] - r[1]), norm(r[0] - r[2])});
        const double design_longest = std::max({norm(design[1] - design[0]), norm(design[2] - design[1]), norm(design[0] - design[2])});
        EXPECT_NEAR(longest, std::max(design_longest, 1e-3), 1e-9);
        EXPECT_GT(cross(r[1] - r[0], r[2] - r[0]), 0);
        // One such triangle in a tetrahedron's shell (the others laid flat from the design).
        SewnShell shell;
        shell.positions = {Vec3{0, 0, 0}, Vec3{10, 0, 0}, Vec3{0, 10, 0}, Vec3{0, 0, 10}};
        shell.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
        for (const auto& t : shell.triangles)
            shell.rest.push_back(usable_rest({shell.positions[t[0]], shell.positions[t[1]], shell.positions[t[2]]}, flat_point));
        shell.rest[0] = r;
        EXPECT_NO_THROW(validate_sewn_shell(shell));
    }
}

// Half the first piece's outline turned by a quarter turn about the piece's centre: its chords
// interleave with the other half's on the same circle, so the outline crosses itself.
void cross_first_outline(Sewn& s) {
    const auto& loop = s.cut.patches[0].boundary_loops[0];
    Vec2 centre{};
    for (std::uint32_t v : loop) centre = centre + (1.0 / double(loop.size())) * s.flats[0].uv[v];
    for (std::size_t k = 0; k < loop.size() / 2; ++k) {
        const Vec2 d = s.flats[0].uv[loop[k]] - centre;
        s.flats[0].uv[loop[k]] = centre + Vec2{-d.y, d.x};
    }
}

// A piece whose flat outline crosses itself (a fold the flattening left) cannot be re-meshed in
// the plane: it is re-meshed in 3D inside its own outline, the stretches round it at full
// resolution so that its neighbour meets it point for point, its flat points read from the
// pattern (the design's triangle where that folded), and the shell is still closed and valid.
TEST(SimMesh, APieceWhoseOutlineCrossesItselfIsRemeshedInsideItsOwnOutline) {
    const MeshPicker picker(sphere());
    Sewn s = sewn({equator(picker)});
    cross_first_outline(s);
    const SewnShell shell = sim_mesh(s.cut.patches, s.flats, {5});  // validated inside
    // Its outline at full resolution: every seam vertex of the cut is a shell vertex on y = 0.
    std::size_t on_equator = 0;
    for (const Vec3& p : shell.positions) on_equator += std::abs(p.y) < 1e-9;
    EXPECT_EQ(on_equator, s.cut.seam_vertices[0].size());
    // Re-meshed in 3D at the preview's edge inside: far fewer triangles than the pattern's.
    EXPECT_LT(shell.triangles.size(), (s.cut.patches[0].triangles.size() + s.cut.patches[1].triangles.size()) / 2);
    for (const auto& r : shell.rest) EXPECT_GT(cross(r[1] - r[0], r[2] - r[0]), 0);  // none turned over or flat
}

// The rough preview's option: the same folded piece, its outline at the samples' spacing too.
// The equator of length 2πR resampled at 5 mm has ceil(2πR / 5) = 63 points, all on y = 0 and
// on the sphere's equator circle, and the shell is valid (sim_mesh validates it) and far
// smaller than with the full outline; the outline's flat points lie on the turned flat outline,
// so no rest triangle there is turned over or flat either.
TEST(SimMesh, TheRoughPreviewCoarsensAFoldedPiecesOutlineToo) {
    const MeshPicker picker(sphere());
    Sewn s = sewn({equator(picker)});
    cross_first_outline(s);
    const SewnShell full = sim_mesh(s.cut.patches, s.flats, {.edge_mm = 5});
    const SewnShell rough = sim_mesh(s.cut.patches, s.flats, {.edge_mm = 5, .coarse_folded_outlines = true});
    std::size_t on_equator = 0;
    for (const Vec3& p : rough.positions) {
        if (std::abs(p.y) < 1e-9) {
            ++on_equator;
            EXPECT_NEAR(std::hypot(p.x, p.z), R, 0.01 * R);
        }
    }
    EXPECT_EQ(on_equator, static_cast<std::size_t>(std::ceil(2 * kPi * R / 5)));
    EXPECT_LT(rough.triangles.size(), full.triangles.size());
    for (const auto& r : rough.rest) EXPECT_GT(cross(r[1] - r[0], r[2] - r[0]), 0);
}
