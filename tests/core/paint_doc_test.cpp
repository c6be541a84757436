// Paint layers and seams as part of the Document: the recipe ops, their refusals, the project
// file round trip, and paint and seams carried through the modelling ops (refine, smooth, merge,
// cut, symmetrize) with the colours checked at points fixed by geometry, not by earlier output.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pick_color.h"
#include "core/doc/project_file.h"
#include "core/doc/recipe.h"
#include "core/mesh/pick.h"
#include "core/mesh/validate.h"
#include "core/paint/paint_field.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;

namespace {

// Runs one step as the recipe runner does (view and the other actions through run_recipe).
void step(Document& doc, const json& s) {
    if (s.at("op") == "view" || s.at("op") == "pick_color") {
        run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {s}}}, {});
        return;
    }
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
}

void sphere(Document& doc, const std::string& id, Vec3 c, double d, const char* color = "#b07840") {
    step(doc, {{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"center", {c.x, c.y, c.z}}, {"size", {d, d, d}},
               {"edge_mm", d / 25}, {"color", color}});
}

// The painted colour of the object's surface at the world point nearest to p.
Color color_near(const SceneObject& o, Vec3 p) {
    const MeshPicker picker(*o.mesh, o.transform);
    const SurfaceHit h = picker.closest_point(p);
    const PaintField field(*o.mesh, o.base_color, o.paint, 0.25);
    return field.color_at(static_cast<std::uint32_t>(h.face.idx()), h.barycentric);
}

const Color kBrown = parse_color("#b07840"), kBlack = parse_color("#000000"), kCream = parse_color("#e8c89a");

// A sphere of radius 30 at the origin, a black fill of the front cap inside the circle of radius
// 12 (seen from the front), and a cream vertical stripe 4 mm wide down its middle... on the back.
void painted_ball(Document& doc) {
    step(doc, {{"op", "view"}, {"preset", "front"}});
    sphere(doc, "ball", {0, 0, 0}, 60);
    json circle = json::array();
    for (int i = 0; i < 48; ++i) circle.push_back({12 * std::cos(i * M_PI / 24), 12 * std::sin(i * M_PI / 24)});
    step(doc, {{"op", "fill"}, {"region", circle}, {"color", "#000000"}});
    step(doc, {{"op", "view"}, {"preset", "back"}});
    step(doc, {{"op", "paint_curve"}, {"points", {{0, -20}, {0, 0}, {0, 20}}}, {"color", "#e8c89a"}, {"width", 4}});
    step(doc, {{"op", "view"}, {"preset", "front"}});
}

// Points with known colours on that ball (radius r), by construction.
void expect_ball_colours(const SceneObject& o, double r) {
    // The front pole is inside the fill; 20° off it (radius 10.3 < 12) too; 35° off (17.2) not.
    EXPECT_EQ(color_near(o, {0, 0, r}), kBlack);
    EXPECT_EQ(color_near(o, {r * std::sin(0.349), 0, r * std::cos(0.349)}), kBlack);
    EXPECT_EQ(color_near(o, {r * std::sin(0.61), 0, r * std::cos(0.61)}), kBrown);
    // The back pole is on the stripe; 8 mm to the side of it is not.
    EXPECT_EQ(color_near(o, {0, 0, -r}), kCream);
    EXPECT_EQ(color_near(o, {8, 0, -std::sqrt(r * r - 64)}), kBrown);
}

}  // namespace

TEST(PaintDoc, LayersLandOnTheSurfaceWhereTheyWereDrawn) {
    Document doc;
    painted_ball(doc);
    const SceneObject& o = doc.object("ball");
    ASSERT_EQ(o.paint.size(), 2u);
    EXPECT_EQ(o.paint[0].kind, PaintKind::Fill);
    EXPECT_EQ(o.paint[1].kind, PaintKind::Curve);
    // The fill's path lies on the sphere at radius 12 from the view axis, on the front.
    for (const SurfaceAnchor& a : o.paint[0].path) {
        EXPECT_NEAR(norm(a.point), 30, 0.2);
        EXPECT_NEAR(std::hypot(a.point.x, a.point.y), 12, 0.3);
        EXPECT_GT(a.point.z, 0);
    }
    expect_ball_colours(o, 30);
    // Undo takes the layers away one by one.
    doc.undo();
    EXPECT_EQ(doc.object("ball").paint.size(), 1u);
}

