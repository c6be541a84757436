#include "core/doc/command_registry.h"

#include <algorithm>

#include "core/util/errors.h"

namespace easytoy {

std::filesystem::path StepContext::resolve_input(const std::string& path) const {
    if (path.empty()) throw InvalidInput("an input path is empty");
    std::filesystem::path p(path);
    return p.is_absolute() ? p : input_dir / p;
}

const CommandRegistry& CommandRegistry::builtin() {
    static const CommandRegistry registry = [] {
        CommandRegistry r;
        register_object_commands(r);
        register_curve_commands(r);
        register_appearance_commands(r);
        register_deform_commands(r);
        register_ops_commands(r);
        register_boolean_commands(r);
        register_paint_commands(r);
        register_seam_commands(r);
        register_pattern_commands(r);
        register_suggest_seams_commands(r);
        register_opening_commands(r);
        return r;
    }();
    return registry;
}

void CommandRegistry::add(const std::string& op, CommandFactory factory) { factories_[op] = std::move(factory); }

const CommandFactory* CommandRegistry::find(const std::string& op) const {
    auto it = factories_.find(op);
    return it == factories_.end() ? nullptr : &it->second;
}

std::vector<std::string> CommandRegistry::ops() const {
    std::vector<std::string> out;
    for (const auto& [op, f] : factories_) out.push_back(op);
    return out;
}

std::unique_ptr<Command> CommandRegistry::make(const nlohmann::json& step, const Document& doc,
                                               const StepContext& ctx) const {
    if (!step.is_object() || !step.contains("op") || !step["op"].is_string())
        throw InvalidInput("a step must be an object with a string field \"op\"");
    const std::string op = step["op"].get<std::string>();
    if (const CommandFactory* f = find(op)) return (*f)(StepArgs(step), doc, ctx);
    const auto& planned = planned_ops();
    if (std::find(planned.begin(), planned.end(), op) != planned.end()) throw NotImplemented("not implemented yet: " + op);
    throw InvalidInput("unknown op \"" + op + "\"");
}

const std::vector<std::string>& planned_ops() {
    static const std::vector<std::string> ops = {};
    return ops;
}

}  // namespace easytoy
