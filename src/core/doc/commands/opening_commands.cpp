// src/core/doc/commands/opening_commands.cpp — the `opening` op (docs/recipes.md, issue 24): moves
// and resizes the stretch of seam an object is left open by for turning and stuffing
// (pattern/opening.h). It is saved with the object, so the edit is an object replacement: undoable
// like a seam edit, written to the project file with the object.
//
// The step is checked before anything changes: the object and seam exist, `at` is 0..1 and
// `length_mm` is over 0 and at most the seam's length, and on an open seam the opening fits. The
// object's patterns are built once for that (the seam's length on the cut mesh), which also gives
// the warning for an opening too short to turn a wide toy through.
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/pattern/opening_place.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

std::unique_ptr<Command> make_opening(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "seam", "at", "length_mm"});
    const SceneObject& o = doc.object(a.string("object"));
    SeamOpening opening;
    opening.seam = a.string("seam");
    opening.at = a.number("at");
    opening.length_mm = a.number("length_mm");
    check_opening_fields(o.id, o.seams, opening);
    SceneObject after = o;
    after.opening = opening;
    // Placed on the object's pieces as the patterns will be: refuses what does not fit the seam.
    const PatternSet set = build_patterns(std::vector<SceneObject>{after}, doc.pattern_settings(), ctx.progress);
    for (const std::string& w : set.objects.at(0).opening.warnings) ctx.warn(w);
    const std::string label = "Opening on " + o.id + " seam " + opening.seam;
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

}  // namespace

void register_opening_commands(CommandRegistry& r) { r.add("opening", make_opening); }

}  // namespace easytoy
