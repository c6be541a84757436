// Stuffed preview of the sample toy (issue 20): examples/teddy.json replayed without its exports
// (modelling, paint, seams and patterns), then build_preview — the simulation mesh made
// from the pieces (pattern/sim_mesh), every object sewn and stuffed — for felt, fleece and minky
// at the default firmness. Target: at most 2 s wall time each; the rough first result (about 400
// triangles an object) within 0.5 s. Counters: the simulation mesh's
// triangles over all objects, the most Newton iterations of any object, and how many objects
// converged of how many.
#include <benchmark/benchmark.h>


#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/util/parallel.h"
#include "teddy_support.h"

using namespace easytoy;

namespace {

const PatternSet& teddy_patterns() {
    static const PatternSet set = [] {
        Document doc;
        bench::replay_teddy(doc, bench::TeddySteps::AllButExports);
        return build_patterns(doc);
    }();
    return set;
}

void run(benchmark::State& state, const char* fabric, double per_object = kPreviewTriangles,
         LinearSolver solver = SimulateOptions{}.solver) {
    const PatternSet& set = teddy_patterns();
    StuffedPreview p;
    for (auto _ : state) {
        p = build_preview(set, fabric, 0.8, {}, per_object, solver);
        benchmark::DoNotOptimize(p.objects);
    }
    double triangles = 0, converged = 0, iterations = 0;
    for (const ObjectPreview& o : p.objects) {
        triangles += static_cast<double>(o.shell.triangles.size());
        converged += o.result.converged;
        iterations = std::max(iterations, static_cast<double>(o.result.iterations));
    }
    state.counters["triangles"] = triangles;
    state.counters["max_iterations"] = iterations;
    state.counters["converged"] = converged;
    state.counters["objects"] = static_cast<double>(p.objects.size());
}

void BM_PreviewTeddyFelt(benchmark::State& state) { run(state, "felt"); }
void BM_PreviewTeddyFleece(benchmark::State& state) { run(state, "fleece"); }
void BM_PreviewTeddyMinky(benchmark::State& state) { run(state, "minky"); }
// The window's first, rough result (issue 20: "a first coarse result is shown within 0.5 s").
void BM_PreviewTeddyRoughFelt(benchmark::State& state) { run(state, "felt", kRoughPreviewTriangles); }
BENCHMARK(BM_PreviewTeddyRoughFelt)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_PreviewTeddyFelt)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_PreviewTeddyFleece)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_PreviewTeddyMinky)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// One core against two (issue 25: "the preview's assembly"): build_preview sews and stuffs each
// object as a job of its own (util/parallel.h parallel_for), the teddy's body on one core while
// its head, muzzle and ears go on the other.
void BM_PreviewTeddyFeltOneCore(benchmark::State& state) {
    set_parallel_threads(1);
    run(state, "felt");
    set_parallel_threads(0);
}
void BM_PreviewTeddyFeltTwoCores(benchmark::State& state) {
    set_parallel_threads(2);
    run(state, "felt");
    set_parallel_threads(0);
}
BENCHMARK(BM_PreviewTeddyFeltOneCore)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();
BENCHMARK(BM_PreviewTeddyFeltTwoCores)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

// The solver comparison of issue 20: the same previews with each linear solver of the Newton steps.
void BM_PreviewTeddySolver(benchmark::State& state) {
    static const char* fabrics[] = {"felt", "fleece", "minky"};
    const auto solver = static_cast<LinearSolver>(state.range(0));
    const char* name = solver == LinearSolver::CholmodSupernodal ? " CHOLMOD supernodal"
                       : solver == LinearSolver::LocalGlobal     ? " local-global"
                                                                 : " SimplicialLDLT";
    state.SetLabel(std::string(fabrics[state.range(1)]) + name);
    run(state, fabrics[state.range(1)], kPreviewTriangles, solver);
}
BENCHMARK(BM_PreviewTeddySolver)
    ->ArgsProduct({{static_cast<int>(LinearSolver::SimplicialLDLT), static_cast<int>(LinearSolver::CholmodSupernodal),
                    static_cast<int>(LinearSolver::LocalGlobal)},
                   {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
