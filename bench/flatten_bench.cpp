// Flattening targets (issue 9), on a sphere of radius 100 mm cut into 6 gores along meridians,
// 22,912 faces a gore (tests/core/pattern_test_support.h):
//   mean edge strain <= 1.3 %, both sides of every seam within 0.3 %, <= 100 ms a gore.
// BM_FlattenSixGores times flatten_patches on all six (the seam-equalising entry point) and
// reports the time per gore; BM_FlattenGorePlain is one gore of plain ARAP (LSCM start), and
// BM_FlattenGoreKeep3DLength one gore whose sides keep their 3D lengths (springs, ratio 1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "../tests/core/pattern_test_support.h"
#include "core/pattern/flatten.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout_check.h"

using namespace easytoy;

namespace {

const std::vector<Patch>& six_gores() {
    static const std::vector<Patch> g = [] {
        std::vector<Patch> v;
        for (int k = 0; k < 6; ++k) v.push_back(test::sixth_gore(k));
        return v;
    }();
    return g;
}

void report(benchmark::State& state, const std::vector<Patch>& patches, const std::vector<FlatPatch>& flat) {
    double mean = 0, seam = 0;
    for (std::size_t k = 0; k < flat.size(); ++k) {
        mean = std::max(mean, flat[k].mean_edge_strain);
        for (int s : {0, 1}) {
            const int id = patches[k].boundary_seam[0].empty() ? s : (s == 0 ? static_cast<int>(k) : static_cast<int>(k + 1) % 6);
            const auto [l3, l2] = test::seam_lengths(patches[k], flat[k].uv, id);
            if (l3 > 0) seam = std::max(seam, std::abs(l2 / l3 - 1));
        }
    }
    state.counters["faces_per_gore"] = static_cast<double>(patches[0].triangles.size());
    state.counters["mean_strain_pct"] = 100 * mean;
    state.counters["seam_vs_3d_pct"] = 100 * seam;
}

}  // namespace

static void BM_FlattenSixGores(benchmark::State& state) {
    std::vector<FlatPatch> flat;
    for (auto _ : state) {
        flat = flatten_patches(six_gores());
        benchmark::DoNotOptimize(flat);
    }
    report(state, six_gores(), flat);
    // Worst disagreement between the two sides of a seam.
    double sides = 0;
    for (int s = 0; s < 6; ++s) {
        const double a = test::seam_lengths(six_gores()[s], flat[s].uv, s).second;
        const double b = test::seam_lengths(six_gores()[(s + 5) % 6], flat[(s + 5) % 6].uv, s).second;
        sides = std::max(sides, std::abs(a / b - 1));
    }
    state.counters["seam_sides_pct"] = 100 * sides;
}
BENCHMARK(BM_FlattenSixGores)->Unit(benchmark::kMillisecond)->MinTime(2);

static void BM_FlattenGorePlain(benchmark::State& state) {
    FlattenOptions o;
    o.keep_seam_lengths = false;
    FlatPatch f;
    for (auto _ : state) {
        f = flatten(six_gores()[0], o);
        benchmark::DoNotOptimize(f);
    }
    report(state, {six_gores()[0]}, {f});
    state.counters["iterations"] = f.iterations;
}
BENCHMARK(BM_FlattenGorePlain)->Unit(benchmark::kMillisecond)->MinTime(2);

static void BM_FlattenGoreKeep3DLength(benchmark::State& state) {
    FlatPatch f;
    for (auto _ : state) {
        f = flatten(six_gores()[0]);
        benchmark::DoNotOptimize(f);
    }
    report(state, {six_gores()[0]}, {f});
    state.counters["iterations"] = f.iterations;
}
BENCHMARK(BM_FlattenGoreKeep3DLength)->Unit(benchmark::kMillisecond)->MinTime(1);

BENCHMARK_MAIN();
