// tests/core/pattern_cache_test.cpp — the document's pattern cache (doc/pattern_cache) and the
// painted texture printed inside the pieces (PatternSettings::print_texture).
//
// The ball: a blue sphere of radius 30 with a red square 30 mm wide filled on its front, cut along
// its outline seen from the front into a front and a back hemisphere. Expected colours come from
// that geometry: the middle of the front piece is the middle of the red square (the square
// reaches ~30° from the pole, ~15 mm on the flat piece), its rim and all of the back are blue.
#include <gtest/gtest.h>

#include <stb/stb_image.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/pattern_cache.h"
#include "core/doc/recipe.h"
#include "core/doc/surface_json.h"
#include "core/pattern/pattern_png.h"
#include "core/pattern/pattern_sheet.h"
#include "core/pattern/piece_shape.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;

namespace {

void step(Document& doc, const json& s) {
    if (s.at("op") == "view") {
        run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {s}}}, {});
        return;
    }
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
}

void painted_ball(Document& doc) {
    step(doc, {{"op", "view"}, {"preset", "front"}});
    step(doc, {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {60, 60, 60}}, {"edge_mm", 2.5},
               {"color", "#0000ff"}});
    step(doc, {{"op", "fill"}, {"region", {{-15, -15}, {15, -15}, {15, 15}, {-15, 15}}}, {"color", "#ff0000"}});
    step(doc, {{"op", "seam"}, {"outline", "ball"}});
}

struct Image {
    int w = 0, h = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> px{nullptr, stbi_image_free};
    Color at(double x_mm, double y_mm, double sheet_h_mm, double px_per_mm) const {
        const int x = static_cast<int>(std::lround(x_mm * px_per_mm));
        const int y = static_cast<int>(std::lround((sheet_h_mm - y_mm) * px_per_mm));
        EXPECT_TRUE(x >= 0 && y >= 0 && x < w && y < h) << x << "," << y;
        const unsigned char* p = px.get() + 3 * (static_cast<std::size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1));
        return {p[0], p[1], p[2]};
    }
};

Image decode(const std::string& png) {
    Image im;
    int channels = 0;
    im.px.reset(stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), static_cast<int>(png.size()),
                                      &im.w, &im.h, &channels, 3));
    EXPECT_TRUE(im.px);
    return im;
}

bool reddish(Color c) { return c.r > 200 && c.g < 60 && c.b < 60; }
bool bluish(Color c) { return c.b > 200 && c.r < 60 && c.g < 60; }

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST(PatternCache, ExportsReuseThePatternsStep) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "patterns"}, {"seam_allowance_mm", 7}});
    ASSERT_TRUE(doc.pattern_cache());
    const auto built = doc.pattern_cache()->set;
    // Built with the step's own settings (7 mm), so the exports find it.
    EXPECT_EQ(cached_patterns(doc), built);
    EXPECT_EQ(cached_patterns(doc), built);
    // Settings that only matter when writing keep it; one that shapes the pieces does not.
    step(doc, {{"op", "patterns"}, {"paper", "Letter"}, {"one_piece_per_page", true}});
    EXPECT_EQ(cached_patterns(doc), built);
    step(doc, {{"op", "patterns"}, {"seam_allowance_mm", 10}});
    const auto wider = cached_patterns(doc);
    EXPECT_NE(wider, built);
    // The cutting line moved out by the 3 mm added: the allowance of a hemisphere of radius ~30
    // grows in area by about the perimeter times 3 mm.
    const auto area = [](const PatternSet& s) { return polygon_area(s.pieces[0].allowance); };
    const double perimeter = polygon_perimeter(built->pieces[0].outline);
    EXPECT_NEAR(area(*wider) - area(*built), 3 * perimeter + 3.14159 * (100 - 49), 0.03 * 3 * perimeter);
    // Undo restores the 7 mm: rebuilt or not, the answer equals a fresh build.
    doc.undo();
    const auto back = cached_patterns(doc);
    EXPECT_NEAR(area(*back), area(*built), 1e-9);
}

TEST(PatternCache, SeamEditAfterPatternsReachesTheExport) {
    // The recipe runner: patterns, export, a new seam, export again.
    const auto out = std::filesystem::temp_directory_path() / ("easytoy_cache_" + std::to_string(::getpid()));
    std::filesystem::create_directories(out);
    Document doc;
    const json recipe = {{"easytoy_recipe", 1},
                         {"steps",
                          {{{"op", "view"}, {"preset", "front"}},
                           {{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {60, 60, 60}}, {"edge_mm", 3}},
                           {{"op", "seam"}, {"outline", "ball"}},
                           {{"op", "patterns"}},
                           {{"op", "export"}, {"path", "two.json"}},
                           {{"op", "view"}, {"preset", "top"}},
                           {{"op", "seam"}, {"outline", "ball"}},
                           {{"op", "export"}, {"path", "four.json"}}}}};
    RecipeOptions o;
    o.out_dir = out;
    run_recipe(doc, recipe, o);
    const json two = json::parse(read(out / "two.json")), four = json::parse(read(out / "four.json"));
    EXPECT_EQ(two["pieces"].size(), 2u);
    EXPECT_EQ(four["pieces"].size(), 4u);  // front/back × top/bottom: four quarter spheres
    EXPECT_EQ(two["seams"].size(), 1u);
    EXPECT_EQ(four["seams"].size(), 2u);
    // And the cache now holds the four-piece set.
    EXPECT_EQ(cached_patterns(doc)->pieces.size(), 4u);
    std::filesystem::remove_all(out);
}