TEST(PaintDoc, PaintSurvivesRefineSmoothAndSimplify) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "refine"}, {"object", "ball"}});
    EXPECT_TRUE(validate(*doc.object("ball").mesh).ok);
    expect_ball_colours(doc.object("ball"), 30);
    step(doc, {{"op", "smooth"}, {"object", "ball"}, {"iterations", 2}, {"tangential", true}});
    expect_ball_colours(doc.object("ball"), 30);
    step(doc, {{"op", "simplify"}, {"object", "ball"}, {"ratio", 0.5}});
    EXPECT_TRUE(validate(*doc.object("ball").mesh).ok);
    expect_ball_colours(doc.object("ball"), 30);
}

TEST(PaintDoc, MergeKeepsBothPartsPaint) {
    Document doc;
    painted_ball(doc);
    sphere(doc, "nose", {0, 0, 34}, 16, "#e8c89a");
    step(doc, {{"op", "view"}, {"preset", "right"}});
    // The nose's own paint: a black stroke across it near its tip, drawn from the right view
    // (u = −z), so it lies where z = 40 on the side x > 0: x = √(8² − 6²) at y = 0.
    step(doc, {{"op", "paint_stroke"}, {"object", "nose"}, {"points", {{-40, -3}, {-40, 3}}}, {"color", "#000000"}, {"width", 3}});
    step(doc, {{"op", "view"}, {"preset", "front"}});
    step(doc, {{"op", "merge"}, {"stroke", {{20, 0}, {0, 2}}}, {"blend", false}});
    const SceneObject& m = doc.object("ball");
    EXPECT_TRUE(validate(*m.mesh).ok);
    ASSERT_EQ(m.paint.size(), 3u);
    EXPECT_EQ(color_near(m, {std::sqrt(28.0), 0, 40}), kBlack);  // the nose's stroke
    EXPECT_EQ(color_near(m, {0, 0, -30}), kCream);                // the ball's back stripe
    // The ball's front fill still shows around the nose (it meets the ball at radius 6.4 from
    // the axis; the fill reaches 12).
    EXPECT_EQ(color_near(m, {0, 9, std::sqrt(900.0 - 81)}), kBlack);
}

TEST(PaintDoc, SymmetrizeMirrorsWhatIsOnTheKeptSide) {
    Document doc;
    step(doc, {{"op", "view"}, {"preset", "front"}});
    sphere(doc, "ball", {0, 0, 0}, 60);
    // An eye on the left half only.
    json circle = json::array();
    for (int i = 0; i < 32; ++i) circle.push_back({-12 + 4 * std::cos(i * M_PI / 16), 8 + 4 * std::sin(i * M_PI / 16)});
    step(doc, {{"op", "fill"}, {"region", circle}, {"color", "#000000"}});
    step(doc, {{"op", "symmetrize"}, {"object", "ball"}, {"keep", "left"}});
    const SceneObject& o = doc.object("ball");
    ASSERT_EQ(o.paint.size(), 2u);
    const double z = std::sqrt(900.0 - 144 - 64);
    EXPECT_EQ(color_near(o, {-12, 8, z}), kBlack);
    EXPECT_EQ(color_near(o, {12, 8, z}), kBlack);  // the mirror image
    EXPECT_EQ(color_near(o, {0, 8, 30}), kBrown);
}

TEST(PaintDoc, CutDropsThePaintOfTheRemovedSide) {
    Document doc;
    step(doc, {{"op", "view"}, {"preset", "front"}});
    sphere(doc, "ball", {0, 0, 0}, 60);
    step(doc, {{"op", "paint_stroke"}, {"points", {{-20, 15}, {-10, 15}}}, {"color", "#000000"}, {"width", 3}});
    step(doc, {{"op", "paint_stroke"}, {"points", {{10, -15}, {20, -15}}}, {"color", "#000000"}, {"width", 3}});
    // A horizontal cut; the stroke's right side (walking left to right) is below: keep it.
    step(doc, {{"op", "cut"}, {"stroke", {{-40, 0}, {40, 0}}}, {"keep", "right"}});
    const SceneObject& o = doc.object("ball");
    EXPECT_TRUE(validate(*o.mesh).ok);
    ASSERT_EQ(o.paint.size(), 1u);
    EXPECT_EQ(color_near(o, {15, -15, std::sqrt(900.0 - 225 - 225)}), kBlack);
}

