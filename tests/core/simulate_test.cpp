// tests/core/simulate_test.cpp — the stuffed-toy simulation (issue 11) against shapes whose
// inflated form is known: a sphere sewn from its own triangles, the Mylar balloon (Paulsen 1994),
// a capped cylinder; plus slack shells, refused shells, cancel, and the deviation measures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <future>
#include <numbers>

#include "core/doc/preview_build.h"
#include "core/model/primitive.h"
#include "core/pattern/fabric.h"
#include "core/pattern/simulate.h"
#include "core/pattern/simulate_phases.h"
#include "simulate_support.h"

using namespace easytoy;

namespace {

// Paulsen's Mylar balloon from two discs of radius a: width 2a/K and thickness 2aJ/K, with
// K = ∫₀¹(1−u⁴)^−½ du ≈ 1.31103 and J = ∫₀¹u²(1−u⁴)^−½ du ≈ 0.59907; each within 2 %.
void expect_mylar_shape(const SimulationResult& r, double a) {
    EXPECT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
    double width = 0, zmin = 0, zmax = 0;
    for (const Vec3& p : r.positions) {
        width = std::max(width, 2 * std::hypot(p.x, p.y));
        zmin = std::min(zmin, p.z);
        zmax = std::max(zmax, p.z);
    }
    const double K = 1.31103, J = 0.59907;
    EXPECT_NEAR(width / a, 2 / K, 0.02 * 2 / K);
    EXPECT_NEAR((zmax - zmin) / a, 2 * J / K, 0.02 * 2 * J / K);
}

SewnShell sphere_shell(double r, double edge) {
    return test::isometric_shell(make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {2 * r, 2 * r, 2 * r}, {.edge_mm = edge}));
}

double volume(const std::vector<Vec3>& p, const std::vector<std::array<std::uint32_t, 3>>& tris) {
    double v = 0;
    for (const auto& t : tris) v += dot(p[t[0]], cross(p[t[1]], p[t[2]]));
    return v / 6;
}

template <typename F>
std::string message_of(F&& f) {
    try {
        f();
    } catch (const InvalidInput& e) {
        return e.what();
    }
    return "(no InvalidInput)";
}

}  // namespace

TEST(Fabric, PresetsAndFirmness) {
    EXPECT_EQ(parse_fabric_preset("fleece"), FabricPreset::Fleece);
    EXPECT_EQ(to_string(FabricPreset::Minky), "minky");
    EXPECT_THROW(parse_fabric_preset("silk"), InvalidInput);
    // Felt is the nearly inextensible one, fleece the stretchy one.
    EXPECT_GT(fabric_preset(FabricPreset::Felt).stretch_stiffness, 10 * fabric_preset(FabricPreset::Fleece).stretch_stiffness);
    EXPECT_LT(fabric_preset(FabricPreset::Felt).stretch_limit, fabric_preset(FabricPreset::Fleece).stretch_limit);
    EXPECT_DOUBLE_EQ(stuffing_pressure(0), 0);
    EXPECT_DOUBLE_EQ(stuffing_pressure(1), 0.005);  // 5 kPa in N/mm²
    EXPECT_DOUBLE_EQ(stuffing_pressure(0.5), 0.0025);
    EXPECT_THROW(stuffing_pressure(1.5), InvalidInput);
    EXPECT_THROW(stuffing_pressure(std::nan("")), InvalidInput);
}

// A sphere of radius R sewn from its own triangles, stuffed firm in felt: every vertex within 3 %.
TEST(Simulate, FeltSphereKeepsItsRadius) {
    const double R = 50;
    const SewnShell shell = sphere_shell(R, 5);
    const SimulationResult r = simulate(shell, {.fabric = fabric_preset(FabricPreset::Felt), .pressure = stuffing_pressure(1)});
    EXPECT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
    EXPECT_LT(r.residual, 1e-4);
    for (const Vec3& p : r.positions) {
        EXPECT_NEAR(norm(p), R, 0.03 * R);
    }
    // Felt under 5 kPa on R = 50 mm: membrane tension pR/2 = 0.125 N/mm, strain 0.25 % at 50 N/mm.
    EXPECT_LT(r.max_strain, 0.01);
    EXPECT_GT(r.max_strain, 0.0005);
    EXPECT_NEAR(r.deviation.volume_ratio, 1.0, 0.03);
    EXPECT_LT(r.deviation.hausdorff_mm, 0.03 * R);
}

