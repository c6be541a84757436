// tests/core/sewing_order_test.cpp — issue 24: the sewing order (doc/sewing_order.h) of the sample
// teddy (examples/teddy.json, its exports left out) and of a ball.
//
// What is checked comes from the pattern report's own lists, not from the order's code: a dart
// is a seam every pair of which joins a piece to itself ("pairs"), the seams are the report's
// "seams" list per object, and "the body's back" is the half of the body's world bounding box
// behind its centre (z below it; the front viewer is on +z).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/pattern_cache.h"
#include "core/doc/recipe.h"
#include "core/doc/sewing_order.h"

using namespace easytoy;
using nlohmann::json;

namespace {

// The teddy, built once for every test here (about half a minute).
const Document& teddy() {
    static Document* doc = [] {
        auto* d = new Document;
        std::ifstream in(std::string(EASYTOY_SOURCE_DIR) + "/examples/teddy.json");
        json recipe = json::parse(in);
        json steps = json::array();
        for (const json& s : recipe["steps"])
            if (s["op"] != "export" && s["op"] != "save") steps.push_back(s);
        recipe["steps"] = steps;
        RecipeOptions o;
        o.input_dir = std::string(EASYTOY_SOURCE_DIR) + "/examples";
        run_recipe(*d, recipe, o);
        return d;
    }();
    return *doc;
}

json teddy_report() {
    const Document& doc = teddy();
    return pattern_set_report(*cached_patterns(doc), doc.pattern_settings());
}

}  // namespace

TEST(SewingOrder, TeddyOpeningIsOnTheBodysBack) {
    const Document& doc = teddy();
    const json r = teddy_report();
    const json* body = nullptr;
    for (const json& o : r.at("opening"))
        if (o["object"] == "body") body = &o;
    ASSERT_NE(body, nullptr) << r["opening"].dump();
    const Mesh m = doc.object("body").world_mesh();
    double lo = 1e300, hi = -1e300;
    for (VertexId v : m.surface().vertices()) lo = std::min(lo, m.position(v).z), hi = std::max(hi, m.position(v).z);
    const double z = (*body)["center_mm"][2].get<double>();
    EXPECT_LT(z, 0.5 * (lo + hi)) << "the opening's middle is behind the body's centre: " << body->dump();
    // min(60 mm, 25 % of the seam) on the body's longest seam between two pieces.
    EXPECT_DOUBLE_EQ((*body)["length_mm"].get<double>(), std::min(60.0, 0.25 * (*body)["seam_length_mm"].get<double>()));
}

TEST(SewingOrder, TeddyEverySeamInExactlyOneStepDartsFirst) {
    const json r = teddy_report();
    const json& steps = r.at("assembly");
    ASSERT_FALSE(steps.empty());
    // The report's seams per object, and which of them are darts (every pair joins a piece to itself).
    std::map<std::pair<std::string, std::string>, bool> dart;  // (object, label) -> is a dart
    for (const json& q : r.at("pairs")) {
        const auto key = std::pair{q["object"].get<std::string>(), q["seam"].get<std::string>()};
        const bool self = q["pieces"][0] == q["pieces"][1];
        auto it = dart.find(key);
        if (it == dart.end()) dart[key] = self;
        else it->second = it->second && self;
    }
    std::map<std::pair<std::string, std::string>, int> seen;
    for (const json& s : r.at("seams")) seen[{s["object"].get<std::string>(), s["label"].get<std::string>()}] = 0;
    int last_dart = -1, first_seam = 1 << 30;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const json& s = steps[i];
        if (s["seam"].is_null()) continue;
        const auto key = std::pair{s["object"].get<std::string>(), s["seam"].get<std::string>()};
        ASSERT_TRUE(seen.count(key)) << s.dump();
        ++seen[key];
        ASSERT_TRUE(dart.count(key)) << s.dump();
        if (dart[key]) {
            EXPECT_EQ(s["kind"], "dart");
            last_dart = std::max(last_dart, int(i));
        } else {
            EXPECT_EQ(s["kind"], "seam");
            first_seam = std::min(first_seam, int(i));
        }
    }
    for (const auto& [key, n] : seen) EXPECT_EQ(n, 1) << key.first << " seam " << key.second;
    EXPECT_GE(last_dart, 0) << "the teddy has darts (auto_darts)";
    EXPECT_LT(last_dart, first_seam) << "every dart before any seam (so before the seams it crosses)";
    // The body's seams last, ending at the opening; then turn, stuff and close.
    const json& final_step = steps.back();
    EXPECT_EQ(final_step["kind"], "close");
    EXPECT_EQ(final_step["object"], "body");
    EXPECT_NE(final_step["text"].get<std::string>().find("ladder stitch"), std::string::npos);
    const json& before = steps[steps.size() - 2];
    EXPECT_EQ(before["object"], "body");
    EXPECT_EQ(before["ends_at_opening"], true) << before.dump();
    // Each small part closed before it is attached, and attached before the body's seams.
    std::set<std::string> closed;
    int first_body_seam = -1;
    for (std::size_t i = 0; i < steps.size() && first_body_seam < 0; ++i)
        if (steps[i]["kind"] == "seam" && steps[i]["object"] == "body") first_body_seam = int(i);
    ASSERT_GE(first_body_seam, 0);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const json& s = steps[i];
        if (s["kind"] == "close") closed.insert(s["object"].get<std::string>());
        if (s["kind"] == "attach") {
            EXPECT_TRUE(closed.count(s["object"].get<std::string>())) << s.dump();
            EXPECT_LT(int(i), first_body_seam) << s.dump();
        }
    }
    for (const char* part : {"muzzle", "ear_left", "ear_right"}) EXPECT_TRUE(closed.count(part)) << part;
}
