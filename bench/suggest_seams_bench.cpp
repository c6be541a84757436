// "Suggest seams" (issue 9): the whole core call on a 20k-face sphere (radius 50 mm) and on the
// teddy body of examples/teddy.json (its modelling steps replayed, without the seams), reported
// with the pieces reached and their worst mean edge strain (target 3 %). It runs several cuts and
// flattenings per proposed seam, so it is seconds, not milliseconds: one iteration each.
#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/doc/document.h"
#include "core/doc/recipe.h"
#include "core/model/primitive.h"
#include "core/pattern/suggest_seams.h"
#include "teddy_support.h"

using namespace easytoy;

namespace {

void run(benchmark::State& state, const Mesh& mesh, const SuggestSeamsOptions& options = {}) {
    SuggestSeamsResult r;
    for (auto _ : state) {
        r = suggest_seams(mesh, {}, options);
        benchmark::DoNotOptimize(r.pieces);
    }
    state.counters["faces"] = static_cast<double>(mesh.num_faces());
    state.counters["pieces"] = r.pieces;
    state.counters["seams"] = static_cast<double>(r.seams.size());
    state.counters["darts"] = r.darts;
    state.counters["worst_strain_pct"] = 100 * r.worst_strain;
    state.counters["reached"] = r.reached;
    state.counters["searched_faces"] = static_cast<double>(r.searched_faces);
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

// Step 3's candidates on one core against both (SuggestSeamsOptions::threads; the same seams
// either way), on the teddy body searched on the mesh itself (no coarse copy), where step 3 is
// most of the time.
void BM_SuggestSeamsTeddyBodyThreads(benchmark::State& state) {
    static const Mesh body = [] {
        Document doc;
        bench::replay_teddy(doc, bench::TeddySteps::UpToFirstExport);
        return *doc.object("body").mesh;
    }();
    SuggestSeamsOptions o;
    o.search_faces = 0;
    o.threads = static_cast<std::size_t>(state.range(0));
    run(state, body, o);
    state.counters["threads"] = static_cast<double>(o.threads);
}
BENCHMARK(BM_SuggestSeamsTeddyBodyThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// Issue 19's speed target: `suggest_seams` plus `patterns` within 2 s for a 20k-triangle toy,
// as a user runs them (the two recipe steps on a Document). The toys: the corpus's imported bear
// (20,188 triangles) and spot.obj (5,856). One iteration: both steps remember their last result.
void run_steps(benchmark::State& state, const nlohmann::json& import) {
    const auto src = std::filesystem::path(__FILE__).parent_path().parent_path();
    RecipeOptions o;
    o.input_dir = src / "tests" / "corpus";
    o.out_dir = std::filesystem::temp_directory_path();
    Document doc;
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {import}}}, o);
    const std::string id = import["id"];
    const nlohmann::json steps = {{"easytoy_recipe", 1},
                                  {"steps",
                                   {{{"op", "suggest_seams"}, {"object", id}, {"max_strain", 0.03}},
                                    {{"op", "patterns"}, {"seam_allowance_mm", 6}, {"max_strain", 0.03}}}}};
    for (auto _ : state) run_recipe(doc, steps, o);
    state.counters["faces"] = static_cast<double>(doc.object(id).mesh->num_faces());
    state.counters["seams"] = static_cast<double>(doc.object(id).seams.size());
}

void BM_SuggestSeamsAndPatternsBearMesh(benchmark::State& state) {
    run_steps(state, {{"op", "import"}, {"id", "bear"}, {"path", "data/bear_bis.off"}, {"scale_to_mm", 200}});
}
BENCHMARK(BM_SuggestSeamsAndPatternsBearMesh)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_SuggestSeamsAndPatternsSpot(benchmark::State& state) {
    run_steps(state, {{"op", "import"}, {"id", "spot"}, {"path", "data/spot.obj"}, {"scale_to_mm", 150}});
}
BENCHMARK(BM_SuggestSeamsAndPatternsSpot)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
