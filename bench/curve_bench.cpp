// Benchmarks of src/core/curve. Targets (issue 4): a 2,000-sample stroke becomes a curve in
// <= 1 ms; a knot insertion or removal takes <= 50 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/curve/bspline.h"
#include "core/curve/fit.h"
#include "core/curve/knots.h"

using namespace easytoy;

namespace {

// A hand-drawn-like blob: three lobes, uneven mouse spacing, Gaussian jitter of 0.25 mm.
std::vector<Vec2> blob_stroke(int n, double turns = 1.0) {
    std::mt19937 rng(1234);
    std::normal_distribution<double> jitter(0.0, 0.25);
    std::uniform_real_distribution<double> speed(0.3, 1.7);
    std::vector<double> t{0.0};
    for (int i = 1; i < n; ++i) t.push_back(t.back() + speed(rng));
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * turns * t[i] / (t.back() + 1.0);
        const double r = 50 * (1 + 0.25 * std::sin(3 * a));
        p.push_back({r * std::cos(a) + jitter(rng), r * std::sin(a) + jitter(rng)});
    }
    return p;
}

void BM_FitClosedStroke2000(benchmark::State& state) {
    const auto stroke = blob_stroke(2000);
    int points = 0;
    for (auto _ : state) {
        BSplineCurve c = fit_stroke(stroke, true);
        points = c.control_point_count();
        benchmark::DoNotOptimize(c);
    }
    state.counters["control_points"] = points;
}
BENCHMARK(BM_FitClosedStroke2000)->Unit(benchmark::kMicrosecond);

void BM_FitOpenStroke2000(benchmark::State& state) {
    const auto stroke = blob_stroke(2000, 0.8);
    int points = 0;
    for (auto _ : state) {
        BSplineCurve c = fit_stroke(stroke, false);
        points = c.control_point_count();
        benchmark::DoNotOptimize(c);
    }
    state.counters["control_points"] = points;
}
BENCHMARK(BM_FitOpenStroke2000)->Unit(benchmark::kMicrosecond);

// A closed stroke that overshoots its start (the common case of a crossing to resolve).
void BM_FitOvershootingStroke2000(benchmark::State& state) {
    const auto stroke = blob_stroke(2000, 1.08);
    for (auto _ : state) benchmark::DoNotOptimize(fit_stroke(stroke, true));
}
BENCHMARK(BM_FitOvershootingStroke2000)->Unit(benchmark::kMicrosecond);

void BM_InsertKnot(benchmark::State& state) {
    const BSplineCurve base = fit_stroke(blob_stroke(2000), state.range(0) != 0);
    BSplineCurve c = base;
    for (auto _ : state) {
        // Re-copy outside the timing only every so often would skew; the copy is part of an edit.
        c = base;
        benchmark::DoNotOptimize(insert_knot(c, 0.4321));
    }
    state.counters["control_points"] = base.control_point_count();
}
BENCHMARK(BM_InsertKnot)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_RemoveControlPoint(benchmark::State& state) {
    const BSplineCurve base = fit_stroke(blob_stroke(2000), state.range(0) != 0);
    BSplineCurve c = base;
    for (auto _ : state) {
        c = base;
        benchmark::DoNotOptimize(remove_control_point(c, 5));
    }
    state.counters["control_points"] = base.control_point_count();
}
BENCHMARK(BM_RemoveControlPoint)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_MoveControlPoint(benchmark::State& state) {
    BSplineCurve c = fit_stroke(blob_stroke(2000), true);
    double d = 0;
    for (auto _ : state) {
        d += 1e-3;
        c.move_control_point(3, {d, d});
    }
}
BENCHMARK(BM_MoveControlPoint);

void BM_ClosestPoint(benchmark::State& state) {
    const BSplineCurve c = fit_stroke(blob_stroke(2000), true);
    for (auto _ : state) benchmark::DoNotOptimize(c.closest_point({12.5, 33.0}));
}
BENCHMARK(BM_ClosestPoint)->Unit(benchmark::kMicrosecond);

void BM_PolylineForDrawing(benchmark::State& state) {
    const BSplineCurve c = fit_stroke(blob_stroke(2000), true);
    for (auto _ : state) benchmark::DoNotOptimize(c.polyline(0.05));
}
BENCHMARK(BM_PolylineForDrawing)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
