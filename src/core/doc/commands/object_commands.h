// src/core/doc/commands/object_commands.h — commands that add, remove, replace and move whole
// objects. Later operations (smooth, merge, deform…) reuse ReplaceObjectsCommand: they compute
// the new objects when the command is made and the command swaps them in.
#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/doc/command.h"
#include "core/doc/document.h"
#include "core/doc/step_args.h"

namespace easytoy {

//! What an object's paint layers and seams take in memory (their anchors, points and curves; the
//! mesh is counted apart, as it is shared): the undo budget counts it, since a painted object's
//! layers can outweigh a small mesh.
std::size_t surface_bytes(const SceneObject& o);

//! Adds one object at the end of the scene (primitive, import, copy, inflate…).
class AddObjectCommand : public Command {
public:
    AddObjectCommand(SceneObject object, nlohmann::json step, std::string label);
    std::string op() const override { return step_.value("op", "add"); }
    std::string label() const override { return label_; }
    void apply(Document& doc) override;
    void revert(Document& doc) override;
    nlohmann::json to_json() const override { return step_; }
    void held_meshes(std::vector<const Mesh*>& out) const override { out.push_back(object_.mesh.get()); }
    std::size_t extra_bytes() const override { return 256 + surface_bytes(object_); }

private:
    SceneObject object_;
    nlohmann::json step_;
    std::string label_;
};

//! Removes one object; undo puts it back at the same place in the scene order.
class RemoveObjectCommand : public Command {
public:
    RemoveObjectCommand(const Document& doc, const std::string& id);
    std::string op() const override { return "delete"; }
    std::string label() const override { return "Delete " + object_.id; }
    void apply(Document& doc) override;
    void revert(Document& doc) override;
    nlohmann::json to_json() const override { return {{"op", "delete"}, {"object", object_.id}}; }
    void held_meshes(std::vector<const Mesh*>& out) const override { out.push_back(object_.mesh.get()); }
    std::size_t extra_bytes() const override { return 256 + surface_bytes(object_); }

private:
    SceneObject object_;
    std::size_t index_ = 0;
};

//! Replaces a set of objects by another (same ids replaced in place, ids only in `before`
//! removed, ids only in `after` added at the end). The general edit of an operation.
//! Paint layers and seams of an object whose mesh changes are re-anchored on the new mesh
//! (surface_carry.h) unless `carry_surface` is false (the command did it itself).
class ReplaceObjectsCommand : public Command {
public:
    ReplaceObjectsCommand(std::vector<SceneObject> before, std::vector<SceneObject> after, nlohmann::json step,
                          std::string label, bool carry_surface = true);
    std::string op() const override { return step_.value("op", "edit"); }
    std::string label() const override { return label_; }
    void apply(Document& doc) override;
    void revert(Document& doc) override;
    nlohmann::json to_json() const override { return step_; }
    void held_meshes(std::vector<const Mesh*>& out) const override;
    std::size_t extra_bytes() const override;
    //! Takes a next ReplaceObjectsCommand of the same op, with the same fields naming the same
    //! things (only numbers and flags differ: a width, a thickness), that replaces the same objects
    //! in place (none added or removed by either): before stays, after and the step become next's.
    bool merge_with(const Command& next) override;

private:
    static void swap_in(Document& doc, const std::vector<SceneObject>& from, const std::vector<SceneObject>& to,
                        std::vector<std::size_t>& removed_at);
    std::vector<SceneObject> before_, after_;
    std::vector<std::size_t> removed_at_before_, removed_at_after_;
    nlohmann::json step_;
    std::string label_;
};

//! Sets, changes or clears the reference drawing of one view; the other views' stay.
class SetBackgroundCommand : public Command {
public:
    SetBackgroundCommand(Camera view, std::optional<Background> before, std::optional<Background> after,
                         nlohmann::json step);
    std::string op() const override { return "background"; }
    std::string label() const override { return after_ ? "Set reference image" : "Remove reference image"; }
    void apply(Document& doc) override { doc.set_background(view_, after_); }
    void revert(Document& doc) override { doc.set_background(view_, before_); }
    nlohmann::json to_json() const override { return step_; }
    std::size_t extra_bytes() const override;

private:
    Camera view_;
    std::optional<Background> before_, after_;
    nlohmann::json step_;
};

//! The step's "id", checked to be a free name (objects and curves share one name space).
//! \throw InvalidInput
std::string check_new_id(const StepArgs& args, const Document& doc);

//! The transform op's map: translate, then rotate (Euler degrees x, y, z) and scale about the
//! centre of the object's world bounding box. Returns the new local → world transform.
Affine transformed(const SceneObject& object, Vec3 translate, Vec3 rotate_deg, Vec3 scale);

}  // namespace easytoy