TEST(PatternCache, PaintAndTransformInvalidateTheCameraDoesNot) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "patterns"}});
    const auto a = cached_patterns(doc);
    // Painting the ball changes the fabric colours it reads.
    step(doc, {{"op", "fill"}, {"region", {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}}, {"color", "#00ff00"}});
    const auto b = cached_patterns(doc);
    EXPECT_NE(a, b);
    // A camera move is not an input.
    step(doc, {{"op", "view"}, {"preset", "left"}});
    EXPECT_EQ(cached_patterns(doc), b);
    // Moving the object changes its transform (the grain line follows the world's up).
    step(doc, {{"op", "transform"}, {"object", "ball"}, {"translate", {10, 0, 0}}});
    EXPECT_NE(cached_patterns(doc), b);
}

TEST(PatternTexture, PngShowsThePaintInsideThePieces) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "patterns"}, {"print_texture", true}});
    EXPECT_EQ(doc.pattern_settings().print_texture, PrintPaint::Always);
    const auto set = cached_patterns(doc);
    ASSERT_EQ(set->pieces.size(), 2u);
    // Different paint: not twins any more, both printed.
    EXPECT_EQ(set->pieces[0].duplicate_of, -1);
    EXPECT_EQ(set->pieces[1].duplicate_of, -1);
    ASSERT_EQ(set->layout.placements.size(), 2u);
    for (const PatternPiece& p : set->pieces) {
        EXPECT_FALSE(p.texture.empty());
        EXPECT_EQ(p.texture.size(), p.texture_colors.size());
    }
    const std::vector<Sheet> sheets = make_sheets(set->pieces, set->layout);
    ASSERT_EQ(sheets.size(), 1u);
    const double ppm = 4;
    const Image im = decode(pattern_png(sheets, ppm));
    int red_pieces = 0;
    for (const Placement& pl : set->layout.placements) {
        const PatternPiece& p = set->pieces[std::size_t(pl.piece)];
        const Vec2 c = pl.apply(polygon_centroid(p.outline));
        // The piece is a disc whose outline flatten_patches keeps within +30 % of the rim 2π·30,
        // radius ~39 mm (a hemisphere's area would need ~42 mm). 9 mm right of
        // the middle, between the name and the count written there and clear of the vertical
        // grain arrow, is inside the red square on the front (which reaches ~14 mm); 24 mm out
        // is blue on both pieces.
        const Color mid = im.at(c.x + 9, c.y + 1.5, sheets[0].height_mm, ppm);
        const Color rim = im.at(c.x + 24, c.y, sheets[0].height_mm, ppm);
        const Color rim2 = im.at(c.x, c.y - 24, sheets[0].height_mm, ppm);
        EXPECT_TRUE(bluish(rim)) << int(rim.r) << " " << int(rim.g) << " " << int(rim.b);
        EXPECT_TRUE(bluish(rim2)) << int(rim2.r) << " " << int(rim2.g) << " " << int(rim2.b);
        if (reddish(mid)) ++red_pieces;
        else EXPECT_TRUE(bluish(mid)) << int(mid.r) << " " << int(mid.g) << " " << int(mid.b);
    }
    EXPECT_EQ(red_pieces, 1);  // the front
    // Off again: the pieces show the pale fabric fill, not the paint; and they are twins again.
    step(doc, {{"op", "patterns"}, {"print_texture", false}});
    const auto plain = cached_patterns(doc);
    EXPECT_TRUE(plain->pieces[0].texture.empty());
    EXPECT_EQ(plain->layout.placements.size(), 1u);
    const std::vector<Sheet> s2 = make_sheets(plain->pieces, plain->layout);
    const Image im2 = decode(pattern_png(s2, ppm));
    const Placement& pl = plain->layout.placements[0];
    const Vec2 c = pl.apply(polygon_centroid(plain->pieces[std::size_t(pl.piece)].outline));
    EXPECT_FALSE(reddish(im2.at(c.x + 9, c.y + 1.5, s2[0].height_mm, ppm)));
    EXPECT_FALSE(bluish(im2.at(c.x + 9, c.y + 1.5, s2[0].height_mm, ppm)));
}

