// tests/core/darts_test.cpp — flattening a merged toy body split front/back (issue 9: the
// teddy's body came out as two round discs at 80 % strain), built here from primitives merged
// as the sample teddy is: an ellipsoid body, a round head on a narrow neck, two arms and two
// legs, cut along its outline seen from the front.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>

#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/recipe.h"
#include "core/pattern/layout_check.h"
#include "pattern_test_support.h"

using namespace easytoy;
using nlohmann::json;

namespace {

json sphere(const std::string& id, Vec3 c, Vec3 size) {
    return {{"op", "primitive"}, {"id", id},         {"shape", "sphere"}, {"center", {c.x, c.y, c.z}},
            {"size", {size.x, size.y, size.z}}, {"edge_mm", 2.5}, {"color", "#b07840"}};
}

json merge(Vec2 a, Vec2 b) { return {{"op", "merge"}, {"stroke", {{a.x, a.y}, {b.x, b.y}}}}; }

}  // namespace

// Each half of a rounded body is a dome; the most curved dome a front/back split can give, a
// hemisphere, flattens with a free outline at ~12 % mean strain (flatten_test's hemisphere), and
// a flat piece of a curved surface cannot be isometric (> 1 %). The limbs and the neck add
// saddles, not more curvature than the head's dome: a bound of 20 % leaves room for them, and is
// far below what the failed flattening gave (a Tutte disc: 80 %+).
TEST(Darts, MergedBodySplitFrontBackFlattensWithoutFolds) {
    Document doc;
    json steps = json::array({{{"op", "view"}, {"preset", "front"}},
                              sphere("body", {0, 0, 0}, {62, 74, 48}),
                              sphere("head", {0, 57, 0}, {52, 46, 42}),
                              sphere("arm_left", {-32, 12, 4}, {18, 40, 18}),
                              sphere("arm_right", {32, 12, 4}, {18, 40, 18}),
                              {{"op", "transform"}, {"object", "arm_left"}, {"rotate_deg", {0, 0, -35}}},
                              {{"op", "transform"}, {"object", "arm_right"}, {"rotate_deg", {0, 0, 35}}},
                              sphere("leg_left", {-16, -36, 6}, {22, 30, 22}),
                              sphere("leg_right", {16, -36, 6}, {22, 30, 22}),
                              merge({0, 25}, {0, 55}),
                              merge({-15, 12}, {-38, 4}),
                              merge({15, 12}, {38, 4}),
                              merge({-16, -15}, {-16, -42}),
                              merge({16, -15}, {16, -42}),
                              {{"op", "seam"}, {"outline", "body"}}});
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", steps}}, {});
    ASSERT_EQ(doc.objects().size(), 1u);
    const PatternSet set = build_patterns(doc);
    ASSERT_EQ(set.objects.size(), 1u);
    const ObjectPattern& op = set.objects[0];
    ASSERT_EQ(op.cut.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const Patch& p = op.cut.patches[i];
        const FlatPatch& f = op.flats[i];
        SCOPED_TRACE(i);
        const LayoutCheck c = check_layout(p, f.uv);
        EXPECT_EQ(c.flipped_triangles, 0u);
        for (const auto& t : p.triangles) ASSERT_GT(test::flat_area(f.uv, t), 0.0);
        const double mean = test::mean_edge_strain(p, f.uv);
        EXPECT_GT(mean, 0.01);
        EXPECT_LT(mean, 0.20);
        // Not a disc: a disc of the piece's perimeter P has area P²/4π; the body's outline, with
        // its head, arms and legs, encloses much less.
        double perimeter = 0, area = 0;
        const auto& loop = p.boundary_loops[0];
        for (std::size_t k = 0; k < loop.size(); ++k) perimeter += norm(f.uv[loop[(k + 1) % loop.size()]] - f.uv[loop[k]]);
        for (const auto& t : p.triangles) area += test::flat_area(f.uv, t);
        EXPECT_LT(area, 0.8 * perimeter * perimeter / (4 * 3.14159265358979));
        std::printf("merged body half %zu: %zu faces, mean strain %.2f %%, max %.1f %%, area %.0f mm², perimeter %.0f mm, "
                    "flips repaired %d\n",
                    i, p.triangles.size(), 100 * mean, 100 * f.max_edge_strain, area, perimeter, f.flips_repaired);
    }
}
