// src/core/doc/command_registry.h — recipe op name → factory that builds the Command.
// Each group of commands (doc/commands/*.cpp) registers its ops in one function, so no single
// file knows every algorithm; builtin() calls those functions.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/doc/command.h"
#include "core/doc/step_args.h"
#include "core/util/progress.h"

namespace easytoy {

class Document;

//! What a factory may need besides the step: where input files are, where to report warnings.
struct StepContext {
    std::filesystem::path input_dir = ".";
    std::vector<std::string>* warnings = nullptr;
    //! Long steps report their progress 0..1 here; returning false cancels (OperationCancelled).
    Progress progress = {};
    //! Reports the fraction done to `progress`; throws OperationCancelled when it says stop.
    //! Steps call it between their phases, so a cancel is honoured within one phase.
    void poll(double fraction) const {
        if (progress && !progress(fraction)) throw OperationCancelled();
    }
    //! A path from a step resolved against input_dir (absolute paths are kept for inputs).
    std::filesystem::path resolve_input(const std::string& path) const;
    void warn(const std::string& message) const {
        if (warnings) warnings->push_back(message);
    }
};

using CommandFactory =
    std::function<std::unique_ptr<Command>(const StepArgs& args, const Document& doc, const StepContext& ctx)>;

class CommandRegistry {
public:
    //! The registry with every op of this build.
    static const CommandRegistry& builtin();

    void add(const std::string& op, CommandFactory factory);
    const CommandFactory* find(const std::string& op) const;
    std::vector<std::string> ops() const;

    //! Builds the command for a step; throws InvalidInput for an unknown op, NotImplemented for
    //! an op that a later issue brings.
    std::unique_ptr<Command> make(const nlohmann::json& step, const Document& doc, const StepContext& ctx) const;

private:
    std::map<std::string, CommandFactory> factories_;
};

//! Ops of ../shared/docs/RECIPES.md that are not built yet; they answer "not implemented yet: OP".
const std::vector<std::string>& planned_ops();

// Registration functions of the command groups.
void register_object_commands(CommandRegistry& registry);
void register_curve_commands(CommandRegistry& registry);
void register_appearance_commands(CommandRegistry& registry);
void register_deform_commands(CommandRegistry& registry);
void register_ops_commands(CommandRegistry& registry);  // simplify, smooth, refine
void register_boolean_commands(CommandRegistry& registry);
void register_paint_commands(CommandRegistry& registry);  // paint_curve, paint_stroke, fill, paint_layer
void register_seam_commands(CommandRegistry& registry);   // seam, seam_edit
void register_pattern_commands(CommandRegistry& registry);  // patterns
void register_suggest_seams_commands(CommandRegistry& registry);  // suggest_seams
void register_opening_commands(CommandRegistry& registry);  // opening (pattern/opening.h)

}  // namespace easytoy
