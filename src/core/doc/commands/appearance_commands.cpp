// src/core/doc/commands/appearance_commands.cpp — commands that change how an object looks, not
// its shape. paint_base sets the base fabric colour; the later paint layers (curves, strokes,
// fills) join this group when they land.
#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

std::unique_ptr<Command> make_paint_base_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"object", "color"});
    SceneObject before = doc.object(a.string("object"));
    SceneObject after = before;
    after.base_color = a.color("color");
    // The mesh stays shared: only the colour differs, so the history holds no extra geometry.
    std::vector<SceneObject> b{std::move(before)}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(),
                                                   "Paint " + a.string("object"));
}

}  // namespace

void register_appearance_commands(CommandRegistry& r) { r.add("paint_base", make_paint_base_command); }

}  // namespace easytoy
