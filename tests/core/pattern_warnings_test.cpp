// tests/core/pattern_warnings_test.cpp — the patterns step's warnings say where on the toy a piece
// strains or fails, in words a maker can find on the model (issue 19: "a warning says what was
// reached and where"), not only in the object's millimetres.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/doc/document.h"
#include "core/doc/recipe.h"

using namespace easytoy;
using nlohmann::json;

namespace {

json ball(const std::string& id, double x) {
    return {{"op", "primitive"}, {"id", id},     {"shape", "sphere"}, {"center", {x, 0, 0}},
            {"size", {60, 60, 60}}, {"edge_mm", 3}};
}

}  // namespace

// Two balls 200 mm apart, each cut front/back along its outline: a hemisphere cannot lie flat
// within 3 % (about 12 % mean strain with a free outline), so every piece gets a warning. The toy
// spans x = -130 … 130 mm; the left ball lies in the left third of it (x ≤ -70 mm, thirds at
// ±43 mm) and the right ball in the right third, so wherever on its ball a piece strains most,
// its warning says "left" or "right" accordingly, then the object's own millimetres.
TEST(PatternWarnings, APieceOverTheTargetIsPlacedOnTheToyInWords) {
    Document doc;
    json steps = json::array({{{"op", "view"}, {"preset", "front"}},
                              ball("west", -100),
                              ball("east", 100),
                              {{"op", "seam"}, {"outline", "west"}},
                              {{"op", "seam"}, {"outline", "east"}}});
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", steps}}, {});
    std::vector<std::string> warnings;
    RecipeOptions options;
    options.on_step = [&](const StepReport& r) { warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end()); };
    run_recipe(doc, {{"easytoy_recipe", 1}, {"steps", {{{"op", "patterns"}, {"max_strain", 0.03}}}}}, options);
    int west = 0, east = 0;
    for (const std::string& w : warnings) {
        if (w.find("exceeds the 3.0 % target") == std::string::npos) continue;
        SCOPED_TRACE(w);
        EXPECT_NE(w.find(", straining most at the "), std::string::npos);
        EXPECT_NE(w.find("(around x="), std::string::npos);
        const std::string place = w.substr(w.find("straining most at the "), w.find("(around") - w.find("straining most at the "));
        if (w.rfind("west ", 0) == 0) {
            ++west;
            EXPECT_NE(place.find("left"), std::string::npos);
            EXPECT_EQ(place.find("right"), std::string::npos);
        } else if (w.rfind("east ", 0) == 0) {
            ++east;
            EXPECT_NE(place.find("right"), std::string::npos);
            EXPECT_EQ(place.find("left"), std::string::npos);
        }
    }
    // Two pieces each (the twins are printed once, "cut 2", and warned about once).
    EXPECT_GE(west, 1);
    EXPECT_GE(east, 1);
    for (const std::string& w : warnings) std::printf("  %s\n", w.c_str());
}
