// src/core/doc/commands/suggest_seams_commands.cpp — the suggest_seams op (issue 9, "Suggest
// seams"): adds the seams pattern/suggest_seams proposes for an object, so that every piece comes
// under the strain target, as one undoable step. Each added seam is an ordinary seam afterwards
// (the seam tool removes it, seam_edit too).
#include <nlohmann/json.hpp>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/seam_suggestion.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

std::unique_ptr<Command> make_suggest_seams(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "max_strain", "darts"});
    const SceneObject& o = doc.object(a.string("object"));
    const double target = a.has("max_strain") ? a.number("max_strain") : doc.pattern_settings().max_strain;
    if (!(target > 0 && target < 1))
        throw InvalidInput("field \"max_strain\" must be a fraction between 0 and 1 (0.03 is 3 %), not " +
                           std::to_string(target));
    const bool darts = a.boolean_or("darts", true);
    const SuggestSeamsResult r = suggest_seams_for(o, target, ctx.progress, darts);
    if (r.seams.empty())
        throw InvalidInput("object \"" + o.id + "\" " + (r.reached ? "needs no more seams: " : "gets no seam that helps: ") +
                           r.message);
    if (!r.reached) ctx.warn("suggest_seams on \"" + o.id + "\": " + r.message);
    SceneObject after = o;
    for (Seam s : r.seams) {
        s.view = doc.camera();
        s.id = doc.free_seam_label(after);  // letters free in the whole scene, not only on this object
        after.seams.push_back(std::move(s));
    }
    const std::string label = "Suggest seams on " + o.id + " (" + std::to_string(r.seams.size()) + " seams)";
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

}  // namespace

void register_suggest_seams_commands(CommandRegistry& r) { r.add("suggest_seams", make_suggest_seams); }

}  // namespace easytoy
