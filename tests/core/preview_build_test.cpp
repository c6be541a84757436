// The stuffed preview of a scene (doc/preview_build.h): objects are sewn and stuffed on both
// cores at once. Each object is a closed shell of its own, so nothing one does can change
// another: a scene's preview must give every object exactly (bit for bit) what it gets alone,
// progress must still run forwards to 1, and a cancel must stop every object.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>

#include "cancel_test_support.h"
#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/util/errors.h"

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

}  // namespace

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
