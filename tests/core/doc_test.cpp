// Document, commands, undo history, recipes and the project file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/part_names.h"
#include "core/doc/project_file.h"
#include "core/doc/recipe.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

void step(Document& doc, const json& s) {
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
    for (const SceneObject& o : doc.objects()) ASSERT_TRUE(validate(o.world_mesh()).ok) << o.id;
}

fs::path temp_dir(const std::string& name) {
    fs::path p = fs::temp_directory_path() / ("easytoy_doc_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

// The scene as bytes: equal bytes mean equal meshes (bit-exact), transforms, colours, camera.
std::vector<std::uint8_t> snapshot(const Document& doc) { return project_to_bytes(doc); }

}  // namespace

TEST(Document, UndoAllGivesTheStartAndRedoAllTheEnd) {
    Document doc;
    const auto start = snapshot(doc);
    std::vector<json> steps = {
        {{"op", "primitive"}, {"id", "body"}, {"shape", "sphere"}, {"center", {0, 0, 0}}, {"size", {60, 70, 50}}, {"edge_mm", 4}},
        {{"op", "primitive"}, {"id", "head"}, {"shape", "sphere"}, {"center", {0, 60, 0}}, {"size", {40, 40, 40}}, {"edge_mm", 4}},
        {{"op", "transform"}, {"object", "head"}, {"translate", {0, 5, 0}}, {"rotate_deg", {0, 30, 0}}, {"scale", 1.1}},
        {{"op", "copy"}, {"object", "head"}, {"id", "head2"}, {"translate", {50, 0, 0}}},
        {{"op", "primitive"}, {"id", "leg"}, {"shape", "cylinder"}, {"center", {0, -40, 0}}, {"size", {15, 30, 15}}, {"edge_mm", 3}},
        {{"op", "delete"}, {"object", "body"}},
        {{"op", "transform"}, {"object", "leg"}, {"scale", {1, 2, 1}}},
    };
    for (const json& s : steps) step(doc, s);
    const auto end = snapshot(doc);
    ASSERT_EQ(doc.objects().size(), 3u);
    EXPECT_EQ(doc.objects()[0].id, "head");
    while (doc.undo()) {
    }
    EXPECT_EQ(snapshot(doc), start);
    EXPECT_TRUE(doc.objects().empty());
    while (doc.redo()) {
    }
    EXPECT_EQ(snapshot(doc), end);
}

TEST(Document, CopySharesTheMeshUntilEdited) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "cube"}, {"size", {10, 10, 10}}, {"edge_mm", 2}});
    step(doc, {{"op", "copy"}, {"object", "a"}, {"id", "b"}, {"translate", {20, 0, 0}}});
    EXPECT_EQ(doc.object("a").mesh.get(), doc.object("b").mesh.get());
    // A transform does not copy the mesh either: only the object's placement changes.
    step(doc, {{"op", "transform"}, {"object", "b"}, {"translate", {0, 5, 0}}});
    EXPECT_EQ(doc.object("a").mesh.get(), doc.object("b").mesh.get());
    auto [lo, hi] = doc.object("b").world_mesh().bounds();
    EXPECT_NEAR(lo.x, 15, 1e-9);
    EXPECT_NEAR(hi.y, 10, 1e-9);
}

TEST(Document, TransformRotatesAboutTheCentre) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "box"}, {"shape", "cube"}, {"center", {100, 0, 0}}, {"size", {40, 10, 10}}, {"edge_mm", 2}});
    step(doc, {{"op", "transform"}, {"object", "box"}, {"rotate_deg", {0, 0, 90}}});
    auto [lo, hi] = doc.object("box").world_mesh().bounds();
    EXPECT_NEAR(lo.x, 95, 1e-9);
    EXPECT_NEAR(hi.x, 105, 1e-9);
    EXPECT_NEAR(lo.y, -20, 1e-9);
    EXPECT_NEAR(hi.y, 20, 1e-9);
    // A mirror keeps the surface outward.
    step(doc, {{"op", "transform"}, {"object", "box"}, {"scale", {-1, 1, 1}}});
    EXPECT_GT(validate(doc.object("box").world_mesh()).volume, 0);
}

