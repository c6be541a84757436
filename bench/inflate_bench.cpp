// Inflation targets (issue 4): a 100 mm curve at the default resolution (about 10k triangles)
// inflates in ≤ 30 ms; changing r reshapes it in ≤ 5 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/model/inflate.h"

using namespace easytoy;

namespace {
InflateRegion disc(double diameter) {
    InflateRegion r;
    for (int i = 0; i < 720; ++i) {
        const double a = 2 * std::numbers::pi * i / 720;
        r.outer.push_back({0.5 * diameter * std::cos(a), 0.5 * diameter * std::sin(a)});
    }
    return r;
}
}  // namespace

static void BM_Inflate100mmCurve(benchmark::State& state) {
    const InflateRegion region = disc(100);
    std::size_t faces = 0;
    for (auto _ : state) {
        Mesh m = inflate(region);
        faces = m.num_faces();
        benchmark::DoNotOptimize(m);
    }
    state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_Inflate100mmCurve)->Unit(benchmark::kMillisecond);

// The draft the sketch tool shows while a control point is dragged (InflateOptions::draft: the
// silhouette band not remeshed); the full inflation runs once, on release.
static void BM_Inflate100mmCurveDraft(benchmark::State& state) {
    const InflateRegion region = disc(100);
    std::size_t faces = 0;
    for (auto _ : state) {
        Mesh m = inflate(region, {.draft = true});
        faces = m.num_faces();
        benchmark::DoNotOptimize(m);
    }
    state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_Inflate100mmCurveDraft)->Unit(benchmark::kMillisecond);

static void BM_ChangeThickness(benchmark::State& state) {
    Mesh m = inflate(disc(100));
    double r = 1.0;
    for (auto _ : state) {
        const double next = r == 1.0 ? 0.5 : 1.0;
        rescale_thickness(m, r, next);
        r = next;
        benchmark::DoNotOptimize(m);
    }
    state.counters["faces"] = static_cast<double>(m.num_faces());
}
BENCHMARK(BM_ChangeThickness)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