// Two neighbouring vertices at one place (what a re-meshing can leave: the corpus bird's rough
// preview) give the two triangles on their edge no area and no normal. They cannot flip, so the
// line search must not count them as flipped: it refused every step before, and the solve
// stalled at its first. The rest shapes (the sphere's own triangles) pull the vertex back out.
TEST(Simulate, TrianglesWithTwoCornersAtOnePlaceDoNotStallTheSolve) {
    const double R = 50;
    SewnShell shell = sphere_shell(R, 6);
    const auto t = shell.triangles[0];
    shell.positions[t[1]] = shell.positions[t[0]];
    const SimulationResult r = simulate(shell, {.fabric = fabric_preset(FabricPreset::Felt), .pressure = stuffing_pressure(1)});
    EXPECT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
    EXPECT_GT(norm(r.positions[t[1]] - r.positions[t[0]]), 1.0);
    for (const Vec3& p : r.positions) EXPECT_NEAR(norm(p), R, 0.03 * R);
}

// The inexact (conjugate gradient) Newton steps used for large shells reach the same sphere.
TEST(Simulate, IterativeStepsKeepTheSphere) {
    const double R = 50;
    const SewnShell shell = sphere_shell(R, 6);
    const SimulationResult r = simulate(shell, {.pressure = stuffing_pressure(1), .direct_solver_vertices = 0});
    EXPECT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
    for (const Vec3& p : r.positions) EXPECT_NEAR(norm(p), R, 0.03 * R);
}

// CHOLMOD's supernodal factorisation (the solver comparison of issue 20) reaches the same
// equilibria: the felt sphere keeps its radius, and fleece grows to λR with λ − 1 = cλ² as below.
TEST(Simulate, CholmodStepsKeepTheSphere) {
    const double R = 50;
    const SewnShell shell = sphere_shell(R, 6);
    const SimulationResult felt = simulate(shell, {.pressure = stuffing_pressure(1), .solver = LinearSolver::CholmodSupernodal});
    EXPECT_TRUE(felt.converged) << "residual " << felt.residual << " after " << felt.iterations;
    for (const Vec3& p : felt.positions) EXPECT_NEAR(norm(p), R, 0.03 * R);
    const SimulationResult fleece = simulate(shell, {.fabric = fabric_preset(FabricPreset::Fleece),
                                                     .pressure = stuffing_pressure(1),
                                                     .solver = LinearSolver::CholmodSupernodal});
    EXPECT_TRUE(fleece.converged);
    const double p = stuffing_pressure(1), k = fabric_preset(FabricPreset::Fleece).stretch_stiffness;
    const double c = p * R / (2 * k), lambda = (1 - std::sqrt(1 - 4 * c)) / (2 * c);
    double mean = 0;
    for (const Vec3& q : fleece.positions) mean += norm(q);
    EXPECT_NEAR(mean / static_cast<double>(fleece.positions.size()) / R, lambda, 0.01);
}

