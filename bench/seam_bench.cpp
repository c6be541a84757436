// Seam cutting (issue 9): a sphere of radius 50 mm at about 140k faces cut into 6 gores along
// meridians (6 open seams from pole to pole, 7 anchors each), the whole public call: copying the
// mesh to arrays, inserting the seams, building the cut Mesh and the 6 patches. Target: well
// under a second for 100k faces with a few seams.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/mesh/pick.h"
#include "core/model/primitive.h"
#include "core/pattern/seam_cut.h"

using namespace easytoy;

namespace {

constexpr double kR = 50;

const Mesh& sphere_140k() {
    // Faces ≈ 4πR² / (0.433 e²): e = 0.75 mm gives about 140k (the remesher makes a few more than the estimate).
    static const Mesh m = make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {2 * kR, 2 * kR, 2 * kR},
                                         PrimitiveOptions{.edge_mm = 0.75});
    return m;
}

SurfaceAnchor cast(const MeshPicker& picker, double lat_deg, double lon_deg) {
    const double la = lat_deg * std::numbers::pi / 180, lo = lon_deg * std::numbers::pi / 180;
    const Vec3 d{std::cos(la) * std::cos(lo), std::sin(la), std::cos(la) * std::sin(lo)};
    const auto hit = picker.first_hit(Ray{2 * kR * d, -d});
    SurfaceAnchor a;
    a.face = static_cast<std::uint32_t>(hit->face.idx());
    a.barycentric = hit->barycentric;
    a.point = hit->point;
    a.normal = d;
    return a;
}

std::vector<Seam> gores(const Mesh& m) {
    const MeshPicker picker(m);
    std::vector<Seam> seams;
    for (int k = 0; k < 6; ++k) {
        Seam s;
        s.id = std::string("ABCDEF").substr(static_cast<std::size_t>(k), 1);
        s.path.push_back(cast(picker, 90, 0));
        for (double lat : {60.0, 30.0, 0.0, -30.0, -60.0}) s.path.push_back(cast(picker, lat, 60.0 * k));
        s.path.push_back(cast(picker, -90, 0));
        seams.push_back(s);
    }
    return seams;
}

void BM_SeamCutSphere140kSixGores(benchmark::State& state) {
    const Mesh& m = sphere_140k();
    const std::vector<Seam> seams = gores(m);
    std::size_t patches = 0, disks = 0;
    for (auto _ : state) {
        SeamCut cut = cut_along_seams(m, seams);
        patches = cut.patches.size();
        disks = 0;
        for (const DiskCheck& t : cut.topology) disks += t.is_disk ? 1 : 0;
        benchmark::DoNotOptimize(cut);
    }
    state.counters["faces_in"] = static_cast<double>(m.num_faces());
    state.counters["patches"] = static_cast<double>(patches);
    state.counters["disks"] = static_cast<double>(disks);
}
BENCHMARK(BM_SeamCutSphere140kSixGores)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
