// "Suggest seams" (issue 9): the whole core call on a 20k-face sphere (radius 50 mm) and on the
// teddy body of examples/teddy.json (its modelling steps replayed, without the seams), reported
// with the pieces reached and their worst mean edge strain (target 3 %). It runs several cuts and
// flattenings per proposed seam, so it is seconds, not milliseconds: one iteration each.
#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>


#include "core/doc/document.h"
#include "core/model/primitive.h"
#include "core/pattern/suggest_seams.h"
#include "teddy_support.h"

using namespace easytoy;

namespace {

void run(benchmark::State& state, const Mesh& mesh) {
    SuggestSeamsResult r;
    for (auto _ : state) {
        r = suggest_seams(mesh, {});
        benchmark::DoNotOptimize(r.pieces);
    }
    state.counters["faces"] = static_cast<double>(mesh.num_faces());
    state.counters["pieces"] = r.pieces;
    state.counters["seams"] = static_cast<double>(r.seams.size());
    state.counters["darts"] = r.darts;
    state.counters["worst_strain_pct"] = 100 * r.worst_strain;
    state.counters["reached"] = r.reached;
}

void BM_SuggestSeamsSphere20k(benchmark::State& state) {
    // Faces ≈ 4πR² / (0.433 e²): e = 1.9 mm gives about 20k.
    static const Mesh m = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {100, 100, 100}, {.edge_mm = 1.9});
    run(state, m);
}
BENCHMARK(BM_SuggestSeamsSphere20k)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_SuggestSeamsTeddyBody(benchmark::State& state) {
    static const Mesh body = [] {
        // The modelling and painting steps only: up to the first export.
        Document doc;
        bench::replay_teddy(doc, bench::TeddySteps::UpToFirstExport);
        return *doc.object("body").mesh;
    }();
    run(state, body);
}
BENCHMARK(BM_SuggestSeamsTeddyBody)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