// The local-global solver (one prefactorised matrix, issue 20) minimises the same energy, so it
// reaches Newton's equilibria: the felt sphere keeps its radius within 3 %, fleece grows to λR
// with λ − 1 = cλ² (see FleeceSphereGrowsByItsStrain), and every vertex lies where Newton's does,
// within the distance a residual force of 1e-4 of the pressure force can leave (both solves stop
// there): under 0.1 % of R.
TEST(Simulate, LocalGlobalReachesNewtonsSpheres) {
    const double R = 50;
    const SewnShell shell = sphere_shell(R, 6);
    for (FabricPreset preset : {FabricPreset::Felt, FabricPreset::Fleece}) {
        const SimulateOptions newton_options{.fabric = fabric_preset(preset), .pressure = stuffing_pressure(1)};
        SimulateOptions lg_options = newton_options;
        lg_options.solver = LinearSolver::LocalGlobal;
        const SimulationResult newton = simulate(shell, newton_options);
        const SimulationResult lg = simulate(shell, lg_options);
        ASSERT_TRUE(newton.converged);
        EXPECT_TRUE(lg.converged) << to_string(preset) << ": residual " << lg.residual << " after " << lg.iterations;
        EXPECT_LT(lg.residual, 1e-4);
        EXPECT_EQ(lg.stats.factorizations, 1);
        const double p = stuffing_pressure(1), k = fabric_preset(preset).stretch_stiffness;
        const double c = p * R / (2 * k), lambda = (1 - std::sqrt(1 - 4 * c)) / (2 * c);
        // The sphere may turn about its centre (no force holds its orientation): each vertex's
        // distance from the centroid is compared.
        Vec3 c_lg{0, 0, 0}, c_newton{0, 0, 0};
        for (std::size_t i = 0; i < lg.positions.size(); ++i) {
            c_lg = c_lg + lg.positions[i];
            c_newton = c_newton + newton.positions[i];
        }
        c_lg = (1.0 / static_cast<double>(lg.positions.size())) * c_lg;
        c_newton = (1.0 / static_cast<double>(lg.positions.size())) * c_newton;
        double mean = 0, apart = 0;
        for (std::size_t i = 0; i < lg.positions.size(); ++i) {
            mean += norm(lg.positions[i] - c_lg);
            apart = std::max(apart, std::abs(norm(lg.positions[i] - c_lg) - norm(newton.positions[i] - c_newton)));
        }
        mean /= static_cast<double>(lg.positions.size());
        EXPECT_NEAR(mean / R, lambda, 0.01) << to_string(preset);
        EXPECT_LT(apart, 1e-3 * R) << to_string(preset);
        std::printf("%s sphere: Newton %d iterations %.3f s, local-global %d iterations %.3f s, radii %.2g mm apart\n",
                    to_string(preset).c_str(), newton.iterations, newton.stats.solve_total_s, lg.iterations,
                    lg.stats.solve_total_s, apart);
    }
}

// The local-global solver on Paulsen's balloon (the setting of MylarBalloon): within 2 % of its
// width and thickness, as Newton is.
TEST(Simulate, LocalGlobalMylarBalloon) {
    const double a = 100;
    const SewnShell shell = test::mylar_balloon(a, 24);
    Fabric mylar = fabric_preset(FabricPreset::Felt);
    mylar.bending_stiffness = 0.01;
    const SimulationResult r =
        simulate(shell, {.fabric = mylar, .pressure = stuffing_pressure(0.2), .solver = LinearSolver::LocalGlobal});
    expect_mylar_shape(r, a);
}

// Fleece stretches: the same sphere grows by pR/(2k) ≈ 12.5 % strain, capped by the 30 % limit.
TEST(Simulate, FleeceSphereGrowsByItsStrain) {
    const double R = 50;
    const SewnShell shell = sphere_shell(R, 6);
    const SimulationResult r = simulate(shell, {.fabric = fabric_preset(FabricPreset::Fleece), .pressure = stuffing_pressure(1)});
    EXPECT_TRUE(r.converged);
    // Equilibrium of a sphere of radius ρ = λR: biaxial stretch λ, nominal stress k(λ−1) per
    // rest length is k(λ−1)/λ per current length, which balances pρ/2: λ − 1 = c λ² with
    // c = pR/(2k) = 0.125, λ = (1 − √(1 − 4c)) / (2c) ≈ 1.1716 (below the 30 % limit).
    const double p = stuffing_pressure(1), k = fabric_preset(FabricPreset::Fleece).stretch_stiffness;
    const double c = p * R / (2 * k), lambda = (1 - std::sqrt(1 - 4 * c)) / (2 * c);
    double mean = 0;
    for (const Vec3& q : r.positions) mean += norm(q);
    mean /= static_cast<double>(r.positions.size());
    EXPECT_NEAR(mean / R, lambda, 0.01);
    EXPECT_NEAR(r.deviation.volume_ratio, lambda * lambda * lambda, 0.05);
}

