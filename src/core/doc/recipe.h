// src/core/doc/recipe.h — replays a recipe (../shared/docs/RECIPES.md, docs/recipes.md) on a
// Document without a display. The CLI, the tests and the benchmarks all run recipes through here.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/util/errors.h"

namespace easytoy {

class Document;

//! A failed step: the message reads "step N (op): reason". Step 0 is the recipe as a whole.
class RecipeError : public InvalidInput {
public:
    RecipeError(int step, std::string op, const std::string& reason);
    int step() const { return step_; }
    const std::string& op() const { return op_; }
    const std::string& reason() const { return reason_; }

private:
    int step_;
    std::string op_;
    std::string reason_;
};

struct StepReport {
    int step = 0;  //!< 1-based
    std::string op;
    double ms = 0;
    std::vector<std::string> wrote;     //!< files written by this step (under out_dir)
    std::vector<std::string> warnings;  //!< e.g. what a mesh reader repaired
};

struct RecipeOptions {
    std::filesystem::path input_dir = ".";  //!< input paths (open, background, import) are relative to it
    std::filesystem::path out_dir = "out";   //!< export and save paths are relative to it, and stay inside
    std::function<void(const StepReport&)> on_step;  //!< called after each step
};

//! Parses recipe text. \throw RecipeError (step 0) naming `source` and the JSON error's place
nlohmann::json parse_recipe(const std::string& text, const std::string& source);

//! Checks that every step is an object with a known op that this build can run.
//! \throw RecipeError naming the first step that is not
void check_recipe_ops(const nlohmann::json& recipe);

//! Runs every step in order. Before anything runs, every step is checked to be an object with a
//! known op (so an unknown or not-yet-implemented op stops the run before anything is written).
//! A failing step throws RecipeError; files written by earlier steps stay (each one complete),
//! no file of the failing step is left half-written.
void run_recipe(Document& doc, const nlohmann::json& recipe, const RecipeOptions& options);

//! `path` joined to `out_dir`, refusing absolute paths, "..", empty names and names that leave
//! the folder. \throw InvalidInput saying why
std::filesystem::path resolve_output_path(const std::filesystem::path& out_dir, const std::string& path);

}  // namespace easytoy
