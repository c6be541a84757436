// Deformation targets (issue 7), at 100k vertices: selecting a disk (geodesic front) ≤ 100 ms,
// each drag update (positions and the normals that change) ≤ 5 ms; the same two phases for the
// articulate and box tools, and the local self-intersection check that runs on release.
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "core/mesh/normals.h"
#include "core/ops/deform_articulate.h"
#include "core/ops/deform_box.h"
#include "core/ops/deform_check.h"
#include "core/ops/deform_disk.h"
#include "core/util/parallel.h"

using namespace easytoy;

namespace {

// A ball of radius 50 mm from a subdivided cube pushed onto the sphere: 6·n² + 2 vertices
// (n = 129: 99,848), built in milliseconds (the remeshed primitive takes far longer at this size).
const Mesh& ball_100k() {
    static const Mesh mesh = [] {
        const int n = 129;
        TriangleSoup soup;
        std::map<std::array<long long, 3>, std::uint32_t> index;
        auto vertex = [&](Vec3 c) {
            // Grid coordinates on the cube [−n, n]³ identify shared vertices along cube edges.
            const std::array<long long, 3> key{std::llround(c.x), std::llround(c.y), std::llround(c.z)};
            auto [it, added] = index.emplace(key, static_cast<std::uint32_t>(soup.vertices.size()));
            if (added) {
                // Equal-angle mapping keeps the triangles near the cube's corners well shaped.
                const double k = M_PI / 4 / n;
                const Vec3 q{std::tan(c.x * k), std::tan(c.y * k), std::tan(c.z * k)};
                soup.vertices.push_back(50.0 * normalized(q));
            }
            return it->second;
        };
        for (int axis = 0; axis < 3; ++axis)
            for (int side = -1; side <= 1; side += 2) {
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j) {
                        auto at = [&](int a, int b) {
                            Vec3 c;
                            c[axis] = side * n;
                            c[(axis + 1) % 3] = 2 * a - n;
                            c[(axis + 2) % 3] = 2 * b - n;
                            return vertex(c);
                        };
                        const std::uint32_t v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
                        if (side > 0) {
                            soup.triangles.push_back({v00, v10, v11});
                            soup.triangles.push_back({v00, v11, v01});
                        } else {
                            soup.triangles.push_back({v00, v11, v10});
                            soup.triangles.push_back({v00, v01, v11});
                        }
                    }
            }
        return Mesh::from_soup(soup);
    }();
    return mesh;
}

VertexId vertex_near(const Mesh& m, Vec3 p) {
    VertexId best;
    double d = 1e300;
    for (VertexId v : m.surface().vertices())
        if (norm(m.position(v) - p) < d) d = norm(m.position(v) - p), best = v;
    return best;
}

}  // namespace

// Radius in mm: 25 covers ~6% of the ball (a snout), 50 ~23% (a big bump).
static void BM_DiskSelect(benchmark::State& state) {
    const Mesh& m = ball_100k();
    const VertexId o = vertex_near(m, {0, 0, 50});
    const double r = static_cast<double>(state.range(0));
    std::size_t k = 0;
    for (auto _ : state) {
        DiskSelection disk(m, o, r);
        k = disk.vertices().size();
        benchmark::DoNotOptimize(disk);
    }
    state.counters["mesh_vertices"] = static_cast<double>(m.num_vertices());
    state.counters["disk_vertices"] = static_cast<double>(k);
}
BENCHMARK(BM_DiskSelect)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);

static void BM_DiskDragUpdate(benchmark::State& state) {
    Mesh m = ball_100k();
    const DiskSelection disk(m, vertex_near(m, {0, 0, 50}), static_cast<double>(state.range(0)));
    std::vector<Vec3> normals = vertex_normals(m);
    double magnitude = 0;
    for (auto _ : state) {
        magnitude = magnitude > 10 ? 0 : magnitude + 0.5;
        disk.apply(m, magnitude);
        disk.update_normals(m, normals);
        benchmark::DoNotOptimize(normals.data());
    }
    state.counters["disk_vertices"] = static_cast<double>(disk.vertices().size());
}
BENCHMARK(BM_DiskDragUpdate)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);

// Half of the ball turns (about 50k vertices beyond the joint).
static void BM_ArticulateSelect(benchmark::State& state) {
    const Mesh& m = ball_100k();
    std::size_t k = 0;
    for (auto _ : state) {
        ArticulateSelection part(m, {}, {0, 0}, {0, 40}, std::nullopt, nullptr, {.band_mm = 16});
        k = part.vertices().size();
        benchmark::DoNotOptimize(part);
    }
    state.counters["moving_vertices"] = static_cast<double>(k);
}
BENCHMARK(BM_ArticulateSelect)->Unit(benchmark::kMillisecond);