// Paulsen's Mylar balloon: two discs of radius a sewn at the rim, inflated, fabric resisting
// stretch but not compression. Width 2a/K, thickness 2aJ/K with K = ∫₀¹(1−u⁴)^−½ du,
// J = ∫₀¹u²(1−u⁴)^−½ du (K ≈ 1.31103, J ≈ 0.59907).
TEST(Simulate, MylarBalloon) {
    const double a = 100;
    const SewnShell shell = test::mylar_balloon(a, 24);
    // Felt's membrane (the nearly inextensible preset) with the negligible bending stiffness of a
    // film, under a gentle pressure: Paulsen's balloon is the limit of an inextensible, perfectly
    // flexible sheet (strain here ~0.3 %; firm stuffing stretches felt ~1 %, a few % thicker).
    Fabric mylar = fabric_preset(FabricPreset::Felt);
    mylar.bending_stiffness = 0.01;
    const SimulationResult r = simulate(shell, {.fabric = mylar, .pressure = stuffing_pressure(0.2)});
    expect_mylar_shape(r, a);
}

// A cylinder sewn from a rectangle and two discs stays a cylinder along its middle. The
// rectangle's own seam (where its ends meet) is a hinge in stiff felt, so the section rises
// into a slight ridge there (~3.5 % on one line of vertices); the mean radius stays within 1 %.
TEST(Simulate, CappedCylinderStaysCylindrical) {
    const double R = 30, H = 150;
    const SewnShell shell = test::capped_cylinder(R, H, 48, 30, 8);
    const SimulationResult r = simulate(shell, {.fabric = fabric_preset(FabricPreset::Felt), .pressure = stuffing_pressure(1)});
    EXPECT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
    int middle = 0;
    double mean = 0;
    for (const Vec3& p : r.positions)
        if (std::abs(p.y) < H / 6) {
            ++middle;
            mean += std::hypot(p.x, p.z);
            EXPECT_NEAR(std::hypot(p.x, p.z), R, 0.05 * R) << "at y = " << p.y;
        }
    EXPECT_GT(middle, 200);
    EXPECT_NEAR(mean / middle, R, 0.01 * R);
    // The flat caps dome outward under pressure.
    double top = -1e9;
    for (const Vec3& p : r.positions) top = std::max(top, p.y);
    EXPECT_GT(top, H / 2 + 0.1 * R);
}

// Without stuffing the shell goes slack but stays a valid surface.
TEST(Simulate, ZeroPressureLeavesAValidSlackShell) {
    const SewnShell shell = test::capped_cylinder(30, 90, 32, 18, 5);
    const SimulationResult r = simulate(shell, {.fabric = fabric_preset(FabricPreset::Minky), .pressure = 0});
    ASSERT_EQ(r.positions.size(), shell.positions.size());
    for (const Vec3& p : r.positions) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    // No triangle turned over against its design orientation, none collapsed.
    for (const auto& t : shell.triangles) {
        const Vec3 n0 = cross(shell.positions[t[1]] - shell.positions[t[0]], shell.positions[t[2]] - shell.positions[t[0]]);
        const Vec3 n1 = cross(r.positions[t[1]] - r.positions[t[0]], r.positions[t[2]] - r.positions[t[0]]);
        EXPECT_GT(dot(n0, n1), 0);
        EXPECT_GT(norm(n1), 0.1 * norm(n0));
    }
    EXPECT_TRUE(std::isfinite(r.residual));
    EXPECT_GT(volume(r.positions, shell.triangles), 0);
    // Nothing pushes it out: no bigger than the design (up to the membrane's tiny strain).
    EXPECT_LT(r.deviation.volume_ratio, 1.01);
    EXPECT_LT(r.max_strain, 0.01);
}

