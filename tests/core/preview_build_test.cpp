// The stuffed preview of a scene (doc/preview_build.h): objects are sewn and stuffed on both
// cores at once. Each object is a closed shell of its own, so nothing one does can change
// another: a scene's preview must give every object exactly (bit for bit) what it gets alone,
// progress must still run forwards to 1, and a cancel must stop every object.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "cancel_test_support.h"
#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/pattern/sim_mesh.h"
#include "core/util/errors.h"
#include "core/util/parallel.h"

using namespace easytoy;

namespace {

// Balls of radius r at x, each with its outline seam (two pieces), and their patterns.
PatternSet balls(const std::vector<std::pair<double, double>>& radius_at) {
    Document doc;
    StepContext ctx;
    int k = 0;
    for (const auto& [r, x] : radius_at) {
        SceneObject ball;
        ball.id = "ball" + std::to_string(k);
        ball.mesh = std::make_shared<const Mesh>(test::uv_sphere(1'500, r, {x, 0, 0}));
        doc.insert_object(std::move(ball), k++);
        doc.execute(CommandRegistry::builtin().make({{"op", "seam"}, {"outline", doc.objects().back().id}}, doc, ctx));
    }
    return build_patterns(doc);
}

// The sample teddy's ear: a sphere squashed to 17 x 17 x 8 mm, sewn along its outline, darted.
PatternSet teddy_ear() {
    Document doc;
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(
        {{"op", "primitive"}, {"id", "ear"}, {"shape", "sphere"}, {"center", {-19, 78, -2}}, {"size", {17, 17, 8}}, {"edge_mm", 1.5}},
        doc, ctx));
    doc.execute(CommandRegistry::builtin().make({{"op", "seam"}, {"outline", "ear"}}, doc, ctx));
    // As the teddy's: a dart where a piece strains over 3 %, whose tip the mesh has to split.
    doc.execute(CommandRegistry::builtin().make({{"op", "patterns"}, {"auto_darts", true}}, doc, ctx));
    return build_patterns(doc);
}

bool same_bits(const SewnShell& a, const SewnShell& b) {
    if (a.positions.size() != b.positions.size() || a.triangles != b.triangles) return false;
    for (std::size_t v = 0; v < a.positions.size(); ++v) {
        if (norm(a.positions[v] - b.positions[v]) != 0) return false;
    }
    for (std::size_t t = 0; t < a.rest.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            if (norm(a.rest[t][k] - b.rest[t][k]) != 0) return false;
        }
    }
    return true;
}

}  // namespace

// A replay gives the same bits: the simulation mesh may not depend on where the heap puts
// CGAL's triangulation (its edge iterator names an edge from the face at the lower address).
// Each build here finds the heap in another state: blocks of different sizes kept, others
// freed, and every other build on a thread of its own.
TEST(PreviewBuild, TheSimulationMeshIsTheSameWhereverTheHeapPutsIt) {
    const PatternSet set = teddy_ear();
    ASSERT_EQ(set.objects.size(), 1u);
    const ObjectPattern& op = set.objects[0];
    const SimMeshOptions options{.edge_mm = sim_edge_for(fabric_area_mm2(op.cut.patches), kPreviewTriangles)};
    const SewnShell first = sim_mesh(op.cut.patches, op.flats, options);
    EXPECT_GT(first.triangles.size(), 100u);
    std::vector<std::vector<char>> kept;
    std::mutex lock;  // over `kept`
    for (int run = 0; run < 24; ++run) {
        SewnShell again;
        auto build = [&] {
            std::vector<std::vector<char>> freed, mine;
            for (int i = 0; i < 48; ++i) {
                (i % 2 ? freed : mine).emplace_back(static_cast<std::size_t>(256 * (1 + (7 * i + 5 * run) % 13)));
            }
            freed.clear();
            again = sim_mesh(op.cut.patches, op.flats, options);
            const std::lock_guard<std::mutex> guard(lock);
            for (auto& m : mine) kept.push_back(std::move(m));
        };
        if (run % 2) {
            // Another thread allocates from another of malloc's arenas (this is how the
            // preview's two cores saw different meshes).
            std::thread other(build);
            other.join();
        } else {
            build();
        }
        EXPECT_TRUE(same_bits(again, first)) << "build " << run + 2;
    }
}

// The same preview, bit for bit, on one thread and on two.
TEST(PreviewBuild, OneThreadOrTwoGiveTheSameBits) {
    set_parallel_threads(1);
    const StuffedPreview one = build_preview(teddy_ear(), "felt", 0.8);
    set_parallel_threads(2);
    const StuffedPreview two = build_preview(teddy_ear(), "felt", 0.8);
    set_parallel_threads(0);
    ASSERT_EQ(one.objects.size(), 1u);
    ASSERT_EQ(two.objects.size(), 1u);
    EXPECT_TRUE(same_bits(one.objects[0].shell, two.objects[0].shell));
    EXPECT_EQ(one.objects[0].result.iterations, two.objects[0].result.iterations);
    ASSERT_EQ(one.objects[0].result.positions.size(), two.objects[0].result.positions.size());
    for (std::size_t v = 0; v < one.objects[0].result.positions.size(); ++v)
        ASSERT_EQ(norm(one.objects[0].result.positions[v] - two.objects[0].result.positions[v]), 0.0) << "vertex " << v;
}

TEST(PreviewBuild, EachObjectComesOutAsItDoesAlone) {
    std::vector<double> seen;
    const StuffedPreview all = build_preview(balls({{20, 0}, {30, 100}, {15, -100}}), "fleece", 0.8, [&](double f) {
        seen.push_back(f);  // under build_preview's lock: one call at a time
        return true;
    });
    ASSERT_EQ(all.objects.size(), 3u);
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i] + 1e-12, seen[i - 1]) << "progress went back";
    ASSERT_FALSE(seen.empty());
    EXPECT_NEAR(seen.back(), 1.0, 1e-9);
    const std::vector<std::pair<double, double>> each{{20, 0}, {30, 100}, {15, -100}};
    for (std::size_t i = 0; i < each.size(); ++i) {
        const StuffedPreview alone = build_preview(balls({each[i]}), "fleece", 0.8);
        ASSERT_EQ(alone.objects.size(), 1u);
        const ObjectPreview& a = all.objects[i];
        const ObjectPreview& b = alone.objects[0];
        EXPECT_EQ(a.result.iterations, b.result.iterations) << "object " << i;
        ASSERT_EQ(a.result.positions.size(), b.result.positions.size()) << "object " << i;
        for (std::size_t v = 0; v < a.result.positions.size(); ++v)
            ASSERT_EQ(norm(a.result.positions[v] - b.result.positions[v]), 0.0) << "object " << i << ", vertex " << v;
    }
}

TEST(PreviewBuild, CancelStopsEveryObject) {
    const PatternSet set = balls({{20, 0}, {30, 100}});
    std::atomic<int> calls{0};
    EXPECT_THROW(build_preview(set, "felt", 0.8, [&](double) { return ++calls < 5; }), OperationCancelled);
    EXPECT_LE(calls.load(), 8) << "an object went on after the cancel";
}
