// Paint targets (issue 8):
//   dragging a paint curve's control point on a 50k-triangle model — rebuild the path, find the
//   dirty faces, re-bake their fragments — ≤ 16 ms per update;
//   a 14,550-triangle model with every triangle painted (fills and about 20 curves) gives a GLB
//   ≤ 1.5 MB (counter glb_bytes);
// issue 25: a `fill` on a painted 30k-triangle toy — the step (projecting the loop, the undoable
//   command) and the window's re-bake after it (paint/paint_bake.h) — ≤ 50 ms; and the whole
//   bake of that toy on one core and on two.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <numbers>

#include "../tests/core/paint_test_support.h"
#include "teddy_support.h"
#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/paint/atlas.h"
#include "core/paint/paint_bake.h"
#include "core/paint/textured_mesh.h"
#include "core/util/parallel.h"

using namespace easytoy;

namespace {

using test::kSkin;
using test::toy_paint;

void BM_PaintCurveDrag50k(benchmark::State& state) {
    static const Mesh m = test::sphere(75, 1.96);  // ≈ 50k faces
    static const MeshPicker picker(m);
    static std::vector<PaintLayer> layers = toy_paint(m, 75, 20);
    static PaintField field(m, kSkin, layers, 0.25);
    static TextureAtlas atlas(field);
    const std::size_t i = 6;  // the first curve
    double dx = 2;
    std::size_t dirty_total = 0, updates = 0, repacks = 0;
    for (auto _ : state) {
        PaintLayer& l = layers[i];
        const Vec2 p = l.curve.control_point(1);
        l.curve.move_control_point(1, {p.x + dx, p.y + 0.5 * dx});
        dx = -dx;
        rebuild_path(l, m, picker, Affine{}, 1.0);
        const std::vector<std::uint32_t> dirty = field.set_layer(i, l);
        repacks += atlas.update(field, dirty) == TextureAtlas::Update::Repacked;
        dirty_total += dirty.size();
        ++updates;
    }
    state.counters["faces"] = static_cast<double>(m.num_faces());
    state.counters["dirty_faces"] = static_cast<double>(dirty_total) / static_cast<double>(updates);
    state.counters["repacks"] = static_cast<double>(repacks);
    state.counters["atlas_density"] = atlas.density();
}
BENCHMARK(BM_PaintCurveDrag50k)->Unit(benchmark::kMillisecond)->MinTime(2);

void BM_PaintGlb14550(benchmark::State& state) {
    static const Mesh m = test::sphere(75, 3.78);  // ≈ 14,550 faces
    const std::vector<PaintLayer> layers = toy_paint(m, 75, 20);
    const auto path = std::filesystem::temp_directory_path() / "easytoy_paint_bench.glb";
    double density = 0, painted = 0;
    for (auto _ : state) {
        const PaintField field(m, kSkin, layers, 0.25);
        const TextureAtlas atlas(field);
        write_textured_glb(make_textured_soup(m, atlas), cropped_image(atlas), path);
        density = atlas.density();
        painted = static_cast<double>(atlas.fragment_count());
    }
    state.counters["faces"] = static_cast<double>(m.num_faces());
    state.counters["glb_bytes"] = static_cast<double>(std::filesystem::file_size(path));
    state.counters["atlas_density"] = density;
    state.counters["fragments"] = painted;
}
BENCHMARK(BM_PaintGlb14550)->Unit(benchmark::kMillisecond)->Iterations(3);

// Fills a loop on object `id` of `doc` (24 points drawn in its view, radius 20 mm about `at`),
// as the window sends it: no "object", the one under the loop is found; then bakes what the
// window shows (paint/paint_bake.h; `whole`: everything baked again, as the window did before
// issue 25). The undo and its bake run outside the timing.
void fill_and_bake(benchmark::State& state, Document& doc, const std::string& id, Vec2 at, bool whole = false) {
    nlohmann::json region = nlohmann::json::array();
    for (int i = 0; i < 24; ++i)
        region.push_back({at.x + 20 * std::cos(2 * std::numbers::pi * i / 24), at.y + 20 * std::sin(2 * std::numbers::pi * i / 24)});
    const nlohmann::json step = {{"op", "fill"}, {"region", region}, {"color", "#2050c0"}};
    AtlasOptions options;
    options.texels_per_mm = 4;
    PaintBake bake(0.25, options);
    auto show = [&] {
        const SceneObject& o = doc.object(id);
        return bake.sync(*o.mesh, o.base_color, o.paint, false);
    };
    show();
    using Clock = std::chrono::steady_clock;
    double step_ms = 0, bake_ms = 0;
    std::size_t rebakes = 0, dirty = 0, n = 0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        StepContext ctx;
        doc.execute(CommandRegistry::builtin().make(step, doc, ctx));
        const auto t1 = Clock::now();
        if (whole) bake = PaintBake(0.25, options);
        rebakes += show() == PaintBake::Sync::Rebaked;
        const auto t2 = Clock::now();
        dirty += bake.dirty().size();
        step_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
        bake_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
        ++n;
        state.PauseTiming();
        doc.undo();
        show();
        state.ResumeTiming();
    }
    state.counters["faces"] = static_cast<double>(doc.object(id).mesh->num_faces());
    state.counters["layers"] = static_cast<double>(doc.object(id).paint.size() + 1);
    state.counters["step_ms"] = step_ms / static_cast<double>(n);
    state.counters["bake_ms"] = bake_ms / static_cast<double>(n);
    state.counters["rebakes"] = static_cast<double>(rebakes);
    state.counters["dirty_faces"] = static_cast<double>(dirty) / static_cast<double>(n);
}

