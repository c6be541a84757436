// tests/core/darts_test.cpp — flattening a merged toy body split front/back (issue 9: the
// teddy's body came out as two round discs at 80 % strain), built here from primitives merged
// as the sample teddy is: an ellipsoid body, a round head on a narrow neck, two arms and two
// legs, cut along its outline seen from the front.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/recipe.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/piece.h"
#include "core/pattern/sim_mesh.h"
#include "pattern_test_support.h"

using namespace easytoy;
using nlohmann::json;

namespace {

json sphere(const std::string& id, Vec3 c, Vec3 size) {
    return {{"op", "primitive"}, {"id", id},         {"shape", "sphere"}, {"center", {c.x, c.y, c.z}},
            {"size", {size.x, size.y, size.z}}, {"edge_mm", 2.5}, {"color", "#b07840"}};
}

bool same_seam(const Seam& a, const Seam& b) {
    return a.id == b.id && a.closed == b.closed && a.outline == b.outline && a.points == b.points && a.path == b.path;
}

// What sewing needs of every seam of `op`: its sides (both edges of a seam between two pieces,
// or the two legs of a dart) are one curve on the model, so the same length in 3D; cut flat, they
// must agree within `sides_apart` (issue 9: 0.3 %). Each may be longer than in 3D by what ARAP
// gives the outline of a curved piece (a hemisphere's, alone, ~39 %), up to flatten_patches'
// limit of 30 % (the springs give ~0.3 % more), but never shorter than 3D by more than a few %.
void expect_seams_sew(const ObjectPattern& op, const char* what, double sides_apart = 0.003) {
    for (const SeamSides& s : seam_sides(op.cut.patches, op.flats)) {
        if (s.sides.size() < 2) continue;
        double lo = 1e300, hi = 0;
        for (const SeamSide& side : s.sides) {
            EXPECT_NEAR(side.space_mm, s.sides[0].space_mm, 1e-6 * side.space_mm) << what << ", seam " << s.seam;
            EXPECT_GE(side.flat_mm / side.space_mm, 0.97) << what << ", seam " << s.seam;
            EXPECT_LE(side.flat_mm / side.space_mm, 1.31) << what << ", seam " << s.seam;
            lo = std::min(lo, side.flat_mm);
            hi = std::max(hi, side.flat_mm);
        }
        EXPECT_LE(hi / lo - 1, sides_apart) << what << ", seam " << s.seam;
        std::printf("%s, seam %d: %zu sides, 3D %.2f mm, flat %.2f .. %.2f mm (%.3f %% apart, %+.2f %% of 3D)\n", what, s.seam,
                    s.sides.size(), s.sides[0].space_mm, lo, hi, 100 * (hi / lo - 1), 100 * (hi / s.sides[0].space_mm - 1));
    }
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
    expect_seams_sew(op, "merged body");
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

// The suggest_cut op on a 60 mm sphere split front/back: the dart goes from the outline seam
// into the middle of the front half (the pole of that hemisphere, where its flattened strain
// peaks), and that half then lies flatter: a dart is a wedge the flat piece no longer has to
// stretch across (flatten_test: a slit to the pole of a hemisphere halves its strain). Undo
// gives the seams back as they were; a bad piece number is refused, the document unchanged.
TEST(Darts, SuggestCutOpAddsADartThatRelievesTheHemisphere) {
    Document doc;
    json steps = json::array({{{"op", "view"}, {"preset", "front"}},
                              {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"center", {0, 0, 0}},
                               {"size", {60, 60, 60}}, {"edge_mm", 1.5}},
                              {{"op", "seam"}, {"outline", "ball"}}});
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", steps}}, {});
    const PatternSet before = build_patterns(doc);
    ASSERT_EQ(before.objects[0].flats.size(), 2u);
    const double strain_before = before.objects[0].flats[0].mean_edge_strain;

    EXPECT_THROW(run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {{{"op", "suggest_cut"}, {"object", "ball"}, {"piece", 3}}}}}, {}),
                 std::exception);
    ASSERT_EQ(doc.objects()[0].seams.size(), 1u);

    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {{{"op", "suggest_cut"}, {"object", "ball"}, {"piece", 1}}}}}, {});
    const SceneObject& o = doc.objects()[0];
    ASSERT_EQ(o.seams.size(), 2u);
    const Seam& dart = o.seams[1];
    EXPECT_FALSE(dart.closed);
    // It starts on the outline seam (the same anchor) and ends inside the front or back half, on the
    // sphere, at least a third of the way to that half's pole (the hemisphere's strain peak).
    EXPECT_TRUE(std::any_of(o.seams[0].path.begin(), o.seams[0].path.end(),
                            [&](const SurfaceAnchor& a) { return a == dart.path.front(); }));
    const Vec3 tip = dart.path.back().point;
    EXPECT_NEAR(norm(tip), 30.0, 0.1);
    EXPECT_GT(std::abs(tip.z), 10.0);

    const PatternSet after = build_patterns(doc);
    const ObjectPattern& op = after.objects[0];
    ASSERT_EQ(op.cut.patches.size(), 2u);  // a dart splits nothing
    // The darted half: the one whose boundary has the dart (seam 1) on it.
    std::size_t darted = 2;
    for (std::size_t i = 0; i < 2; ++i)
        for (const auto& l : op.cut.patches[i].boundary_seam)
            if (std::find(l.begin(), l.end(), 1) != l.end()) darted = i;
    ASSERT_LT(darted, 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const LayoutCheck c = check_layout(op.cut.patches[i], op.flats[i].uv);
        EXPECT_EQ(c.flipped_triangles, 0u);
    }
    expect_seams_sew(before.objects[0], "60 mm sphere");
    // NOT yet the 0.3 % target: the outline seam's side on the darted half comes out 0.7 % short
    // of the other (its outline folds at the dart's mouth and the repair straightens it).
    expect_seams_sew(op, "60 mm sphere with a dart");
    const double strain_after = op.flats[darted].mean_edge_strain;
    EXPECT_LT(strain_after, strain_before);
    std::printf("60 mm sphere, front half: mean strain %.2f %% -> %.2f %% with the dart (%zu anchors)\n", 100 * strain_before,
                100 * strain_after, dart.path.size());

    doc.undo();
    EXPECT_EQ(doc.objects()[0].seams.size(), 1u);
}

