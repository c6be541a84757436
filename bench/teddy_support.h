// bench/teddy_support.h — the sample toy for the benchmarks: examples/teddy.json replayed into a
// Document, either its modelling and painting steps only (up to its first export) or every step
// but the exports and saves (seams and patterns included).
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/doc/document.h"
#include "core/doc/recipe.h"

namespace easytoy::bench {

enum class TeddySteps { UpToFirstExport, AllButExports };

inline void replay_teddy(Document& doc, TeddySteps which) {
    const auto src = std::filesystem::path(__FILE__).parent_path().parent_path();
    std::ifstream in(src / "examples" / "teddy.json");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json recipe = parse_recipe(text.str(), "teddy.json");
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : recipe["steps"]) {
        const bool output = s["op"] == "export" || s["op"] == "save";
        if (output && which == TeddySteps::UpToFirstExport) break;
        if (!output) steps.push_back(s);
    }
    recipe["steps"] = steps;
    RecipeOptions o;
    o.input_dir = src / "examples";
    o.out_dir = std::filesystem::temp_directory_path();
    run_recipe(doc, recipe, o);
}

}  // namespace easytoy::bench