TEST(PaintDoc, BadPaintStepsAreRefusedAndChangeNothing) {
    Document doc;
    step(doc, {{"op", "view"}, {"preset", "front"}});
    sphere(doc, "ball", {0, 0, 0}, 60);
    const auto before = doc.object("ball").paint.size();
    EXPECT_THROW(step(doc, {{"op", "paint_stroke"}, {"points", {{100, 100}, {120, 100}}}, {"color", "#000000"}}), InvalidInput);
    EXPECT_THROW(step(doc, {{"op", "paint_curve"}, {"points", {{0, 0}, {5, 5}}}, {"color", "#000000"}, {"width", -1}}),
                 InvalidInput);
    EXPECT_THROW(step(doc, {{"op", "fill"}, {"region", {{0, 0}, {5, 5}}}, {"color", "#000000"}}), InvalidInput);
    EXPECT_THROW(step(doc, {{"op", "paint_stroke"}, {"points", {{0, 0}, {5, 5}}}, {"color", "picked"}}), InvalidInput);
    EXPECT_THROW(step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "nope"}, {"remove", true}}), InvalidInput);
    EXPECT_EQ(doc.object("ball").paint.size(), before);
}

TEST(PaintDoc, LayerEditsReorderHideRecolourAndMoveControlPoints) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "paint_1"}, {"visible", false}});
    EXPECT_EQ(color_near(doc.object("ball"), {0, 0, 30}), kBrown);
    step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "paint_1"}, {"visible", true}});
    step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "paint_1"}, {"color", "#ff0000"}});
    EXPECT_EQ(color_near(doc.object("ball"), {0, 0, 30}), parse_color("#ff0000"));
    step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "paint_1"}, {"move_to", 1}});
    EXPECT_EQ(doc.object("ball").paint.back().id, "paint_1");
    // Drag the stripe's first control point (back view plane) 10 mm along u: the stripe's end moves.
    const BSplineCurve& c = doc.object("ball").paint.front().curve;
    const Vec2 p0 = c.control_point(0);
    step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "paint_2"}, {"move_point", 0}, {"to", {p0.x + 10, p0.y}}});
    const PaintLayer& l = doc.object("ball").paint.front();
    EXPECT_NEAR(l.curve.control_point(0).x, p0.x + 10, 1e-12);
    // In the back view u runs along −x: the path's first anchor moved to x ≈ −10.
    EXPECT_NEAR(l.path.front().point.x, -10, 1.0);
    step(doc, {{"op", "paint_layer"}, {"object", "ball"}, {"layer", "paint_2"}, {"remove", true}});
    EXPECT_EQ(doc.object("ball").paint.size(), 1u);
}

TEST(PaintDoc, ProjectFileKeepsPaintSeamsAndPatternSettingsExactly) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "seam"}, {"outline", "ball"}});
    step(doc, {{"op", "patterns"}, {"seam_allowance_mm", 8}, {"paper", "Letter"}});
    const auto bytes = project_to_bytes(doc);
    Document back;
    load_project_from_bytes(back, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "mem");
    const SceneObject& a = doc.object("ball");
    const SceneObject& b = back.object("ball");
    ASSERT_EQ(b.paint.size(), a.paint.size());
    for (std::size_t i = 0; i < a.paint.size(); ++i) {
        EXPECT_EQ(b.paint[i].id, a.paint[i].id);
        EXPECT_EQ(b.paint[i].color, a.paint[i].color);
        EXPECT_EQ(b.paint[i].path, a.paint[i].path);
        EXPECT_EQ(b.paint[i].points, a.paint[i].points);
    }
    ASSERT_EQ(b.seams.size(), 1u);
    EXPECT_EQ(b.seams[0].path, a.seams[0].path);
    EXPECT_TRUE(b.seams[0].outline);
    EXPECT_EQ(back.pattern_settings().seam_allowance_mm, 8);
    EXPECT_EQ(back.pattern_settings().paper, Paper::Letter);
    // Save → open → save gives the same bytes.
    EXPECT_EQ(project_to_bytes(back), bytes);
}