// A stuffing no fabric can feel (firmness 1e-300: a push of 5e-303 N/mm²) is no stuffing: the
// solve must end where the unpressurised one ends, converged, not run all its steps chasing a
// balance measured against that push (issue 22: it took 5.8 s of 300 steps on a ball, firmness 0
// 33 steps).
TEST(Simulate, APressureNoFabricFeelsSolvesLikeNone) {
    const SewnShell shell = test::capped_cylinder(30, 90, 32, 18, 5);
    const SimulateOptions none{.fabric = fabric_preset(FabricPreset::Felt), .pressure = 0};
    SimulateOptions faint = none;
    faint.pressure = stuffing_pressure(1e-300);
    ASSERT_GT(faint.pressure, 0);
    const SimulationResult a = simulate(shell, none);
    const SimulationResult b = simulate(shell, faint);
    ASSERT_TRUE(a.converged);
    EXPECT_TRUE(b.converged) << b.iterations << " iterations, residual " << b.residual;
    EXPECT_LE(b.iterations, a.iterations + 10);
    EXPECT_NEAR(b.deviation.volume_ratio, a.deviation.volume_ratio, 1e-3);
}

TEST(Simulate, RefusesAnOpenShell) {
    SewnShell shell = sphere_shell(40, 10);
    const auto t = shell.triangles.back();
    shell.triangles.pop_back();
    shell.rest.pop_back();
    const std::string m = message_of([&] { simulate(shell); });
    EXPECT_NE(m.find("the pattern has a seam without a partner near ("), std::string::npos) << m;
    // The named place is on the missing triangle's edge: its coordinates are one of its edge midpoints.
    bool named = false;
    for (int k = 0; k < 3; ++k) {
        const Vec3 mid = 0.5 * (shell.positions[t[k]] + shell.positions[t[(k + 1) % 3]]);
        std::ostringstream s;
        s.precision(4);
        s << "(" << mid.x << ", " << mid.y << ", " << mid.z << ")";
        named = named || m.find(s.str()) != std::string::npos;
    }
    EXPECT_TRUE(named) << m;
}

TEST(Simulate, RefusesBadInput) {
    SewnShell shell = sphere_shell(40, 10);
    SewnShell short_rest = shell;
    short_rest.rest.pop_back();
    EXPECT_NE(message_of([&] { simulate(short_rest); }).find("rest (pattern) triangles"), std::string::npos);
    SewnShell flat = shell;
    flat.rest[7] = {Vec2{0, 0}, Vec2{10, 0}, Vec2{20, 0}};
    EXPECT_NE(message_of([&] { simulate(flat); }).find("rest triangle 7"), std::string::npos);
    SewnShell bad_index = shell;
    bad_index.triangles[3][1] = 999999;
    EXPECT_NE(message_of([&] { simulate(bad_index); }).find("triangle 3"), std::string::npos);
    EXPECT_NE(message_of([&] { simulate(SewnShell{}); }).find("no triangles"), std::string::npos);
    EXPECT_THROW(simulate(shell, {.pressure = -1}), InvalidInput);
    EXPECT_THROW(simulate(shell, {.solver = LinearSolver::LocalGlobal, .local_global_iterations = 0}), InvalidInput);
}

TEST(Simulate, CancelsAndRunsOnABackgroundThread) {
    const SewnShell shell = sphere_shell(40, 8);
    EXPECT_THROW(simulate(shell, {.progress = [](double) { return false; }}), OperationCancelled);
    std::vector<double> seen;
    auto job = std::async(std::launch::async, [&] {
        return simulate(shell, {.progress = [&](double f) {
                                    seen.push_back(f);
                                    return true;
                                }});
    });
    const SimulationResult r = job.get();
    EXPECT_TRUE(r.converged);
    ASSERT_FALSE(seen.empty());
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
}