static void BM_ArticulateDragUpdate(benchmark::State& state) {
    Mesh m = ball_100k();
    const ArticulateSelection part(m, {}, {0, 0}, {0, 40}, std::nullopt, nullptr, {.band_mm = 16});
    std::vector<Vec3> normals = vertex_normals(m);
    double angle = 0;
    for (auto _ : state) {
        angle = angle > 1 ? 0 : angle + 0.05;
        part.apply(m, angle);
        part.update_normals(m, angle, normals);
        benchmark::DoNotOptimize(normals.data());
    }
    state.counters["moving_vertices"] = static_cast<double>(part.vertices().size());
}
BENCHMARK(BM_ArticulateDragUpdate)->Unit(benchmark::kMillisecond);

// The whole ball is in its box: every vertex moves with every drag.
static void BM_BoxSelect(benchmark::State& state) {
    const Mesh& m = ball_100k();
    for (auto _ : state) {
        BoxLattice lattice = make_box_lattice(m, {}, {-1, 0}, {1, 0});
        BoxSelection box(m, {}, lattice);
        NormalPatch normals(m, box.vertices());
        benchmark::DoNotOptimize(box);
        benchmark::DoNotOptimize(normals);
    }
    state.counters["mesh_vertices"] = static_cast<double>(m.num_vertices());
}
BENCHMARK(BM_BoxSelect)->Unit(benchmark::kMillisecond);

// Every vertex moves with each drag: the positions from the stored Bernstein weights, then every
// normal; both split over the cores (util/parallel.h). The OneCore run does the same on one thread.
static void box_drag_update(benchmark::State& state, unsigned threads) {
    set_parallel_threads(threads);
    Mesh m = ball_100k();
    BoxLattice lattice = make_box_lattice(m, {}, {-1, 0}, {1, 0});
    const BoxSelection box(m, {}, lattice);
    const NormalPatch patch(m, std::vector<VertexId>(m.surface().vertices().begin(), m.surface().vertices().end()));
    std::vector<Vec3> normals = vertex_normals(m);
    const Vec2 rest = lattice.rest(1, 1);
    double dy = 0;
    for (auto _ : state) {
        dy = dy > 20 ? 0 : dy + 1;
        lattice.set_point(1, 1, rest + Vec2{0, dy + 1});
        box.apply(m, lattice);
        patch.update(m, normals);
        benchmark::DoNotOptimize(normals.data());
    }
    state.counters["moving_vertices"] = static_cast<double>(box.vertices().size());
    state.counters["threads"] = static_cast<double>(parallel_threads());
    set_parallel_threads(0);
}
static void BM_BoxDragUpdate(benchmark::State& state) { box_drag_update(state, 0); }
BENCHMARK(BM_BoxDragUpdate)->Unit(benchmark::kMillisecond);
static void BM_BoxDragUpdateOneCore(benchmark::State& state) { box_drag_update(state, 1); }
BENCHMARK(BM_BoxDragUpdateOneCore)->Unit(benchmark::kMillisecond);
static void BM_BoxDragUpdateTwoCores(benchmark::State& state) { box_drag_update(state, 2); }
BENCHMARK(BM_BoxDragUpdateTwoCores)->Unit(benchmark::kMillisecond);

// On release: do the moved faces now cross the surface? (A disk of radius 25.)
static void BM_DiskReleaseCheck(benchmark::State& state) {
    Mesh m = ball_100k();
    const DiskSelection disk(m, vertex_near(m, {0, 0, 50}), 25.0);
    disk.apply(m, 8);
    const std::vector<FaceId> faces = faces_around(m, disk.vertices());
    for (auto _ : state) benchmark::DoNotOptimize(count_moved_self_intersections(m, faces));
    state.counters["moved_faces"] = static_cast<double>(faces.size());
}
BENCHMARK(BM_DiskReleaseCheck)->Unit(benchmark::kMillisecond);

// What the window does per mouse move today on top of the drag update: copy the mesh for the
// preview, and the renderer's upload rebuilds the triangle list and every normal (not partial).
static void BM_WindowPreviewOverhead(benchmark::State& state) {
    const Mesh& m = ball_100k();
    for (auto _ : state) {
        auto copy = std::make_shared<Mesh>(m);
        const TriangleSoup soup = copy->to_soup();
        const std::vector<Vec3> normals = vertex_normals(*copy);
        benchmark::DoNotOptimize(soup.vertices.data());
        benchmark::DoNotOptimize(normals.data());
    }
}
BENCHMARK(BM_WindowPreviewOverhead)->Unit(benchmark::kMillisecond);

// The alternative the bounded front replaces: CGAL's heat method, whose precomputation factorises
// the whole mesh's Laplacian (needed again after every deformation) before one solve per source.
static void BM_HeatMethodReference(benchmark::State& state) {
    Mesh m = ball_100k();
    const VertexId o = vertex_near(m, {0, 0, 50});
    auto distance = m.vertex_property<double>("heat_distance", 0.0);
    double far = 0;
    for (auto _ : state) {
        CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<SurfaceMesh> heat(m.surface());
        heat.add_source(o);
        heat.estimate_geodesic_distances(distance);
        far = distance[VertexId(0)];
        benchmark::DoNotOptimize(far);
    }
}
BENCHMARK(BM_HeatMethodReference)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
