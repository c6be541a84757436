// Stuffed-toy preview target (issue 11): a 10k-triangle toy converges (residual force below 1e-4
// of the pressure force) in ≤ 2 s. The toy is spot.obj (the cow) refined, simplified to 10,000
// triangles and tangentially smoothed, scaled to 150 mm, sewn from its own triangles laid flat, felt, stuffed firm.
// Each timed call is the whole simulate() (validation, solve, deviation measures).
#include <benchmark/benchmark.h>

#include "../tests/core/ops_test_support.h"
#include "../tests/core/simulate_support.h"
#include "core/ops/refine.h"
#include "core/ops/simplify.h"
#include "core/ops/smooth.h"
#include "core/pattern/simulate.h"

using namespace easytoy;

namespace {

const SewnShell& spot_toy() {
    static const SewnShell s = [] {
        Mesh m = test::spot();
        refine(m);
        simplify(m, {}, {.target_faces = 10000});
        // Tangential smoothing evens the simplified triangles (no slivers a pattern would not have).
        smooth(m, {}, {.iterations = 5, .tangential = true});
        const double scale = 150 / test::diagonal(m);
        m.transform(Affine::scaling({scale, scale, scale}));
        return test::isometric_shell(m);
    }();
    return s;
}

void run(benchmark::State& state, FabricPreset preset, std::size_t direct_vertices = SimulateOptions{}.direct_solver_vertices,
         LinearSolver solver = SimulateOptions{}.solver) {
    const SewnShell& shell = spot_toy();
    SimulationResult r;
    for (auto _ : state) {
        r = simulate(shell, {.fabric = fabric_preset(preset),
                             .pressure = stuffing_pressure(1),
                             .direct_solver_vertices = direct_vertices,
                             .solver = solver});
        benchmark::DoNotOptimize(r);
    }
    state.counters["triangles"] = static_cast<double>(shell.triangles.size());
    state.counters["iterations"] = r.iterations;
    state.counters["residual"] = r.residual;
    state.counters["converged"] = r.converged;
    state.counters["hausdorff_mm"] = r.deviation.hausdorff_mm;
    state.counters["volume_ratio"] = r.deviation.volume_ratio;
    state.counters["factorizations"] = r.stats.factorizations;
    state.counters["factor_s"] = r.stats.factor_s;
    state.counters["assemble_s"] = r.stats.assemble_s;
    state.counters["line_search_s"] = r.stats.line_search_s;
    state.counters["solve_total_s"] = r.stats.solve_total_s;
}

void BM_SimulateToy10kFelt(benchmark::State& state) { run(state, FabricPreset::Felt); }
void BM_SimulateToy10kFleece(benchmark::State& state) { run(state, FabricPreset::Fleece); }
// The same with inexact Newton steps (IC-preconditioned CG), for comparison.
void BM_SimulateToy10kFeltPCG(benchmark::State& state) { run(state, FabricPreset::Felt, 0); }
// And with SuiteSparse CHOLMOD's supernodal factorisation (issue 20's solver comparison).
void BM_SimulateToy10kFeltCholmod(benchmark::State& state) {
    run(state, FabricPreset::Felt, SimulateOptions{}.direct_solver_vertices, LinearSolver::CholmodSupernodal);
}

void BM_SimulateToy10kFeltLocalGlobal(benchmark::State& state) {
    run(state, FabricPreset::Felt, SimulateOptions{}.direct_solver_vertices, LinearSolver::LocalGlobal);
}

// Paulsen's Mylar balloon (issue 20's accuracy target: width 2a/K = 1.5255 a, thickness
// 2aJ/K = 0.9139 a within 2 %) from two discs of radius a = 100 mm in range(0) rings, at the
// default fabric and firmness (felt, 0.8), with felt's bending stiffness (range(1) = 0), a
// film's (0.01 N·mm, range(1) = 1), or a film's and 10× felt's stretch stiffness (range(1) = 2:
// towards Paulsen's inextensible sheet), by range(2)'s solver. Counters: the width's and
// thickness's error in %, the largest and the mean principal strain, and the mean strain of the
// triangles at the top pole (where an inextensible balloon's meridian tension grows without bound).
void BM_MylarBalloon(benchmark::State& state) {
    const double a = 100, K = 1.31103, J = 0.59907;
    const SewnShell shell = test::mylar_balloon(a, static_cast<int>(state.range(0)));
    Fabric fabric = fabric_preset(FabricPreset::Felt);
    if (state.range(1) >= 1) fabric.bending_stiffness = 0.01;
    if (state.range(1) == 2) fabric.stretch_stiffness *= 10;
    const auto solver = static_cast<LinearSolver>(state.range(2));
    state.SetLabel(solver == LinearSolver::LocalGlobal ? "local-global" : "SimplicialLDLT");
    SimulationResult r;
    for (auto _ : state) {
        r = simulate(shell, {.fabric = fabric, .pressure = stuffing_pressure(0.8), .solver = solver});
        benchmark::DoNotOptimize(r);
    }
    double width = 0, zmin = 0, zmax = 0;
    for (const Vec3& p : r.positions) {
        width = std::max(width, 2 * std::hypot(p.x, p.y));
        zmin = std::min(zmin, p.z);
        zmax = std::max(zmax, p.z);
    }
    // The mean of each triangle's larger principal stretch − 1 (the meridian's strain).
    double strain = 0, pole = 0;
    int at_pole = 0;
    for (std::size_t t = 0; t < shell.triangles.size(); ++t) {
        const auto& tri = shell.triangles[t];
        const auto& rest = shell.rest[t];
        // F = D Dm⁻¹ with D the 3D edges, Dm the rest edges: σ₁² the largest eigenvalue of FᵀF.
        const Vec3 e1 = r.positions[tri[1]] - r.positions[tri[0]], e2 = r.positions[tri[2]] - r.positions[tri[0]];
        const Vec2 r1 = rest[1] - rest[0], r2 = rest[2] - rest[0];
        const double det = r1.x * r2.y - r2.x * r1.y;
        const double i00 = r2.y / det, i01 = -r2.x / det, i10 = -r1.y / det, i11 = r1.x / det;
        const Vec3 f0 = e1 * i00 + e2 * i10, f1 = e1 * i01 + e2 * i11;
        const double A = dot(f0, f0), C = dot(f1, f1), B = dot(f0, f1);
        const double e = std::sqrt(0.5 * (A + C) + std::hypot(0.5 * (A - C), B)) - 1;
        strain += e;
        if (tri[0] == 0 || tri[1] == 0 || tri[2] == 0) pole += e, ++at_pole;  // vertex 0: the top disc's centre
    }
    state.counters["pole_strain_pct"] = 100 * pole / std::max(1, at_pole);
    state.counters["width_err_pct"] = 100 * (width / a / (2 / K) - 1);
    state.counters["thickness_err_pct"] = 100 * ((zmax - zmin) / a / (2 * J / K) - 1);
    state.counters["max_strain_pct"] = 100 * r.max_strain;
    state.counters["mean_strain_pct"] = 100 * strain / static_cast<double>(shell.triangles.size());
    state.counters["iterations"] = r.iterations;
    state.counters["converged"] = r.converged;
    state.counters["triangles"] = static_cast<double>(shell.triangles.size());
    state.counters["solve_s"] = r.stats.solve_total_s;
}

}  // namespace

BENCHMARK(BM_MylarBalloon)
    ->Args({12, 0, static_cast<int>(LinearSolver::SimplicialLDLT)})
    ->Args({24, 0, static_cast<int>(LinearSolver::SimplicialLDLT)})
    ->Args({48, 0, static_cast<int>(LinearSolver::SimplicialLDLT)})
    ->Args({12, 1, static_cast<int>(LinearSolver::SimplicialLDLT)})
    ->Args({24, 1, static_cast<int>(LinearSolver::SimplicialLDLT)})
    ->Args({24, 2, static_cast<int>(LinearSolver::SimplicialLDLT)})
    ->Args({24, 0, static_cast<int>(LinearSolver::LocalGlobal)})
    ->Args({24, 1, static_cast<int>(LinearSolver::LocalGlobal)})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_SimulateToy10kFeltLocalGlobal)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFelt)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFleece)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFeltPCG)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFeltCholmod)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