// patterns with auto_darts on the same front/back sphere (a coarser mesh, to keep it quick): each
// half is a hemisphere at ~11 % mean strain, far over the 3 % target, so each gets darts while
// they lower its strain (at most 3). The worst piece ends lower than without darts (the single
// dart above already shows a slit to the pole relieves a hemisphere), the darts are ordinary
// open seams starting on the outline, and undo gives back exactly the one outline seam.
TEST(Darts, PatternsAutoDartsLowersTheWorstStrainInOneUndoStep) {
    Document doc;
    json steps = json::array({{{"op", "view"}, {"preset", "front"}},
                              {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"center", {0, 0, 0}},
                               {"size", {60, 60, 60}}, {"edge_mm", 2.5}},
                              {{"op", "seam"}, {"outline", "ball"}}});
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", steps}}, {});
    const Seam outline = doc.objects()[0].seams.at(0);
    auto worst = [](const PatternSet& s) {
        double w = 0;
        for (const FlatPatch& f : s.objects.at(0).flats) w = std::max(w, f.mean_edge_strain);
        return w;
    };
    // Each half's strain, by the side of z = 0 its piece lies on (the patch order of a new cut is
    // not promised).
    auto by_half = [](const PatternSet& s) {
        std::array<double, 2> out{0, 0};
        const ObjectPattern& op = s.objects.at(0);
        for (std::size_t i = 0; i < op.cut.patches.size(); ++i) {
            double z = 0;
            for (const Vec3& q : op.cut.patches[i].positions) z += q.z;
            out[z > 0 ? 0 : 1] = op.flats[i].mean_edge_strain;
        }
        return out;
    };
    const PatternSet undarted = build_patterns(doc);
    const double worst_before = worst(undarted);
    const std::array<double, 2> half_before = by_half(undarted);
    EXPECT_GT(worst_before, 0.05);  // a hemisphere cannot lie within a few percent

    std::vector<std::string> warnings;
    RecipeOptions options;
    options.on_step = [&](const StepReport& r) { warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end()); };
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {{{"op", "patterns"}, {"auto_darts", true}}}}}, options);
    EXPECT_TRUE(doc.pattern_settings().auto_darts);
    const SceneObject& o = doc.objects()[0];
    ASSERT_GE(o.seams.size(), 2u);
    ASSERT_LE(o.seams.size(), 1u + 2 * 3);  // at most 3 darts a piece
    EXPECT_TRUE(same_seam(o.seams[0], outline));
    for (std::size_t k = 1; k < o.seams.size(); ++k) {
        SCOPED_TRACE(k);
        EXPECT_FALSE(o.seams[k].closed);
        EXPECT_GE(o.seams[k].path.size(), 2u);
        // Its border end is an anchor of the outline or of a dart before it (a piece's border).
        bool on_border = false;
        for (std::size_t j = 0; j < k; ++j)
            on_border = on_border || std::any_of(o.seams[j].path.begin(), o.seams[j].path.end(),
                                                 [&](const SurfaceAnchor& a) { return a == o.seams[k].path.front(); });
        EXPECT_TRUE(on_border);
        EXPECT_NEAR(norm(o.seams[k].path.back().point), 30.0, 0.1);  // the tip on the sphere
    }
    const PatternSet after = build_patterns(doc);
    ASSERT_EQ(after.objects[0].cut.patches.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(check_layout(after.objects[0].cut.patches[i], after.objects[0].flats[i].uv).flipped_triangles, 0u);
    const double worst_after = worst(after);
    EXPECT_LT(worst_after, worst_before);
    // A dart is judged by every piece it moves: the half sewn to a darted one must not end more
    // strained than it was (the darts used to be kept for their own piece alone, and the other
    // half rose from 10.9 % to 13.3 %).
    const std::array<double, 2> half_after = by_half(after);
    for (int h = 0; h < 2; ++h) {
        EXPECT_LE(half_after[h], half_before[h] + 1e-4) << "half " << h;
        std::printf("60 mm sphere, auto_darts: half %d %.2f %% -> %.2f %%\n", h, 100 * half_before[h], 100 * half_after[h]);
    }
    // The sphere is symmetric about z = 0, the plane of its outline: the two halves are mirror
    // images, so each dart comes with its image on the other half and the halves stay twins (the
    // same strain, the same area).
    EXPECT_EQ((o.seams.size() - 1) % 2, 0u) << "darts come in mirrored pairs";
    EXPECT_NEAR(half_after[0], half_after[1], 0.002);
    {
        const ObjectPattern& op = after.objects[0];
        const double a0 = fabric_area_mm2({op.cut.patches[0]}), a1 = fabric_area_mm2({op.cut.patches[1]});
        EXPECT_NEAR(a0, a1, 0.005 * a0);
    }
    // One report per piece over the target, naming it.
    const auto reports = std::count_if(warnings.begin(), warnings.end(),
                                       [](const std::string& w) { return w.rfind("auto_darts: ball ", 0) == 0; });
    EXPECT_EQ(reports, 2);
    for (const std::string& w : warnings) std::printf("  %s\n", w.c_str());
    std::printf("60 mm sphere, auto_darts: worst mean strain %.2f %% -> %.2f %% with %zu darts\n", 100 * worst_before,
                100 * worst_after, o.seams.size() - 1);

    doc.undo();
    ASSERT_EQ(doc.objects()[0].seams.size(), 1u);
    EXPECT_TRUE(same_seam(doc.objects()[0].seams[0], outline));
    EXPECT_FALSE(doc.pattern_settings().auto_darts);
    doc.redo();
    EXPECT_GE(doc.objects()[0].seams.size(), 2u);
}

