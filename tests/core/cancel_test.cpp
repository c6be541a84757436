// Every long operation on a large object (≈330k triangles; bench/cancel_bench.cpp measures 500k)
// reports progress and stops soon after the user cancels, leaving the document as it was: the
// window's progress dialog relies on it (issue #10). Each step below runs through the command
// registry with a progress callback that "presses Cancel" after 20 ms of work; the step must then
// throw OperationCancelled within a bounded time of that request. Times are the thread's CPU
// time (cancel_test_support.h): the test machine is shared and often loaded several times over.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <set>

#include "cancel_test_support.h"
#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/util/errors.h"

using namespace easytoy;
using test::CancelProbe;
using test::Clock;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlowdown = 4;  // sanitizers run everything a few times slower
#else
constexpr double kSlowdown = 1;
#endif
// From the cancel request to the step's end: what a user waits for after pressing Cancel on a
// loaded 2-core machine. The polls are much denser than this (the output prints the gaps).
constexpr double kBoundSeconds = 1.0 * kSlowdown;
constexpr double kQuickSeconds = 0.5 * kSlowdown;
constexpr std::size_t kFaces = 330'000;
// Steps allowed to miss the bound (printed, not checked): none at the moment. Phases that are
// not polled inside are picking (a picker of every object is built for one ray: ≈ 0.35 s CPU per
// 330k-face object) and the deformations' selection (a bend of half of a 330k-face sphere takes ≈ 3.6 s CPU in all); the cancel
// requested here lands before them or between two of them. bench/cancel_bench.cpp reports the
// longest gap between two polls of each step at 500k.
const std::set<std::string> kCoarse = {};

struct Outcome {
    bool cancelled = false;
    double latency = 0;  //!< seconds from the cancel request to the end of the step
    double total = 0;    //!< seconds from the start to the end of the step
    double wall = 0;     //!< the same in wall-clock time (the machine may be loaded)
    CancelProbe probe;
};

template <typename Run>
Outcome cancel(Run run) {
    Outcome out;
    out.probe.restart();
    try {
        run(out.probe.callback());
    } catch (const OperationCancelled&) {
        out.cancelled = true;
    }
    const double end = test::thread_cpu_seconds();
    out.latency = end - out.probe.requested_cpu();
    out.total = end - out.probe.start_cpu;
    out.wall = std::chrono::duration<double>(Clock::now() - out.probe.start).count();
    return out;
}

class CancelLongOps : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        doc_ = new Document;
        test::big_scene(*doc_, kFaces);
    }
    static void TearDownTestSuite() {
        delete doc_;
        doc_ = nullptr;
    }
    static Document* doc_;
};
Document* CancelLongOps::doc_ = nullptr;

TEST_F(CancelLongOps, EveryLongStepStopsSoonAfterCancelAndChangesNothing) {
    Document& doc = *doc_;
    ASSERT_GE(doc.object("big").mesh->num_faces(), kFaces * 9 / 10);
    for (const nlohmann::json& step : test::long_steps()) {
        const std::string before = test::scene_state(doc);
        const Outcome o = cancel([&](std::function<bool(double)> progress) {
            StepContext ctx;
            ctx.progress = std::move(progress);
            doc.execute(CommandRegistry::builtin().make(step, doc, ctx));
        });
        std::cout << step.at("op").get<std::string>() << ": " << (o.cancelled ? "cancelled " : "finished ")
                  << o.latency * 1000 << " ms CPU after the request (" << o.total * 1000 << " ms CPU, " << o.wall * 1000
                  << " ms wall in all); " << o.probe.calls << " progress calls, longest gap "
                  << o.probe.longest_gap * 1000 << " ms\n";
        const std::string op = step.at("op").get<std::string>();
        const bool coarse = kCoarse.count(op) > 0;
        if (coarse) std::cout << "  (" << op << " polls only between its phases: see kCoarse)\n";
        if (o.cancelled) {
            if (!coarse) {
                EXPECT_LE(o.latency, kBoundSeconds) << step.dump() << " took too long to stop";
            }
            EXPECT_EQ(test::scene_state(doc), before) << step.dump() << " changed the document although cancelled";
        } else {
            // A step that ends before the request is not worth a progress dialog (the window
            // shows one after half a second): it must have been quick.
            if (!coarse) {
                EXPECT_LE(o.total, kQuickSeconds) << step.dump() << " ran to its end although cancelled";
            }
            doc.undo();
            EXPECT_EQ(test::scene_state(doc), before);
        }
    }
}

TEST_F(CancelLongOps, PatternsAndPreviewStopSoonAfterCancel) {
    Document& doc = *doc_;
    // The classic front/back split: two disks of ≈165k faces each to flatten.
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make({{"op", "seam"}, {"outline", "big"}}, doc, ctx));
    const std::string before = test::scene_state(doc);
    Outcome o = cancel([&](std::function<bool(double)> progress) {
        StepContext c;
        c.progress = std::move(progress);
        doc.execute(CommandRegistry::builtin().make({{"op", "patterns"}}, doc, c));
    });
    std::cout << "patterns: " << o.latency * 1000 << " ms after the request, " << o.probe.calls << " calls\n";
    EXPECT_TRUE(o.cancelled);
    EXPECT_LE(o.latency, kBoundSeconds);
    EXPECT_EQ(test::scene_state(doc), before);

    // The stuffed preview of a sewn object: from a smaller sphere's patterns (building those of
    // the big one in full would take a while), cancelled while it stuffs.
    Document small;
    SceneObject ball;
    ball.id = "ball";
    ball.mesh = std::make_shared<const Mesh>(test::uv_sphere(20'000, 40));
    small.insert_object(std::move(ball), 0);
    small.execute(CommandRegistry::builtin().make({{"op", "seam"}, {"outline", "ball"}}, small, ctx));
    const PatternSet set = build_patterns(small);
    o = cancel([&](std::function<bool(double)> progress) { build_preview(set, "felt", 0.8, progress); });
    std::cout << "preview: " << o.latency * 1000 << " ms after the request, " << o.probe.calls << " calls\n";
    EXPECT_TRUE(o.cancelled);
    EXPECT_LE(o.latency, kBoundSeconds);
}

}  // namespace
