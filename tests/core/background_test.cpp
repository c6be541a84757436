// Reference drawings per view (the paper's Figure 2): each view has its own drawing, shown only
// while the camera looks that way; the background step sets, edits and removes one view's drawing
// (undoable), old recipes with one drawing still run, and the project file keeps every drawing
// with its view.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pick_color.h"
#include "core/doc/project_file.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Scene {
    Document doc;
    StepContext ctx;
    Scene() { ctx.input_dir = fs::path(EASYTOY_SOURCE_DIR) / "examples"; }
    void run(const json& s) { doc.execute(CommandRegistry::builtin().make(s, doc, ctx)); }
    void look(ViewPreset preset, double yaw = 0, double zoom = 1, Vec3 target = {}) {
        Camera c;
        c.preset = preset;
        c.yaw_deg = yaw;
        c.zoom = zoom;
        c.target = target;
        doc.set_camera(c);
    }
    const Background* in(ViewPreset preset) const {
        Camera c;
        c.preset = preset;
        return doc.background_in(c);
    }
};

}  // namespace

TEST(ReferenceDrawing, BelongsToTheViewItWasSetIn) {
    Scene s;
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"width_mm", 180}});
    ASSERT_EQ(s.doc.backgrounds().size(), 1u);
    EXPECT_EQ(s.doc.backgrounds()[0].view.preset, ViewPreset::Front);
    ASSERT_TRUE(s.doc.background());
    // Zoom and pan keep it; any other view has none.
    s.look(ViewPreset::Front, 0, 3.5, {10, -4, 7});
    ASSERT_TRUE(s.doc.background());
    EXPECT_EQ(s.doc.background()->width_mm, 180);
    for (ViewPreset p : {ViewPreset::Right, ViewPreset::Back, ViewPreset::Left, ViewPreset::Top, ViewPreset::Bottom}) {
        s.look(p);
        EXPECT_FALSE(s.doc.background()) << to_string(p);
    }
    s.look(ViewPreset::Front, 20);
    EXPECT_FALSE(s.doc.background()) << "a turned view is another view";
    // Front turned by 90° looks the way the right view does.
    s.look(ViewPreset::Front, 90);
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"width_mm", 120}});
    s.look(ViewPreset::Right);
    ASSERT_TRUE(s.doc.background());
    EXPECT_EQ(s.doc.background()->width_mm, 120);
    EXPECT_EQ(s.in(ViewPreset::Front)->width_mm, 180) << "the front drawing stays";
    // The eyedropper picks from the drawing of the view it is used in.
    EXPECT_NO_THROW(pick_background_color(s.doc, {0, 0}));
    s.look(ViewPreset::Back);
    EXPECT_THROW(pick_background_color(s.doc, {0, 0}), InvalidInput);
}

TEST(ReferenceDrawing, OneForEachViewEditedRemovedAndUndone) {
    Scene s;
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"view", "right"}, {"width_mm", 150}});
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"view", "front"}, {"width_mm", 200}});
    s.run({{"op", "background"},
           {"image", "teddy-reference.png"},
           {"view", {{"preset", "back"}}},
           {"width_mm", 90},
           {"visible", false}});
    ASSERT_EQ(s.doc.backgrounds().size(), 3u);
    // Kept in the order of their views, whatever order they were set in.
    EXPECT_EQ(s.doc.backgrounds()[0].view.preset, ViewPreset::Front);
    EXPECT_EQ(s.doc.backgrounds()[1].view.preset, ViewPreset::Back);
    EXPECT_EQ(s.doc.backgrounds()[2].view.preset, ViewPreset::Right);
    EXPECT_FALSE(s.in(ViewPreset::Back)->visible);
    // An edit names its view, or means the current one (front).
    s.run({{"op", "background"}, {"view", "right"}, {"center", {5, 6}}});
    EXPECT_EQ(s.in(ViewPreset::Right)->center, (Vec2{5, 6}));
    s.run({{"op", "background"}, {"width_mm", 210}});
    EXPECT_EQ(s.in(ViewPreset::Front)->width_mm, 210);
    EXPECT_EQ(s.in(ViewPreset::Right)->width_mm, 150);
    const std::vector<Background> three = s.doc.backgrounds();
    s.run({{"op", "background"}, {"view", "right"}, {"remove", true}});
    EXPECT_FALSE(s.in(ViewPreset::Right));
    EXPECT_EQ(s.doc.backgrounds().size(), 2u);
    ASSERT_TRUE(s.doc.undo());
    EXPECT_TRUE(s.doc.backgrounds() == three) << "undo puts it back where it was";
    // Nothing in the top view: an edit there is refused and names the view.
    s.look(ViewPreset::Top);
    try {
        s.run({{"op", "background"}, {"view", "top"}, {"width_mm", 3}});
        ADD_FAILURE() << "no error";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("top view"), std::string::npos) << e.what();
    }
    EXPECT_THROW(s.run({{"op", "background"}, {"view", "sideways"}, {"width_mm", 3}}), InvalidInput);
    EXPECT_THROW(s.run({{"op", "background"}, {"view", 3}, {"width_mm", 3}}), InvalidInput);
}

TEST(ReferenceDrawing, ARecipeWithOneDrawingStillRuns) {
    // Set in the front view, then changed and removed from another view, as recipes did when the
    // one drawing showed in every view.
    Scene s;
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"width_mm", 180}});
    s.look(ViewPreset::Right);
    s.run({{"op", "background"}, {"width_mm", 250.5}});
    EXPECT_EQ(s.in(ViewPreset::Front)->width_mm, 250.5);
    s.run({{"op", "background"}, {"remove", true}});
    EXPECT_TRUE(s.doc.backgrounds().empty());
}

TEST(ReferenceDrawing, TheProjectFileKeepsEveryDrawingWithItsView) {
    Scene s;
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"width_mm", 180}, {"center", {3, 4}}});
    s.run({{"op", "background"}, {"image", "teddy-reference.png"}, {"view", {{"preset", "left"}, {"yaw_deg", 15}}}});
    const auto bytes = project_to_bytes(s.doc);
    Document back;
    load_project_from_bytes(back, std::string(bytes.begin(), bytes.end()), "views.etoy");
    EXPECT_TRUE(back.backgrounds() == s.doc.backgrounds());
    ASSERT_EQ(back.backgrounds().size(), 2u);
    EXPECT_EQ(back.backgrounds()[1].view.preset, ViewPreset::Left);
    EXPECT_EQ(back.backgrounds()[1].view.yaw_deg, 15);
    EXPECT_EQ(project_to_bytes(back), bytes) << "save, open, save gives the same bytes";
}