TEST(Document, FailedCommandsChangeNothing) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "cube"}, {"size", {10, 10, 10}}, {"edge_mm", 2}});
    const auto before = snapshot(doc);
    StepContext ctx;
    const auto& reg = CommandRegistry::builtin();
    EXPECT_THROW(reg.make({{"op", "primitive"}, {"id", "a"}, {"shape", "cube"}, {"size", {1, 1, 1}}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "primitive"}, {"id", "b"}, {"shape", "cube"}, {"size", {1, 1}}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "primitive"}, {"id", "b"}, {"shape", "cube"}, {"size", {1, 1, 1}}, {"colour", "#fff"}}, doc, ctx),
                 InvalidInput);
    EXPECT_THROW(reg.make({{"op", "transform"}, {"object", "nope"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "transform"}, {"object", "a"}, {"scale", 0}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "patterns"}}, doc, ctx), InvalidInput);  // no object has seams
    EXPECT_THROW(reg.make({{"op", "frobnicate"}}, doc, ctx), InvalidInput);
    EXPECT_EQ(snapshot(doc), before);
    EXPECT_EQ(doc.history().undo_count(), 1u);
}

TEST(Document, ModifiedFollowsUndoAndSave) {
    Document doc;
    EXPECT_FALSE(doc.modified());
    step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "cube"}, {"size", {10, 10, 10}}, {"edge_mm", 2}});
    EXPECT_TRUE(doc.modified());
    doc.undo();
    EXPECT_FALSE(doc.modified());
    doc.redo();
    EXPECT_TRUE(doc.modified());
    doc.mark_saved();
    EXPECT_FALSE(doc.modified());
    doc.undo();
    EXPECT_TRUE(doc.modified());
}

TEST(Document, HistoryStaysWithinItsMemoryBudget) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "sphere"}, {"size", {40, 40, 40}}, {"edge_mm", 2}});
    const std::size_t one_mesh = doc.object("a").mesh->memory_bytes();
    doc.set_history_budget(3 * one_mesh);
    for (int i = 0; i < 10; ++i) {
        step(doc, {{"op", "delete"}, {"object", "a"}});
        step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "sphere"}, {"size", {40, 40, 40}}, {"edge_mm", 2}});
        EXPECT_LE(doc.history_bytes(), 3 * one_mesh + 64 * 1024);
    }
    EXPECT_GT(doc.history().dropped(), 0u);
    EXPECT_TRUE(doc.can_undo());
}

TEST(Document, ListenersHearEveryChange) {
    Document doc;
    std::vector<ChangeKind> heard;
    const int token = doc.subscribe([&](const ChangeEvent& e) { heard.push_back(e.kind); });
    step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "cube"}, {"size", {10, 10, 10}}, {"edge_mm", 2}});
    doc.undo();
    doc.unsubscribe(token);
    doc.redo();
    ASSERT_EQ(heard.size(), 4u);
    EXPECT_EQ(heard[0], ChangeKind::ObjectAdded);
    EXPECT_EQ(heard[2], ChangeKind::ObjectRemoved);
}

TEST(ProjectFile, RoundTripIsExact) {
    const fs::path dir = temp_dir("roundtrip");
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "body"}, {"shape", "sphere"}, {"size", {33.3, 41.7, 29.1}}, {"edge_mm", 3}, {"color", "#a05020"}});
    step(doc, {{"op", "transform"}, {"object", "body"}, {"rotate_deg", {12.5, 7, 3}}});
    Camera cam = doc.camera();
    cam.preset = ViewPreset::Left;
    cam.yaw_deg = 17.25;
    doc.set_camera(cam);
    save_project(doc, dir / "a.etoy");
    EXPECT_FALSE(doc.modified());
    Document back;
    load_project(back, dir / "a.etoy");
    ASSERT_EQ(back.objects().size(), 1u);
    EXPECT_EQ(back.object("body").base_color, (Color{0xa0, 0x50, 0x20}));
    EXPECT_EQ(back.object("body").transform, doc.object("body").transform);
    EXPECT_EQ(back.camera(), doc.camera());
    const TriangleSoup s1 = doc.object("body").mesh->to_soup(), s2 = back.object("body").mesh->to_soup();
    EXPECT_EQ(s1.vertices, s2.vertices);  // bit-exact doubles
    EXPECT_EQ(s1.triangles, s2.triangles);
    save_project(back, dir / "b.etoy");
    std::ifstream a(dir / "a.etoy", std::ios::binary), b(dir / "b.etoy", std::ios::binary);
    std::string ba((std::istreambuf_iterator<char>(a)), {}), bb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(ba, bb);  // save, open, save gives the same bytes
    fs::remove_all(dir);
}

