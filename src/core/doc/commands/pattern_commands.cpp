// src/core/doc/commands/pattern_commands.cpp — the patterns op: sets how the sewing patterns are
// made and printed (seam allowance, paper, strain target…) and checks at once that every object
// with seams can be cut into flat pieces, so a seam layout that cannot be flattened is refused
// here with the place a seam is missing, not later when exporting.
#include <nlohmann/json.hpp>

#include "core/doc/command_registry.h"
#include "core/doc/pattern_build.h"
#include "core/doc/pattern_cache.h"
#include "core/doc/surface_json.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

class SetPatternSettingsCommand : public Command {
public:
    SetPatternSettingsCommand(PatternSettings before, PatternSettings after, nlohmann::json step)
        : before_(std::move(before)), after_(std::move(after)), step_(std::move(step)) {}
    std::string op() const override { return "patterns"; }
    std::string label() const override { return "Pattern settings"; }
    void apply(Document& doc) override { doc.set_pattern_settings(after_); }
    void revert(Document& doc) override { doc.set_pattern_settings(before_); }
    nlohmann::json to_json() const override { return step_; }

private:
    PatternSettings before_, after_;
    nlohmann::json step_;
};

std::unique_ptr<Command> make_patterns(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"seam_allowance_mm", "seam_allowance_by_seam", "seam_allowance_by_piece", "paper", "max_strain",
                  "auto_darts", "fabric_width_mm", "one_piece_per_page", "print_texture"});
    nlohmann::json merged = pattern_settings_to_json(doc.pattern_settings());
    for (const auto& [k, v] : a.json().items())
        if (k != "op") merged[k] = v;
    const PatternSettings after = pattern_settings_from_json(merged);
    if (after.auto_darts)
        throw NotImplemented("\"auto_darts\": true is not built yet: use the Suggest cut tool on a piece instead");
    // Built with the new settings, so that the exports that follow find them in the document's
    // pattern cache (pattern_cache.h) and do not build them again; a refusal (a patch that is
    // not a disk) comes here, with the place a seam is missing.
    const auto set = cached_patterns(doc, after, ctx.progress);
    for (const PatternPiece& p : set->pieces)
        if (p.duplicate_of < 0 && p.count > 1) ctx.warn(p.name + ": " + p.count_text);
    return std::make_unique<SetPatternSettingsCommand>(doc.pattern_settings(), after, a.json());
}

}  // namespace

void register_pattern_commands(CommandRegistry& r) { r.add("patterns", make_patterns); }

}  // namespace easytoy
