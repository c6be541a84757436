// Smoothness operation targets (issue 5), on a ~100k-triangle input built from spot.obj (refined
// twice to 93,696 faces, with radial noise of 0.01% of the diagonal) and on generated tori:
//   simplify 100k → 10k faces  ≤ 150 ms, two-sided distance ≤ 0.2% of the bounding-box diagonal
//   smooth, 10 iterations on 100k vertices  ≤ 40 ms
//   refine 100k → 400k faces  ≤ 150 ms
// Each timed call is the whole public function (arrays out of the Mesh, the work, the Mesh back).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "../tests/core/ops_test_support.h"
#include "core/ops/refine.h"
#include "core/ops/simplify.h"
#include "core/ops/smooth.h"

using namespace easytoy;

namespace {

const Mesh& noisy_spot() {
    static const Mesh m = [] {
        Mesh s = test::spot();
        refine(s);
        refine(s);
        test::radial_noise(s, 1e-4 * test::diagonal(s), 5);
        return s;
    }();
    return m;
}

// A closed torus of nu × nv vertices (2·nu·nv faces), radii 60 and 25 mm, with a little noise.
Mesh torus(int nu, int nv, double noise) {
    TriangleSoup s;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double a = 2 * std::numbers::pi * i / nu, b = 2 * std::numbers::pi * j / nv;
            s.vertices.push_back({(60 + 25 * std::cos(b)) * std::cos(a), 25 * std::sin(b), (60 + 25 * std::cos(b)) * std::sin(a)});
        }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            s.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
            s.triangles.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
        }
    Mesh m = Mesh::from_soup(s);
    // Noise along the tube's normal.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-noise, noise);
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        const Vec3 c = 60 * normalized(Vec3{p.x, 0, p.z});
        m.set_position(v, p + u(rng) * normalized(p - c));
    }
    return m;
}

const Mesh& torus_100k_faces() {
    static const Mesh m = torus(250, 200, 0.02);  // 50,000 vertices, 100,000 faces
    return m;
}
const Mesh& torus_100k_vertices() {
    static const Mesh m = torus(400, 250, 0.02);  // 100,000 vertices, 200,000 faces
    return m;
}

void run_simplify(benchmark::State& state, const Mesh& input) {
    Mesh out;
    for (auto _ : state) {
        state.PauseTiming();
        Mesh m = input;
        state.ResumeTiming();
        simplify(m, {}, {.target_faces = 10000});
        benchmark::DoNotOptimize(m);
        state.PauseTiming();
        out = std::move(m);
        state.ResumeTiming();
    }
    const test::Distance d = test::two_sided(input, out, 1);
    state.counters["faces_in"] = static_cast<double>(input.num_faces());
    state.counters["faces_out"] = static_cast<double>(out.num_faces());
    state.counters["hausdorff_pct_diag"] = 100 * d.max / test::diagonal(input);
    state.counters["mean_pct_diag"] = 100 * d.mean / test::diagonal(input);
}

void run_smooth(benchmark::State& state, const Mesh& input, SmoothOptions o) {
    Mesh m = input;
    for (auto _ : state) {
        smooth(m, {}, o);  // in place: repeated smoothing costs the same per call
        benchmark::DoNotOptimize(m);
    }
    state.counters["vertices"] = static_cast<double>(input.num_vertices());
}

void run_refine(benchmark::State& state, const Mesh& input, bool loop) {
    std::size_t faces = 0;
    for (auto _ : state) {
        state.PauseTiming();
        Mesh m = input;
        state.ResumeTiming();
        refine(m, {}, {.loop_positions = loop});
        benchmark::DoNotOptimize(m);
        state.PauseTiming();
        faces = m.num_faces();
        m = Mesh{};
        state.ResumeTiming();
    }
    state.counters["faces_in"] = static_cast<double>(input.num_faces());
    state.counters["faces_out"] = static_cast<double>(faces);
}

}  // namespace

static void BM_SimplifySpot94kTo10k(benchmark::State& s) { run_simplify(s, noisy_spot()); }
BENCHMARK(BM_SimplifySpot94kTo10k)->Unit(benchmark::kMillisecond)->MinTime(2);
static void BM_SimplifyTorus100kTo10k(benchmark::State& s) { run_simplify(s, torus_100k_faces()); }
BENCHMARK(BM_SimplifyTorus100kTo10k)->Unit(benchmark::kMillisecond)->MinTime(2);

static void BM_Smooth10Iterations100kVertices(benchmark::State& s) { run_smooth(s, torus_100k_vertices(), {}); }
BENCHMARK(BM_Smooth10Iterations100kVertices)->Unit(benchmark::kMillisecond)->MinTime(2);
static void BM_Smooth10IterationsTangential100kVertices(benchmark::State& s) {
    run_smooth(s, torus_100k_vertices(), {.tangential = true});
}
BENCHMARK(BM_Smooth10IterationsTangential100kVertices)->Unit(benchmark::kMillisecond)->MinTime(2);
static void BM_Smooth10IterationsSpot47kVertices(benchmark::State& s) { run_smooth(s, noisy_spot(), {}); }
BENCHMARK(BM_Smooth10IterationsSpot47kVertices)->Unit(benchmark::kMillisecond)->MinTime(2);

static void BM_RefineSpot94kTo375k(benchmark::State& s) { run_refine(s, noisy_spot(), false); }
BENCHMARK(BM_RefineSpot94kTo375k)->Unit(benchmark::kMillisecond)->MinTime(2);
static void BM_RefineTorus100kTo400k(benchmark::State& s) { run_refine(s, torus_100k_faces(), false); }
BENCHMARK(BM_RefineTorus100kTo400k)->Unit(benchmark::kMillisecond)->MinTime(2);
static void BM_RefineLoopTorus100kTo400k(benchmark::State& s) { run_refine(s, torus_100k_faces(), true); }
BENCHMARK(BM_RefineLoopTorus100kTo400k)->Unit(benchmark::kMillisecond)->MinTime(2);

BENCHMARK_MAIN();