TEST(ProjectFile, RefusesBadFilesAndLeavesTheDocumentAlone) {
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "keep"}, {"shape", "cube"}, {"size", {10, 10, 10}}, {"edge_mm", 2}});
    const auto before = snapshot(doc);
    EXPECT_THROW(load_project_from_bytes(doc, "", "empty.etoy"), IoError);
    EXPECT_THROW(load_project_from_bytes(doc, "PK\x03\x04garbage", "garbage.etoy"), IoError);
    EXPECT_THROW(load_project(doc, "/nonexistent/x.etoy"), IoError);
    // What project_to_bytes writes loads back (the version refusal is tested in recipes/project.sh,
    // which builds an archive by hand).
    Document other;
    auto bytes = project_to_bytes(other);
    EXPECT_NO_THROW(load_project_from_bytes(other, std::string(bytes.begin(), bytes.end()), "ok.etoy"));
    EXPECT_EQ(snapshot(doc), before);
}

// A one-entry zip archive written byte by byte, whose headers claim `claimed` uncompressed bytes
// for `data` (compression `method`: 0 stored, 8 deflate, 12 bzip2); the CRC is not checked before
// the sizes are.
std::string zip_claiming(std::uint16_t method, const std::string& data, std::uint32_t claimed) {
    std::string z;
    auto u16 = [&](std::uint16_t v) { z += char(v & 0xFF), z += char(v >> 8); };
    auto u32 = [&](std::uint32_t v) { u16(std::uint16_t(v & 0xFFFF)), u16(std::uint16_t(v >> 16)); };
    const std::string name = "document.json";
    const auto size = static_cast<std::uint32_t>(data.size());
    auto fields = [&] {  // from "version needed" to "extra length", same in both headers
        u16(20), u16(0), u16(method), u16(0), u16(0x21), u32(0), u32(size), u32(claimed);
        u16(static_cast<std::uint16_t>(name.size())), u16(0);
    };
    u32(0x04034b50), fields(), z += name, z += data;
    const auto cd = static_cast<std::uint32_t>(z.size());
    u32(0x02014b50), u16(20), fields(), u16(0), u16(0), u16(0), u32(0), u32(0), z += name;
    const auto cd_size = static_cast<std::uint32_t>(z.size()) - cd;
    u32(0x06054b50), u16(0), u16(0), u16(1), u16(1), u32(cd_size), u32(cd), u16(0);
    return z;
}