// The deviation of a known shape: the design sphere scaled by 1.1 is 0.1 R from it everywhere
// (up to the chord sag), with 1.331 times its volume; a dent is found where it is.
// The local-global solver reports progress, ends at 1, and cancels through it too.
TEST(Simulate, LocalGlobalReportsProgressAndCancels) {
    const SewnShell shell = sphere_shell(40, 8);
    EXPECT_THROW(simulate(shell, {.solver = LinearSolver::LocalGlobal, .progress = [](double) { return false; }}),
                 OperationCancelled);
    std::vector<double> seen;
    const SimulationResult r = simulate(shell, {.solver = LinearSolver::LocalGlobal, .progress = [&](double f) {
                                                    seen.push_back(f);
                                                    return true;
                                                }});
    EXPECT_TRUE(r.converged);
    ASSERT_FALSE(seen.empty());
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    for (double f : seen) {
        EXPECT_GE(f, 0.0);
        EXPECT_LE(f, 1.0);
    }
}

TEST(Deviation, ScaledAndDentedSphere) {
    const double R = 50;
    const SewnShell shell = sphere_shell(R, 5);
    std::vector<Vec3> big;
    for (const Vec3& p : shell.positions) big.push_back(1.1 * p);
    const Deviation d = measure_deviation(shell, big);
    EXPECT_NEAR(d.volume_ratio, 1.331, 1e-9);
    for (double v : d.vertex_mm) EXPECT_NEAR(v, 0.1 * R, 0.01 * R);
    EXPECT_NEAR(d.hausdorff_mm, 0.1 * R, 0.01 * R);
    EXPECT_TRUE(d.worst_bulges_out);

    // A 10 mm dent around the +z pole (Gaussian, 12 mm wide).
    std::vector<Vec3> dented = shell.positions;
    for (Vec3& p : dented) {
        const double s = std::acos(std::clamp(p.z / R, -1.0, 1.0)) * R;
        p = (1 - 10 * std::exp(-s * s / (2 * 12.0 * 12.0)) / R) * p;
    }
    const Deviation e = measure_deviation(shell, dented);
    EXPECT_NEAR(e.hausdorff_mm, 10, 0.5);
    EXPECT_FALSE(e.worst_bulges_out);
    EXPECT_GT(e.worst_region_centre.z, 0.9 * R);
    EXPECT_GT(e.worst_region.size(), 3u);
    for (auto v : e.worst_region) EXPECT_GT(shell.positions[v].z, 0.7 * R);
}

// The suggestion names the place: thirds of the bounding box on each axis (y up, z to the viewer).
TEST(PreviewSuggestion, NamesThePlaceOnTheModel) {
    const Vec3 lo{-30, -30, -30}, hi{30, 30, 30};
    EXPECT_EQ(place_name({0, 0, 0}, lo, hi), "middle");
    EXPECT_EQ(place_name({0, 25, 29}, lo, hi), "top front");
    EXPECT_EQ(place_name({-25, -25, -25}, lo, hi), "bottom back left");
    EXPECT_EQ(place_name({21, 0, 0}, lo, hi), "right");
    // A unit-cube-like shell whose vertex 0 (top front) is 4 mm out: the suggestion says so.
    ObjectPreview pv;
    pv.object = "cube";
    pv.shell.positions = {{0, 30, 30}, {-30, -30, -30}, {30, -30, -30}, {30, 30, -30}};
    pv.result.deviation.vertex_mm = {4.0, 0.5, 0.5, 0.5};
    pv.result.deviation.worst_vertex = 0;
    pv.result.deviation.worst_region_centre = {0, 30, 30};
    pv.result.deviation.worst_bulges_out = true;
    pv.transform = Affine::translation({0, 10, 0});  // world: y 40, still the top
    const std::string s = deviation_suggestion(pv);
    EXPECT_NE(s.find("bulges out 4.0 mm at the top front"), std::string::npos) << s;
    EXPECT_EQ(s.find("(0, 40, 30)"), std::string::npos) << s;  // words, not raw coordinates
    EXPECT_EQ(s.find(" mm)"), std::string::npos) << s;
    EXPECT_NE(s.find("dart"), std::string::npos) << s;
    pv.result.deviation.worst_bulges_out = false;
    EXPECT_NE(deviation_suggestion(pv).find("sinks in 4.0 mm"), std::string::npos);
    EXPECT_NE(deviation_suggestion(pv).find("seam"), std::string::npos);
    // A part that stayed flat and slack (the teddy's felt ears: 3 % of their volume, unstretched)
    // needs no seam: the fabric is too stiff for its size. Stretched, it is the seams again.
    pv.result.deviation.volume_ratio = 0.03;
    pv.result.max_strain = 0.0;
    const std::string flat = deviation_suggestion(pv);
    EXPECT_NE(flat.find("stays flat, nowhere stretched"), std::string::npos) << flat;
    EXPECT_NE(flat.find("softer fabric"), std::string::npos) << flat;
    EXPECT_EQ(flat.find("add a seam"), std::string::npos) << flat;
    pv.result.max_strain = 0.05;
    EXPECT_NE(deviation_suggestion(pv).find("add a seam there"), std::string::npos);
}

