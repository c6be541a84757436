// A 500k-triangle object stays workable (issue #10): every long step either finishes or reports
// progress and stops soon after Cancel. For each step of tests/core/cancel_test_support.h on a
// 500k-face sphere (and a second one for merge):
//   BM_Step500k/<op>    the whole step (wall time), with a progress callback that never cancels;
//                       counters: progress calls and the longest gap between two of them (ms of
//                       CPU): what the user waits at most for a press of Cancel to be noticed
//   BM_Cancel500k/<op>  Cancel pressed after 100 ms of CPU work; the time is the CPU time from
//                       that request to the end of the step (manual time)
// The stuffed preview (pattern/simulate) of a 500k-face toy would run for many minutes: only its
// cancel is measured, from the patterns of a 20k-face ball (tests/core/cancel_test.cpp).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "../tests/core/cancel_test_support.h"
#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/util/errors.h"

using namespace easytoy;

namespace {

constexpr std::size_t kFaces = 500'000;

Document& scene() {
    static Document* doc = [] {
        auto* d = new Document;
        test::big_scene(*d, kFaces);
        StepContext ctx;
        // Seams for the patterns step (the outline: front and back halves).
        d->execute(CommandRegistry::builtin().make({{"op", "seam"}, {"outline", "other"}}, *d, ctx));
        return d;
    }();
    return *doc;
}

std::vector<nlohmann::json> steps() {
    std::vector<nlohmann::json> s = test::long_steps();
    s.push_back({{"op", "patterns"}});  // flattens "other"'s two 250k-face halves
    return s;
}

void run_step(benchmark::State& state, double cancel_after) {
    Document& doc = scene();
    const nlohmann::json step = steps().at(static_cast<std::size_t>(state.range(0)));
    state.SetLabel(step.at("op").get<std::string>());
    test::CancelProbe probe;
    bool cancelled = false;
    for (auto _ : state) {
        probe = {};
        probe.cancel_after = cancel_after;
        probe.restart();
        StepContext ctx;
        ctx.progress = probe.callback();
        const auto start = test::Clock::now();
        bool done = false;
        try {
            doc.execute(CommandRegistry::builtin().make(step, doc, ctx));
            done = true;
            cancelled = false;
        } catch (const OperationCancelled&) {
            cancelled = true;
        } catch (const Error& e) {
            state.SkipWithError(e.what());
            break;
        }
        const auto end = test::Clock::now();
        const double end_cpu = test::thread_cpu_seconds();
        if (done) doc.undo();  // not timed: the next iteration starts from the same scene
        if (end_cpu - probe.last_cpu > probe.longest_gap) {  // the tail after the last call
            probe.gap_from = probe.last_fraction;
            probe.gap_to = 2;
        }
        // Wall time of the whole step, or (cancelled) CPU time from the request to the end.
        state.SetIterationTime(cancel_after >= 0 && cancelled ? end_cpu - probe.requested_cpu()
                                                              : std::chrono::duration<double>(end - start).count());
        probe.longest_gap = std::max(probe.longest_gap, end_cpu - probe.last_cpu);
    }
    state.counters["calls"] = probe.calls;
    state.counters["longest_gap_ms"] = 1000 * probe.longest_gap;
    state.counters["cancelled"] = cancelled ? 1 : 0;
    // Where the longest gap was: the progress fractions either side (to 2: after the last call,
    // the step's own work after its operation and the bench's undo).
    state.counters["gap_from"] = probe.gap_from;
    state.counters["gap_to"] = probe.gap_to;
}

void BM_Step500k(benchmark::State& state) { run_step(state, -1); }
void BM_Cancel500k(benchmark::State& state) { run_step(state, 0.1); }

// Cancelling the stuffed preview while it stuffs.
void BM_CancelPreview(benchmark::State& state) {
    Document small;
    SceneObject ball;
    ball.id = "ball";
    ball.mesh = std::make_shared<const Mesh>(test::uv_sphere(20'000, 40));
    small.insert_object(std::move(ball), 0);
    StepContext ctx;
    small.execute(CommandRegistry::builtin().make({{"op", "seam"}, {"outline", "ball"}}, small, ctx));
    const PatternSet set = build_patterns(small);
    for (auto _ : state) {
        test::CancelProbe probe;
        probe.cancel_after = 0.1;
        probe.restart();
        try {
            build_preview(set, "felt", 0.8, probe.callback());
        } catch (const OperationCancelled&) {
        }
        state.SetIterationTime(test::thread_cpu_seconds() - probe.requested_cpu());
    }
}

}  // namespace

// The patterns step in full (two 250k-face flattenings) takes minutes: only its cancel is timed.
BENCHMARK(BM_Step500k)->DenseRange(0, 11)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cancel500k)->DenseRange(0, 12)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CancelPreview)->Iterations(2)->UseManualTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