// A 28k-triangle ball (the 30k of the issue, as the primitive remeshes) painted all over: six cap
// fills and six curves, as the GLB target's toy; a document holding it as "toy", seen from the front.
const Mesh& painted_ball() {
    static const Mesh ball = test::sphere(75, 2.3);
    return ball;
}
void put_painted_toy(Document& doc) {
    SceneObject toy;
    toy.id = "toy";
    toy.base_color = kSkin;
    toy.mesh = std::make_shared<const Mesh>(painted_ball());
    toy.paint = toy_paint(painted_ball(), 75, 6);
    doc.insert_object(std::move(toy), 0);
    doc.set_camera(test::camera(ViewPreset::Front));
}
void fill_on_painted_toy(benchmark::State& state, bool whole) {
    Document doc;
    put_painted_toy(doc);
    fill_and_bake(state, doc, "toy", {10, 5}, whole);
}
void BM_FillOnPaintedToy30k(benchmark::State& state) { fill_on_painted_toy(state, false); }
BENCHMARK(BM_FillOnPaintedToy30k)->Unit(benchmark::kMillisecond)->MinTime(2);
void BM_FillOnPaintedToy30kWholeBake(benchmark::State& state) { fill_on_painted_toy(state, true); }
BENCHMARK(BM_FillOnPaintedToy30kWholeBake)->Unit(benchmark::kMillisecond)->MinTime(2);

// issue 25, both cores: the whole bake (PaintBake::sync with everything baked again: the field,
// then the atlas) of the painted toy of BM_FillOnPaintedToy30kWholeBake with its fill, 13
// layers, on one thread and on two (set_parallel_threads). Counters: the field's and the atlas's
// share, timed after the loop by building them directly, as sync does; process_cpu_ms, the CPU
// time of all the threads (the CPU column is the calling thread's).
void whole_bake(benchmark::State& state, unsigned threads) {
    const Mesh& ball = painted_ball();
    static const std::vector<PaintLayer> layers = [] {
        Document doc;
        put_painted_toy(doc);
        nlohmann::json region = nlohmann::json::array();
        for (int i = 0; i < 24; ++i)
            region.push_back({10 + 20 * std::cos(2 * std::numbers::pi * i / 24), 5 + 20 * std::sin(2 * std::numbers::pi * i / 24)});
        StepContext ctx;
        doc.execute(CommandRegistry::builtin().make({{"op", "fill"}, {"region", region}, {"color", "#2050c0"}}, doc, ctx));
        return doc.object("toy").paint;
    }();
    AtlasOptions options;
    options.texels_per_mm = 4;
    set_parallel_threads(threads);
    std::size_t fragments = 0, n = 0;
    const std::clock_t cpu0 = std::clock();  // the process's CPU time: both threads
    for (auto _ : state) {
        PaintBake bake(0.25, options);
        benchmark::DoNotOptimize(bake.sync(ball, kSkin, layers, true));
        fragments = bake.atlas()->fragment_count();
        ++n;
    }
    const double process_cpu_ms = 1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / static_cast<double>(n);
    using Clock = std::chrono::steady_clock;
    double field_ms = 0, atlas_ms = 0;
    const int runs = 5;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = Clock::now();
        const PaintField field(ball, kSkin, layers, 0.25);
        const auto t1 = Clock::now();
        const TextureAtlas atlas(field, options);
        const auto t2 = Clock::now();
        field_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
        atlas_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    }
    set_parallel_threads(0);
    state.counters["faces"] = static_cast<double>(ball.num_faces());
    state.counters["layers"] = static_cast<double>(layers.size());
    state.counters["fragments"] = static_cast<double>(fragments);
    state.counters["field_ms"] = field_ms / runs;
    state.counters["atlas_ms"] = atlas_ms / runs;
    state.counters["process_cpu_ms"] = process_cpu_ms;
}
void BM_WholeBakePaintedToy30kOneCore(benchmark::State& state) { whole_bake(state, 1); }
BENCHMARK(BM_WholeBakePaintedToy30kOneCore)->Unit(benchmark::kMillisecond)->MinTime(2);
void BM_WholeBakePaintedToy30kTwoCores(benchmark::State& state) { whole_bake(state, 2); }
BENCHMARK(BM_WholeBakePaintedToy30kTwoCores)->Unit(benchmark::kMillisecond)->MinTime(2);

// The sample teddy (examples/teddy.json up to its first export: 28.8k triangles), a loop about
// the middle of its largest object in the view the recipe leaves.
void fill_on_teddy(benchmark::State& state, bool whole) {
    Document doc;
    bench::replay_teddy(doc, bench::TeddySteps::UpToFirstExport);
    const SceneObject* largest = &doc.objects().front();
    for (const SceneObject& o : doc.objects())
        if (o.mesh && o.mesh->num_faces() > largest->mesh->num_faces()) largest = &o;
    const auto [lo, hi] = largest->world_mesh().bounds();
    const Vec2 mid = doc.camera().to_view(0.5 * (lo + hi));
    fill_and_bake(state, doc, largest->id, mid, whole);
    state.counters["objects"] = static_cast<double>(doc.objects().size());
}
void BM_FillOnTeddy(benchmark::State& state) { fill_on_teddy(state, false); }
BENCHMARK(BM_FillOnTeddy)->Unit(benchmark::kMillisecond)->MinTime(2);
void BM_FillOnTeddyWholeBake(benchmark::State& state) { fill_on_teddy(state, true); }
BENCHMARK(BM_FillOnTeddyWholeBake)->Unit(benchmark::kMillisecond)->MinTime(2);

}  // namespace

BENCHMARK_MAIN();