// Issue 21: a first toy's painted eyes were left off its printed pieces unless a box was ticked.
// By default ("when_painted") a painted object's pieces carry its paint and an unpainted one's do
// not; set by hand, the choice holds either way and is saved.
TEST(PatternTexture, APaintedToyPrintsItsPaintUnlessToldNot) {
    Document doc;
    step(doc, {{"op", "view"}, {"preset", "front"}});
    step(doc, {{"op", "primitive"}, {"id", "plain"}, {"shape", "sphere"}, {"size", {60, 60, 60}}, {"edge_mm", 2.5}});
    step(doc, {{"op", "seam"}, {"outline", "plain"}});
    EXPECT_EQ(doc.pattern_settings().print_texture, PrintPaint::WhenPainted);
    for (const PatternPiece& p : cached_patterns(doc)->pieces) EXPECT_TRUE(p.texture.empty()) << p.name;
    step(doc, {{"op", "delete"}, {"object", "plain"}});
    painted_ball(doc);
    const auto painted = cached_patterns(doc);
    ASSERT_EQ(painted->pieces.size(), 2u);
    for (const PatternPiece& p : painted->pieces) EXPECT_FALSE(p.texture.empty()) << p.name;
    step(doc, {{"op", "patterns"}, {"print_texture", false}});
    EXPECT_EQ(doc.pattern_settings().print_texture, PrintPaint::Never);
    for (const PatternPiece& p : cached_patterns(doc)->pieces) EXPECT_TRUE(p.texture.empty()) << p.name;
    step(doc, {{"op", "patterns"}, {"print_texture", "when_painted"}});
    EXPECT_EQ(doc.pattern_settings().print_texture, PrintPaint::WhenPainted);
    EXPECT_EQ(pattern_settings_to_json(doc.pattern_settings())["print_texture"], "when_painted");
    EXPECT_EQ(pattern_settings_from_json(pattern_settings_to_json(doc.pattern_settings())), doc.pattern_settings());
    for (const PatternPiece& p : cached_patterns(doc)->pieces) EXPECT_FALSE(p.texture.empty()) << p.name;
}

// The export dialog's sentence (issue 21: "says what will be printed before writing"): the PDF's
// page count is the one of the PDF then written (its /Type /Page objects counted), on the paper
// of the settings, and it says whether the paint is printed.
TEST(PatternExport, TheSummarySaysThePagesThePaperAndThePaint) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "patterns"}, {"paper", "Letter"}});
    const auto set = cached_patterns(doc);
    const auto out = std::filesystem::temp_directory_path() / ("easytoy_sum_" + std::to_string(::getpid()) + ".pdf");
    write_pattern_file(*set, doc.pattern_settings(), out);
    const std::string pdf = read(out);
    std::filesystem::remove(out);
    std::size_t pages = 0;
    for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1))
        if (pdf.compare(at, 12, "/Type /Pages") != 0) ++pages;
    ASSERT_GT(pages, 0u);
    const std::string said = describe_pattern_file(*set, doc.pattern_settings(), ".PDF");
    const std::string expect = std::to_string(pages) + (pages == 1 ? " page of Letter at 1:1" : " pages of Letter at 1:1");
    EXPECT_EQ(said.rfind(expect, 0), 0u) << said;
    EXPECT_NE(said.find("2 pieces to cut"), std::string::npos) << said;
    EXPECT_NE(said.find("with the paint"), std::string::npos) << said;
    step(doc, {{"op", "patterns"}, {"print_texture", false}});
    const std::string plain = describe_pattern_file(*cached_patterns(doc), doc.pattern_settings(), ".svg");
    EXPECT_NE(plain.find("without the paint"), std::string::npos) << plain;
    // Unpainted front and back are twins: one printed, cut twice.
    EXPECT_NE(plain.find("(1 printed"), std::string::npos) << plain;
    EXPECT_NE(describe_pattern_file(*set, doc.pattern_settings(), ".doc").find("Not a pattern format"), std::string::npos);
}

TEST(PatternTexture, SvgHasThePaintAndTheSettingRoundTrips) {
    Document doc;
    painted_ball(doc);
    step(doc, {{"op", "patterns"}, {"print_texture", true}});
    const auto set = cached_patterns(doc);
    const auto out = std::filesystem::temp_directory_path() / ("easytoy_tex_" + std::to_string(::getpid()) + ".svg");
    write_pattern_file(*set, doc.pattern_settings(), out);
    const std::string svg = read(out);
    std::filesystem::remove(out);
    EXPECT_NE(svg.find("class=\"texture\""), std::string::npos);
    EXPECT_NE(svg.find("fill=\"#ff0000\""), std::string::npos);
    EXPECT_NE(svg.find("fill=\"#0000ff\""), std::string::npos);
    // The setting is in the settings JSON (project file and report), and a bad value is refused
    // naming the field, leaving the document as it was.
    const json report = pattern_set_report(*set, doc.pattern_settings());
    EXPECT_EQ(report["settings"]["print_texture"], true);
    StepContext ctx;
    try {
        CommandRegistry::builtin().make({{"op", "patterns"}, {"print_texture", "yes"}}, doc, ctx);
        FAIL() << "a string was accepted";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("print_texture"), std::string::npos) << e.what();
    }
    EXPECT_EQ(doc.pattern_settings().print_texture, PrintPaint::Always);
}
