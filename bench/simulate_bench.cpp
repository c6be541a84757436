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

}  // namespace

BENCHMARK(BM_SimulateToy10kFelt)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFleece)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFeltPCG)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimulateToy10kFeltCholmod)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
