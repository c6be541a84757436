// Boolean targets (issue 6): two 20k-triangle parts merge in ≤ 120 ms, two 130k-triangle parts in
// ≤ 0.5 s. The parts are two spheres of 60 mm crossing each other (a head on a body), remeshed to
// the triangle count; the merge includes the input checks and the default blend. The parts of
// the merge are timed separately too, to see where the time goes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "core/mesh/validate.h"
#include "core/model/primitive.h"
#include "core/ops/boolean.h"
#include "core/ops/cut.h"
#include "core/ops/symmetrize.h"

using namespace easytoy;

namespace {

// A sphere of 60 mm with about `faces` triangles: faces ≈ area / (0.433 edge²).
Mesh sphere(Vec3 centre, double faces) {
    const double area = std::acos(-1.0) * 60 * 60;
    PrimitiveOptions o;
    o.edge_mm = std::sqrt(area / (0.433 * faces));
    return make_primitive(PrimitiveShape::Sphere, centre, {60, 60, 60}, o);
}

struct Pair {
    Mesh a, b;
};

const Pair& parts(int thousand_faces) {
    static std::map<int, Pair> cache;
    auto it = cache.find(thousand_faces);
    if (it == cache.end())
        it = cache.emplace(thousand_faces, Pair{sphere({0, 0, 0}, thousand_faces * 1000.0),
                                                sphere({17, 41, 9}, thousand_faces * 1000.0)})
                 .first;
    return it->second;
}

void merge_bench(benchmark::State& state, bool blend) {
    const Pair& p = parts(static_cast<int>(state.range(0)));
    MergeOptions o;
    o.blend = blend;
    std::size_t faces = 0;
    for (auto _ : state) {
        MergeResult r = merge(p.a, p.b, o);
        faces = r.mesh.num_faces();
        benchmark::DoNotOptimize(r);
    }
    state.counters["faces_a"] = static_cast<double>(p.a.num_faces());
    state.counters["faces_b"] = static_cast<double>(p.b.num_faces());
    state.counters["faces_out"] = static_cast<double>(faces);
}

}  // namespace

static void BM_Merge(benchmark::State& state) { merge_bench(state, true); }
BENCHMARK(BM_Merge)->Arg(20)->Arg(130)->Unit(benchmark::kMillisecond);

static void BM_MergeSharp(benchmark::State& state) { merge_bench(state, false); }
BENCHMARK(BM_MergeSharp)->Arg(20)->Arg(130)->Unit(benchmark::kMillisecond);

// One input check (closed, manifold, outward, no self-intersection): merge does two.
static void BM_CheckSolid(benchmark::State& state) {
    const Pair& p = parts(static_cast<int>(state.range(0)));
    for (auto _ : state) check_solid(p.a, "a");
    state.counters["faces"] = static_cast<double>(p.a.num_faces());
}
BENCHMARK(BM_CheckSolid)->Arg(20)->Arg(130)->Unit(benchmark::kMillisecond);

static void BM_ValidateResult(benchmark::State& state) {
    const Pair& p = parts(static_cast<int>(state.range(0)));
    MergeOptions o;
    o.blend = false;
    const Mesh u = merge(p.a, p.b, o).mesh;
    for (auto _ : state) benchmark::DoNotOptimize(validate(u));
    state.counters["faces"] = static_cast<double>(u.num_faces());
}
BENCHMARK(BM_ValidateResult)->Arg(20)->Arg(130)->Unit(benchmark::kMillisecond);

static void BM_CutInTwo(benchmark::State& state) {
    const Pair& p = parts(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(cut(p.a, Affine{}, {{-40, 5}, {0, 8}, {40, 5}}));
    state.counters["faces"] = static_cast<double>(p.a.num_faces());
}
BENCHMARK(BM_CutInTwo)->Arg(20)->Unit(benchmark::kMillisecond);

static void BM_Symmetrize(benchmark::State& state) {
    const Pair& p = parts(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(symmetrize(p.a, {{3, 0, 0}, {-1, 0, 0}}));
    state.counters["faces"] = static_cast<double>(p.a.num_faces());
}
BENCHMARK(BM_Symmetrize)->Arg(20)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