TEST(PaintDoc, EyedropperReadsTheSurfaceAndTheEraserFindsTheTopLayer) {
    Document doc;
    painted_ball(doc);
    EXPECT_EQ(pick_surface_color(doc, {0, 0}), kBlack);
    EXPECT_EQ(pick_surface_color(doc, {20, 0}), kBrown);
    EXPECT_THROW(pick_surface_color(doc, {200, 0}), InvalidInput);
    EXPECT_THROW(pick_background_color(doc, {0, 0}), InvalidInput);  // no reference image
    const auto hit = paint_layer_at(doc, {0, 0});
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->layer, "paint_1");
    EXPECT_FALSE(paint_layer_at(doc, {20, 0}).has_value());
}

// Regression: a square fill seen from outside its corners must not flood beyond them (the
// flood's seeds were classified by one segment's line, which calls points past a convex corner
// inside).
TEST(PaintDoc, ASquareFillStaysInsideItsCorners) {
    Document doc;
    step(doc, {{"op", "view"}, {"preset", "front"}});
    sphere(doc, "ball", {0, 0, 0}, 60);
    step(doc, {{"op", "fill"}, {"region", {{-8, -8}, {8, -8}, {8, 8}, {-8, 8}}}, {"color", "#000000"}});
    const SceneObject& o = doc.object("ball");
    auto on_sphere = [](double x, double y) { return Vec3{x, y, std::sqrt(900.0 - x * x - y * y)}; };
    EXPECT_EQ(color_near(o, on_sphere(0, 0)), kBlack);
    EXPECT_EQ(color_near(o, on_sphere(6.5, 6.5)), kBlack);  // inside, by the corner
    for (double x : {-20.0, -12.0, 12.0, 20.0})
        for (double y : {-20.0, -12.0, 12.0, 20.0}) EXPECT_EQ(color_near(o, on_sphere(x, y)), kBrown) << x << ", " << y;
}

// A burst of width changes on one curve (the window's Up/Down) becomes one undo step when run as
// one gesture: the merged step leads from the first state to the last and replays as the last
// step; the stripe's colour follows at a point 3 mm off its middle, inside 8 mm and outside 4 mm.
TEST(PaintDoc, WidthStepsOfOneGestureMergeIntoOneUndoStep) {
    Document doc;
    painted_ball(doc);
    const std::string layer = doc.object("ball").paint[1].id;
    auto width = [&](double w) {
        StepContext ctx;
        return CommandRegistry::builtin().make(
            {{"op", "paint_layer"}, {"object", "ball"}, {"layer", layer}, {"width", w}}, doc, ctx);
    };
    const Vec3 off_middle{-3, 0, -std::sqrt(30.0 * 30 - 9)};  // on the back, 3 mm beside the stripe's line
    EXPECT_EQ(color_near(doc.object("ball"), off_middle), kBrown);
    const std::size_t steps = doc.history().undo_count();
    doc.execute(width(5));
    EXPECT_TRUE(doc.execute_merged(width(6.5)));
    const std::uint64_t state = doc.history().state();
    EXPECT_TRUE(doc.execute_merged(width(8)));
    EXPECT_NE(doc.history().state(), state) << "a merged step is a new state (the title's \"modified\")";
    EXPECT_EQ(doc.history().undo_count(), steps + 1);
    EXPECT_EQ(doc.object("ball").paint[1].width_mm, 8);
    EXPECT_EQ(color_near(doc.object("ball"), off_middle), kCream);
    EXPECT_EQ(doc.history().next_undo()->to_json()["width"], 8);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.object("ball").paint[1].width_mm, 4);
    EXPECT_EQ(color_near(doc.object("ball"), off_middle), kBrown);
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(doc.object("ball").paint[1].width_mm, 8);
    // After an undo nothing merges (the redo list is not empty); another edit of the layer never does.
    ASSERT_TRUE(doc.undo());
    EXPECT_FALSE(doc.execute_merged(width(6)));
    EXPECT_EQ(doc.history().undo_count(), steps + 1);
    StepContext ctx;
    EXPECT_FALSE(doc.execute_merged(CommandRegistry::builtin().make(
        {{"op", "paint_layer"}, {"object", "ball"}, {"layer", layer}, {"visible", false}}, doc, ctx)));
    EXPECT_EQ(doc.history().undo_count(), steps + 2);
}
