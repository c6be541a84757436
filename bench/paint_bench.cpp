// Paint targets (issue 8):
//   dragging a paint curve's control point on a 50k-triangle model — rebuild the path, find the
//   dirty faces, re-bake their fragments — ≤ 16 ms per update;
//   a 14,550-triangle model with every triangle painted (fills and about 20 curves) gives a GLB
//   ≤ 1.5 MB (counter glb_bytes).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "../tests/core/paint_test_support.h"
#include "core/paint/atlas.h"
#include "core/paint/textured_mesh.h"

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

}  // namespace

BENCHMARK_MAIN();
