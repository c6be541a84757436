// Pattern pieces and exports (issue 9, "Pattern pieces" / "Export"): a sphere of radius 100 mm
// cut into 6 gores along meridians, each gore laid flat by the sinusoidal projection
// (x = λ·R·cos φ, y = R·φ) with 400 vertices per meridian, so a piece has ~800 outline points,
// 2 seams with notches, and all six are congruent (one piece, "cut 6").
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/pattern/layout.h"
#include "core/pattern/pattern_dxf.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_sheet.h"
#include "core/pattern/pattern_svg.h"
#include "core/pattern/piece.h"

using namespace easytoy;

namespace {

constexpr int kGores = 6, kPerMeridian = 400;
constexpr double kR = 100;

struct Gores {
    std::vector<Patch> patches;
    std::vector<FlatPatch> flats;
};

const Gores& gores() {
    static const Gores g = [] {
        Gores out;
        const double pi = std::numbers::pi, half = pi / kGores;
        // Source ids: poles 0 and 1, meridian m's interior points 2 + m·kPerMeridian + j.
        auto id = [](int meridian, int j) -> std::uint32_t {
            if (j == 0) return 0;
            if (j == kPerMeridian) return 1;
            return static_cast<std::uint32_t>(2 + ((meridian + kGores) % kGores) * kPerMeridian + j);
        };
        for (int k = 0; k < kGores; ++k) {
            Patch p;
            FlatPatch f;
            p.index = k;
            std::vector<std::uint32_t> loop;
            std::vector<int> seams;
            auto add = [&](double lambda, int j, std::uint32_t source) {
                const double phi = -pi / 2 + pi * j / kPerMeridian, lon = 2 * half * k + lambda;
                p.positions.push_back({kR * std::cos(phi) * std::cos(lon), kR * std::sin(phi), kR * std::cos(phi) * std::sin(lon)});
                f.uv.push_back({lambda * kR * std::cos(phi), kR * phi});
                p.source_vertex.push_back(source);
                loop.push_back(static_cast<std::uint32_t>(loop.size()));
            };
            // CCW: up the right meridian (seam k+1), down the left one (seam k).
            for (int j = 0; j < kPerMeridian; ++j) add(half, j, id(k + 1, j)), seams.push_back((k + 1) % kGores);
            for (int j = kPerMeridian; j > 0; --j) add(-half, j, id(k, j)), seams.push_back(k);
            const auto n = static_cast<std::uint32_t>(loop.size());
            p.positions.push_back({std::cos(2 * half * k) * kR, 0, std::sin(2 * half * k) * kR});
            f.uv.push_back({0, 0});
            p.source_vertex.push_back(1'000'000 + static_cast<std::uint32_t>(k));
            for (std::uint32_t i = 0; i < n; ++i) p.triangles.push_back({i, (i + 1) % n, n});
            p.boundary_loops = {loop};
            p.boundary_seam = {seams};
            out.patches.push_back(std::move(p));
            out.flats.push_back(std::move(f));
        }
        return out;
    }();
    return g;
}

}  // namespace

static void BM_BuildPiecesSixGores(benchmark::State& state) {
    std::size_t notches = 0;
    for (auto _ : state) {
        const auto pieces = build_pieces(gores().patches, gores().flats);
        notches = pieces[0].notches.size();
        benchmark::DoNotOptimize(pieces);
    }
    state.counters["notches_per_piece"] = static_cast<double>(notches);
}
BENCHMARK(BM_BuildPiecesSixGores)->Unit(benchmark::kMillisecond);

static void BM_LayoutAndPdfSixGores(benchmark::State& state) {
    PieceOptions o;
    o.detect_duplicates = false;  // print all six
    const auto pieces = build_pieces(gores().patches, gores().flats, o);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const Layout layout = layout_pieces(pieces);
        const std::string pdf = pattern_pdf(pieces, layout);
        bytes = pdf.size();
        benchmark::DoNotOptimize(pdf);
    }
    state.counters["pdf_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_LayoutAndPdfSixGores)->Unit(benchmark::kMillisecond);

static void BM_SvgAndDxfSixGores(benchmark::State& state) {
    PieceOptions o;
    o.detect_duplicates = false;
    const auto pieces = build_pieces(gores().patches, gores().flats, o);
    const auto sheets = make_sheets(pieces, layout_pieces(pieces));
    for (auto _ : state) {
        benchmark::DoNotOptimize(pattern_svg(sheets));
        benchmark::DoNotOptimize(pattern_dxf(sheets));
    }
}
BENCHMARK(BM_SvgAndDxfSixGores)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