// A solve that did not converge says which way it ended and how far off it was.
TEST(PreviewSuggestion, SaysWhyASolveDidNotConverge) {
    SimulationResult r;
    r.converged = true;
    EXPECT_EQ(convergence_note(r), "");
    r.converged = false;
    r.iterations = 300;
    r.residual = 0.021;
    const std::string cap = convergence_note(r);
    EXPECT_NE(cap.find("stopped after 300 steps"), std::string::npos) << cap;
    EXPECT_NE(cap.find("2.1 %"), std::string::npos) << cap;
    r.iterations = 41;
    EXPECT_NE(convergence_note(r).find("stalled after 41 steps"), std::string::npos) << convergence_note(r);
}

// The phases of simulate() (simulate_phases.h) on inputs whose results are arithmetic.
TEST(SimulatePhases, ForceScaleDampingProgressAndStepLimit) {
    using namespace simulate_detail;
    // Four rest triangles with legs 3 and 4 (area 6, edges 3 + 4 + 5) on 4 vertices: the pressure
    // force on a mean vertex is p · 24 / 4, the mean edge 4 mm.
    SewnShell shell;
    shell.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    shell.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    shell.rest.assign(4, {Vec2{0, 0}, Vec2{3, 0}, Vec2{0, 4}});
    const ForceScale f = force_scale(shell, 0.002, 5);
    EXPECT_DOUBLE_EQ(f.force_ref, 0.002 * 24 / 4);
    EXPECT_DOUBLE_EQ(f.mean_edge, 4);
    // Without pressure: the membrane force of a 0.1 % strain on the mean edge, 1e-3 · k · 4.
    EXPECT_DOUBLE_EQ(force_scale(shell, 0, 5).force_ref, 1e-3 * 5 * 4);

    // The damping starts at 1e-6 of the mean |diagonal| (here (2 + 4 + 6) / 3 = 4), floor 1e-10 of it.
    Eigen::SparseMatrix<double> h(3, 3);
    h.insert(0, 0) = 2;
    h.insert(1, 1) = -4;
    h.insert(2, 2) = 6;
    h.insert(0, 1) = 100;  // off the diagonal: not counted
    const Damping d = initial_damping(h);
    EXPECT_DOUBLE_EQ(d.start, 4e-6);
    EXPECT_DOUBLE_EQ(d.floor, 4e-10);

    // Progress on a log scale from residual0 = 100 to the tolerance 0.01: at 1 halfway, at the
    // start 0 (or the iteration count's share), never past 0.99 before the end.
    EXPECT_NEAR(progress_fraction(100, 1, 0.01, 0, 300), 0.5, 1e-12);
    EXPECT_NEAR(progress_fraction(100, 100, 0.01, 30, 300), 0.1, 1e-12);
    EXPECT_EQ(progress_fraction(100, 0.001, 0.01, 0, 300), 0.99);

    // Step limits: the whole step scaled so no vertex moves more than max_step (10), then each
    // vertex capped at the mean edge (1) when that still goes downhill.
    Eigen::VectorXd step(6), g(6);
    step << 20, 0, 0, 0, 0.5, 0;  // vertex 0 would move 20, vertex 1 0.5
    g << -1, 0, 0, 0, -1, 0;
    limit_step(step, g, 10, 1);
    EXPECT_DOUBLE_EQ(step.segment<3>(0).norm(), 1.0);   // 20 → 10 (max_step) → 1 (mean edge)
    EXPECT_DOUBLE_EQ(step.segment<3>(3).norm(), 0.25);  // 0.5 scaled with the whole step
    EXPECT_DOUBLE_EQ(max_vertex_norm(step), 1.0);
    // When the capped step would go uphill, the uncapped (but max_step-scaled) one is kept.
    Eigen::VectorXd up(6), gu(6);
    up << 20, 0, 0, 0, 0.5, 0;
    gu << -0.01, 0, 0, 0, 1, 0;  // the long move is what makes the step go downhill
    limit_step(up, gu, 10, 1);
    EXPECT_DOUBLE_EQ(up.segment<3>(0).norm(), 10.0);

    // The normal of a triangle: (b − a) × (c − a).
    Eigen::VectorXd x(9);
    x << 0, 0, 0, 2, 0, 0, 0, 3, 0;
    EXPECT_EQ(normal_of(x, {0, 1, 2}), Eigen::Vector3d(0, 0, 6));
}

