// The sketch → inflate → edit flow through commands, as the GUI and recipes drive it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;

namespace {

void step(Document& doc, const json& s) {
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
    for (const SceneObject& o : doc.objects()) ASSERT_TRUE(validate(o.world_mesh()).ok) << o.id;
}

json circle_points(double r, int n, double cx = 0, double cy = 0) {
    json pts = json::array();
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return pts;
}

}  // namespace

TEST(Sketch, InflateInTheSideViewLandsWhereItWasDrawn) {
    Document doc;
    Camera side;
    side.preset = ViewPreset::Right;  // (u, v) = (−z, y)
    side.target = {5, 0, 0};
    doc.set_camera(side);
    step(doc, {{"op", "sketch"}, {"id", "c"}, {"closed", true}, {"points", circle_points(20, 36, 10, 30)}});
    step(doc, {{"op", "inflate"}, {"id", "ball"}, {"curve", "c"}, {"thickness", 1.0}});
    const Mesh w = doc.object("ball").world_mesh();
    auto [lo, hi] = w.bounds();
    // Centre at u = 10 → z = −10, v = 30 → y = 30, on the plane through the target (x = 5).
    EXPECT_NEAR(0.5 * (lo.z + hi.z), -10, 0.3);
    EXPECT_NEAR(0.5 * (lo.y + hi.y), 30, 0.3);
    EXPECT_NEAR(0.5 * (lo.x + hi.x), 5, 0.3);
    EXPECT_NEAR(hi.x - lo.x, 40, 0.8);
    EXPECT_NEAR(hi.y - lo.y, 40, 0.4);
}

TEST(Sketch, EditingTheCurveOrThicknessRegeneratesAndUndoes) {
    Document doc;
    step(doc, {{"op", "sketch"}, {"id", "c"}, {"closed", true}, {"points", circle_points(25, 24)}});
    step(doc, {{"op", "inflate"}, {"id", "body"}, {"curve", "c"}, {"thickness", 0.8}, {"edge_mm", 2.0}});
    const auto before = project_to_bytes(doc);
    const double depth0 = doc.object("body").mesh->bounds().second.z;

    step(doc, {{"op", "set_thickness"}, {"object", "body"}, {"thickness", 0.4}});
    EXPECT_NEAR(doc.object("body").mesh->bounds().second.z, depth0 / 2, 1e-9);

    // Pull a control point out: the object grows on that side.
    const Vec2 p = doc.curve("c").curve.control_point(0);
    step(doc, {{"op", "curve_edit"}, {"curve", "c"}, {"move", 0}, {"to", {p.x * 1.5, p.y * 1.5}}});
    EXPECT_GT(doc.object("body").mesh->bounds().second.x, 30);
    EXPECT_DOUBLE_EQ(doc.object("body").thickness, 0.4);

    const int n = doc.curve("c").curve.control_point_count();
    step(doc, {{"op", "curve_edit"}, {"curve", "c"}, {"insert_at", 0.3}});
    EXPECT_EQ(doc.curve("c").curve.control_point_count(), n + 1);
    step(doc, {{"op", "curve_edit"}, {"curve", "c"}, {"remove", 2}});
    EXPECT_EQ(doc.curve("c").curve.control_point_count(), n);

    for (int i = 0; i < 4; ++i) doc.undo();
    EXPECT_EQ(project_to_bytes(doc), before);
}

TEST(Sketch, HolesAndBadCurves) {
    Document doc;
    step(doc, {{"op", "sketch"}, {"id", "outer"}, {"closed", true}, {"points", circle_points(30, 30)}});
    step(doc, {{"op", "sketch"}, {"id", "hole"}, {"closed", true}, {"points", circle_points(10, 20)}});
    step(doc, {{"op", "sketch"}, {"id", "line"}, {"closed", false}, {"points", {{-20, -40}, {0, -45}, {20, -40}}}});
    step(doc, {{"op", "inflate"}, {"id", "ring"}, {"curves", {"outer", "hole"}}});
    EXPECT_EQ(validate(doc.object("ring").world_mesh()).genus, 1);
    StepContext ctx;
    const auto& reg = CommandRegistry::builtin();
    EXPECT_THROW(reg.make({{"op", "inflate"}, {"id", "x"}, {"curve", "line"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "inflate"}, {"id", "x"}, {"curve", "nope"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "inflate"}, {"id", "outer"}, {"curve", "hole"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "sketch"}, {"id", "tiny"}, {"closed", true}, {"points", {{0, 0}, {0.1, 0}, {0, 0.1}}}}, doc, ctx),
                 InvalidInput);
    EXPECT_THROW(reg.make({{"op", "set_thickness"}, {"object", "ring"}, {"thickness", -1}}, doc, ctx), InvalidInput);
}

TEST(Sketch, CurvesSurviveTheProjectFile) {
    Document doc;
    step(doc, {{"op", "sketch"}, {"id", "c"}, {"closed", true}, {"points", circle_points(25, 24)}});
    step(doc, {{"op", "inflate"}, {"id", "body"}, {"curve", "c"}, {"edge_mm", 3.0}});
    const auto bytes = project_to_bytes(doc);
    Document back;
    load_project_from_bytes(back, std::string(bytes.begin(), bytes.end()), "mem.etoy");
    EXPECT_EQ(back.curve("c").curve.control_points(), doc.curve("c").curve.control_points());
    EXPECT_EQ(back.object("body").source_curve, "c");
    // Still editable after reopening.
    const Vec2 p = back.curve("c").curve.control_point(1);
    step(back, {{"op", "curve_edit"}, {"curve", "c"}, {"move", 1}, {"to", {p.x + 5, p.y}}});
    EXPECT_NE(back.object("body").mesh.get(), doc.object("body").mesh.get());
}