TEST(ProjectFile, HeaderSizesCannotMakeAFewBytesAllocateGigabytes) {
    // 1 GB claimed for 10 bytes: the reader must refuse before allocating (default limits allow
    // 2 GiB entries, so only the bound by the compressed size stops it).
    Document doc;
    step(doc, {{"op", "primitive"}, {"id", "keep"}, {"shape", "cube"}, {"size", {10, 10, 10}}, {"edge_mm", 2}});
    const auto before = snapshot(doc);
    auto refusal = [&](const std::string& bytes) {
        try {
            load_project_from_bytes(doc, bytes, "hostile.etoy");
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string ten(10, 'x');
    EXPECT_NE(refusal(zip_claiming(0, ten, 1u << 30)).find("stored, but its two sizes differ"), std::string::npos);
    EXPECT_NE(refusal(zip_claiming(8, ten, 1u << 30)).find("claims 1073741824 bytes from 10 compressed bytes"),
              std::string::npos);
    EXPECT_NE(refusal(zip_claiming(12, ten, 100)).find("compression method 12"), std::string::npos);
    // The writer's archives (deflate) are far inside the bound.
    const auto bytes = project_to_bytes(doc);
    Document other;
    EXPECT_NO_THROW(load_project_from_bytes(other, std::string(bytes.begin(), bytes.end()), "ok.etoy"));
    EXPECT_EQ(snapshot(doc), before);
}

TEST(Recipe, RefusesPathsOutsideTheOutFolder) {
    const fs::path out = "/tmp/out";
    EXPECT_EQ(resolve_output_path(out, "a/b.glb"), out / "a/b.glb");
    EXPECT_THROW(resolve_output_path(out, "/etc/passwd"), InvalidInput);
    EXPECT_THROW(resolve_output_path(out, "../x.glb"), InvalidInput);
    EXPECT_THROW(resolve_output_path(out, "a/../../x.glb"), InvalidInput);
    EXPECT_THROW(resolve_output_path(out, ""), InvalidInput);
}

TEST(Recipe, ErrorsNameTheStepAndTheOp) {
    Document doc;
    RecipeOptions o;
    o.out_dir = temp_dir("recipe_errors");
    auto run = [&](const json& steps) { run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", steps}}, o); };
    try {
        run(json::array({{{"op", "view"}, {"preset", "front"}}, {{"op", "primitive"}, {"id", "a"}, {"shape", "blob"}, {"size", {1, 1, 1}}}}));
        FAIL();
    } catch (const RecipeError& e) {
        EXPECT_EQ(e.step(), 2);
        EXPECT_STREQ(e.what(), "step 2 (primitive): unknown shape \"blob\" (sphere, cylinder, cube or cone)");
    }
    try {
        run(json::array({{{"op", "primitive"}, {"id", "z"}, {"shape", "cube"}, {"size", {1, 1, 1}}}, {{"op", "frobnicate"}}}));
        FAIL();
    } catch (const RecipeError& e) {
        EXPECT_STREQ(e.what(), "step 2 (frobnicate): unknown op \"frobnicate\"");
        EXPECT_FALSE(doc.find_object("z"));  // checked before anything ran
    }
    EXPECT_THROW(parse_recipe("{\"steps\": []}", "r.json"), RecipeError);
    EXPECT_THROW(parse_recipe("{\"easytoy_recipe\": 1, \"steps\": [", "r.json"), RecipeError);
    fs::remove_all(o.out_dir);
}

TEST(Document, TheReferenceImageIsSetResizedAndRemovedWithUndo) {
    Document doc;
    StepContext ctx;
    ctx.input_dir = fs::path(EASYTOY_SOURCE_DIR) / "examples";
    auto run = [&](const json& s) { doc.execute(CommandRegistry::builtin().make(s, doc, ctx)); };
    run({{"op", "background"}, {"image", "teddy-reference.png"}, {"width_mm", 180}});
    ASSERT_TRUE(doc.background());
    EXPECT_EQ(doc.background()->file_name, "teddy-reference.png");
    EXPECT_GT(doc.background()->width_px, 0);
    run({{"op", "background"}, {"width_mm", 250.5}});
    EXPECT_EQ(doc.background()->width_mm, 250.5);
    run({{"op", "background"}, {"remove", true}});
    EXPECT_FALSE(doc.background());
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.background());
    EXPECT_EQ(doc.background()->width_mm, 250.5) << "undo brings the image back as it was";
    auto refused = [&](const json& s, const std::string& text) {
        const std::vector<Background> before = doc.backgrounds();
        try {
            run(s);
            ADD_FAILURE() << "no error for " << s.dump();
        } catch (const InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
        EXPECT_TRUE(doc.backgrounds() == before);
    };
    refused({{"op", "background"}, {"remove", true}, {"width_mm", 3}}, "give no other field with it");
    run({{"op", "background"}, {"remove", true}});
    refused({{"op", "background"}, {"remove", true}}, "there is no reference image to remove");
}

// The part op (the Parts dock): a rename keeps the part where it is in the list, with its seams
// and paint; show/hide is one undo step; bad names are refused and change nothing.
TEST(Document, PartsAreRenamedAndHiddenInPlaceWithUndo) {
    Document doc;
    for (const char* id : {"a", "b", "c"})
        step(doc, {{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"size", {20, 20, 20}}, {"edge_mm", 3}});
    step(doc, {{"op", "seam"}, {"outline", "b"}});
    const auto before = snapshot(doc);
    step(doc, {{"op", "part"}, {"object", "b"}, {"name", "head"}});
    ASSERT_EQ(doc.objects().size(), 3u);
    EXPECT_EQ(doc.objects()[1].id, "head");  // in place, not moved to the end
    EXPECT_EQ(doc.objects()[1].seams.size(), 1u);
    EXPECT_EQ(doc.find_object("b"), nullptr);
    step(doc, {{"op", "part"}, {"object", "head"}, {"visible", false}});
    EXPECT_FALSE(doc.object("head").visible);
    doc.undo();
    EXPECT_TRUE(doc.object("head").visible);
    doc.undo();
    EXPECT_EQ(snapshot(doc), before);
    doc.redo();
    EXPECT_EQ(doc.objects()[1].id, "head");
    // Refusals: a taken name, an empty one, a line break, neither field, an unknown part.
    StepContext ctx;
    const auto& reg = CommandRegistry::builtin();
    const auto now = snapshot(doc);
    EXPECT_THROW(reg.make({{"op", "part"}, {"object", "head"}, {"name", "a"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "part"}, {"object", "head"}, {"name", ""}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "part"}, {"object", "head"}, {"name", "ear\nleft"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "part"}, {"object", "head"}}, doc, ctx), InvalidInput);
    EXPECT_THROW(reg.make({{"op", "part"}, {"object", "nope"}, {"visible", true}}, doc, ctx), InvalidInput);
    EXPECT_EQ(snapshot(doc), now);
}

// Default names a person reads (issue 21): Body, Head, Part 3…, numbered with a space; a merged
// part counts as the parts it was made of; a copy goes on with its series.
TEST(PartNames, NewPartsAreBodyHeadThenNumbered) {
    Document doc;
    EXPECT_EQ(sketched_part_name(doc), "Body");
    auto ball = [&](const std::string& id, double x) {
        step(doc, {{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"center", {x, 0, 0}}, {"size", {20, 20, 20}}, {"edge_mm", 4}});
    };
    // Sketched and inflated as in the window (the default names are the ids of the parts).
    step(doc, {{"op", "sketch"}, {"id", "a"}, {"closed", true}, {"points", {{-40, -20}, {0, -20}, {0, 20}, {-40, 20}}}});
    step(doc, {{"op", "inflate"}, {"id", sketched_part_name(doc)}, {"curve", "a"}, {"edge_mm", 3}});
    EXPECT_EQ(doc.objects().back().id, "Body");
    EXPECT_EQ(sketched_part_name(doc), "Head");
    step(doc, {{"op", "sketch"}, {"id", "b"}, {"closed", true}, {"points", {{-10, -15}, {30, -15}, {30, 15}, {-10, 15}}}});
    step(doc, {{"op", "inflate"}, {"id", sketched_part_name(doc)}, {"curve", "b"}, {"edge_mm", 3}});
    EXPECT_EQ(doc.objects().back().id, "Head");
    EXPECT_EQ(sketched_part_name(doc), "Part 3");
    // The head merged into the body: still two parts' worth, so the ear is Part 3, not Head.
    step(doc, {{"op", "merge"}, {"stroke", {{-30, 0}, {20, 0}}}});
    ASSERT_EQ(doc.objects().size(), 1u);
    EXPECT_EQ(doc.objects().front().id, "Body");
    EXPECT_EQ(sketched_part_name(doc), "Part 3");
    ball("Part 3", 40);
    EXPECT_EQ(sketched_part_name(doc), "Part 4");
    // A name the user took moves the default on.
    step(doc, {{"op", "part"}, {"object", "Part 3"}, {"name", "Part 4"}});
    EXPECT_EQ(sketched_part_name(doc), "Part 5");
    EXPECT_EQ(readable_unique_name(doc, "Sphere"), "Sphere");
    EXPECT_EQ(readable_unique_name(doc, "Body"), "Body 2");
    EXPECT_EQ(copy_name(doc, "Body"), "Body 2");
    EXPECT_EQ(copy_name(doc, "Part 4"), "Part 5");
    ball("Ear", 80);
    ball("Ear 2", 120);
    EXPECT_EQ(copy_name(doc, "Ear 2"), "Ear 3");
    EXPECT_EQ(copy_name(doc, "Ear"), "Ear 3");
}
