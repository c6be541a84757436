// src/core/doc/commands/appearance_commands.cpp — commands that change how an object looks, not
// its shape. paint_base sets the base fabric colour; the later paint layers (curves, strokes,
// fills) join this group when they land.
#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/util/errors.h"

#include <algorithm>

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

// The part op: a part renamed, shown or hidden where it is in the list (ReplaceObjectsCommand
// would move a renamed part to the end). Seams, paint and pattern settings go with the object.
class SetPartCommand : public Command {
public:
    SetPartCommand(std::size_t index, SceneObject before, SceneObject after, nlohmann::json step, std::string label)
        : index_(index), before_(std::move(before)), after_(std::move(after)), step_(std::move(step)), label_(std::move(label)) {}
    std::string op() const override { return "part"; }
    std::string label() const override { return label_; }
    void apply(Document& doc) override { swap(doc, before_, after_); }
    void revert(Document& doc) override { swap(doc, after_, before_); }
    nlohmann::json to_json() const override { return step_; }
    void held_meshes(std::vector<const Mesh*>& out) const override { out.push_back(before_.mesh.get()); }

private:
    void swap(Document& doc, const SceneObject& from, const SceneObject& to) const {
        if (from.id == to.id) {
            doc.replace_object(to);
            return;
        }
        doc.take_object(from.id);
        doc.insert_object(to, index_);
    }
    std::size_t index_;
    SceneObject before_, after_;
    nlohmann::json step_;
    std::string label_;
};

std::unique_ptr<Command> make_part_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"object", "name", "visible"});
    const std::string id = a.string("object");
    SceneObject before = doc.object(id);
    SceneObject after = before;
    std::string label;
    if (a.has("name")) {
        const std::string name = a.string("name");
        if (name.empty() || name.size() > 200) throw InvalidInput("field \"name\" must be a name of 1 to 200 characters");
        if (std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
            throw InvalidInput("field \"name\" must not contain line breaks or control characters");
        if (name != id && doc.name_taken(name)) throw InvalidInput("the name \"" + name + "\" is taken");
        after.id = name;
        label = "Rename " + id + " to " + name;
    }
    if (a.has("visible")) {
        after.visible = a.boolean_or("visible", true);
        if (label.empty()) label = (after.visible ? "Show " : "Hide ") + id;
    }
    if (label.empty()) throw InvalidInput("the part op needs \"name\" or \"visible\"");
    const std::size_t index = doc.index_of(id);
    return std::make_unique<SetPartCommand>(index, std::move(before), std::move(after), a.json(), label);
}

}  // namespace

void register_appearance_commands(CommandRegistry& r) {
    r.add("paint_base", make_paint_base_command);
    r.add("part", make_part_command);
}

}  // namespace easytoy
