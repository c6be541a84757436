// The strain map (pattern/strain.h, issue 25: "use both cores where the work splits"): the
// per-face strain of a flat piece and its heat colours, what the window shows on the pieces and
// the model after every flattening. The piece: a sixth of a sphere of radius 100 mm, 235 bands ×
// 64 segments = 29,952 triangles (the ~30k-face toy of the issue), laid flat once by flatten().
// OneCore and TwoCores run the same with set_parallel_threads(1) and (2).
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <numbers>

#include "../tests/core/pattern_test_support.h"
#include "core/pattern/flatten.h"
#include "core/pattern/strain.h"
#include "core/util/parallel.h"

using namespace easytoy;

namespace {

struct Piece {
    Patch patch;
    FlatPatch flat;
};

const Piece& piece30k() {
    static const Piece p = [] {
        Piece out;
        out.patch = test::sphere_gore(100, 0, std::numbers::pi / 3, 235, 64);
        out.flat = flatten(out.patch);
        return out;
    }();
    return p;
}

// measure_strain (face strains, mean and max edge strain) then strain_heat (the colours), with
// each phase's mean time as a counter, and process_cpu_ms: the CPU time of all the threads (the
// CPU column is the calling thread's).
void strain_map(benchmark::State& state, unsigned threads) {
    const Piece& p = piece30k();
    FlatPatch flat = p.flat;
    set_parallel_threads(threads);
    using Clock = std::chrono::steady_clock;
    double measure_ms = 0, heat_ms = 0;
    std::size_t n = 0;
    const std::clock_t cpu0 = std::clock();  // the process's CPU time: both threads
    for (auto _ : state) {
        const auto t0 = Clock::now();
        measure_strain(p.patch, flat);
        const auto t1 = Clock::now();
        std::vector<float> heat = strain_heat(flat);
        const auto t2 = Clock::now();
        benchmark::DoNotOptimize(heat.data());
        measure_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
        heat_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
        ++n;
    }
    const double process_cpu_ms = 1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / static_cast<double>(n);
    set_parallel_threads(0);
    state.counters["faces"] = static_cast<double>(p.patch.triangles.size());
    state.counters["measure_ms"] = measure_ms / static_cast<double>(n);
    state.counters["heat_ms"] = heat_ms / static_cast<double>(n);
    state.counters["process_cpu_ms"] = process_cpu_ms;
    state.counters["mean_strain_pct"] = 100 * flat.mean_edge_strain;
}

}  // namespace

static void BM_StrainMap30kOneCore(benchmark::State& state) { strain_map(state, 1); }
BENCHMARK(BM_StrainMap30kOneCore)->Unit(benchmark::kMillisecond)->MinTime(1);
static void BM_StrainMap30kTwoCores(benchmark::State& state) { strain_map(state, 2); }
BENCHMARK(BM_StrainMap30kTwoCores)->Unit(benchmark::kMillisecond)->MinTime(1);

BENCHMARK_MAIN();