// Diagnostic, not run by default: the sample teddy up to its seams, then its pieces: slivers
// (triangles lower than 1e-3 of the mean edge) on and off each piece's outline, and its seams.
TEST(Darts, DISABLED_TeddySeams) {
    std::ifstream in(std::string(EASYTOY_SOURCE_DIR) + "/examples/teddy.json");
    json recipe = json::parse(in);
    json steps = json::array();
    for (const json& s : recipe["steps"]) {
        if (s["op"] == "patterns") break;
        if (s["op"] != "export" && s["op"] != "save") steps.push_back(s);
    }
    recipe["steps"] = steps;
    Document doc;
    run_recipe(doc, recipe, {});
    const PatternSet set = build_patterns(doc);
    for (const ObjectPattern& op : set.objects) {
        for (std::size_t i = 0; i < op.cut.patches.size(); ++i) {
            const Patch& p = op.cut.patches[i];
            double edge = 0;
            for (const auto& t : p.triangles) edge += norm(p.positions[t[1]] - p.positions[t[0]]);
            edge /= static_cast<double>(p.triangles.size());
            std::vector<char> rim(p.positions.size(), 0);
            for (std::uint32_t v : p.boundary_loops[0]) rim[v] = 1;
            int on = 0, off = 0, short_rim = 0;
            double min_h = 1e300;
            for (const auto& t : p.triangles) {
                const double a2 = norm(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
                double h = 1e300;
                for (int k = 0; k < 3; ++k) h = std::min(h, a2 / norm(p.positions[t[(k + 1) % 3]] - p.positions[t[k]]));
                min_h = std::min(min_h, h / edge);
                if (h < 1e-3 * edge) (rim[t[0]] || rim[t[1]] || rim[t[2]] ? on : off)++;
            }
            const auto& loop = p.boundary_loops[0];
            const SceneObject& so = doc.object(op.object);
            int near_anchor = 0;
            for (std::size_t k = 0; k < loop.size(); ++k)
                if (norm(p.positions[loop[k]] - p.positions[loop[(k + 1) % loop.size()]]) < 0.05 * edge) {
                    ++short_rim;
                    double d = 1e300;
                    for (const SurfaceAnchor& a : so.seams[0].path) d = std::min(d, norm(a.point - p.positions[loop[k]]));
                    if (d < 0.5 * edge) ++near_anchor;
                }
            std::printf("  %zu anchors, %zu rim edges, short ones near an anchor %d\n", so.seams[0].path.size(), loop.size(), near_anchor);
            std::printf("%s %zu: %zu faces, mean edge %.3f mm, slivers on rim %d, inside %d, min height %.2e edge, short rim edges %d, "
                        "strain %.2f %%, flips repaired %d, iterations %d\n",
                        op.object.c_str(), i, p.triangles.size(), edge, on, off, min_h, short_rim, 100 * op.flats[i].mean_edge_strain,
                        op.flats[i].flips_repaired, op.flats[i].iterations);
        }
        for (const SeamSides& s : seam_sides(op.cut.patches, op.flats))
            for (const SeamSide& side : s.sides)
                std::printf("  seam %d patch %d: 3D %.2f flat %.2f (%+.2f %%)\n", s.seam, side.patch, side.space_mm, side.flat_mm,
                            100 * (side.flat_mm / side.space_mm - 1));
    }
}