// The line search on a real energy: from the design of a pressurised sphere the Newton
// direction's full step (or a shortened one) is accepted, lowering the energy (Armijo).
TEST(SimulatePhases, LineSearchAcceptsADescentStepAndLowersTheEnergy) {
    using namespace simulate_detail;
    const Mesh ball = make_primitive(PrimitiveShape::Sphere, {}, {60, 60, 60}, {.edge_mm = 8});
    const SewnShell shell = test::isometric_shell(ball);
    const Fabric fabric = fabric_preset(FabricPreset::Felt);
    const ShellEnergy energy(shell.positions.size(), shell.triangles, shell.rest, fabric, kFirmPressure);
    Eigen::VectorXd x(3 * static_cast<Eigen::Index>(shell.positions.size()));
    for (std::size_t i = 0; i < shell.positions.size(); ++i)
        x.segment<3>(3 * static_cast<Eigen::Index>(i)) << shell.positions[i].x, shell.positions[i].y, shell.positions[i].z;
    Eigen::VectorXd g;
    double e = energy.gradient(x, g);
    const double e0 = e;
    std::vector<Eigen::Vector3d> normals;
    for (const auto& t : shell.triangles) normals.push_back(normal_of(x, t));
    // Steepest descent, one mean edge at the most: a descent direction (g · d < 0).
    Eigen::VectorXd d = -g;
    const ForceScale scale = force_scale(shell, kFirmPressure, fabric.stretch_stiffness);
    d *= 0.1 * scale.mean_edge / max_vertex_norm(d);
    const double gd = g.dot(d);
    ASSERT_LT(gd, 0);
    Eigen::VectorXd xt, gt;
    SolveStats stats;
    const Eigen::VectorXd before = x;
    const LineSearchResult r = line_search(energy, shell.triangles, normals, d, gd, 0, x, g, e, xt, gt, stats);
    ASSERT_TRUE(r.accepted);
    EXPECT_LE(e, e0 + 1e-4 * r.alpha * gd);  // Armijo
    EXPECT_LT(e, e0);
    EXPECT_LT((x - (before + r.alpha * d)).norm(), 1e-12 * before.norm());
    EXPECT_GE(stats.energy_evaluations, 1);
}
