// src/core/doc/command.h — every edit of a Document is a Command.
//
// A command is built from a recipe step (or by a GUI tool) with all its heavy work done up front:
// the new mesh is computed when the command is made, so apply() only swaps data in and cannot
// fail half-way. apply() and revert() give the strong guarantee: if they throw, the Document is
// as it was. to_json() gives back the recipe step, so a session's history replays headlessly.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace easytoy {

class Document;
class Mesh;

class Command {
public:
    virtual ~Command() = default;
    //! The recipe op this command is a step of ("primitive", "transform", …).
    virtual std::string op() const = 0;
    //! Short human name for menus: "Undo Add sphere".
    virtual std::string label() const = 0;
    virtual void apply(Document& doc) = 0;
    virtual void revert(Document& doc) = 0;
    //! The recipe step that reproduces this command.
    virtual nlohmann::json to_json() const = 0;
    //! Meshes this command keeps alive for undo/redo (for the history's memory budget).
    virtual void held_meshes(std::vector<const Mesh*>& out) const { (void)out; }
    //! Bytes held besides meshes (curves, strokes…).
    virtual std::size_t extra_bytes() const { return 256; }
    //! Folds `next`, applied right after this command as the same gesture going on (a burst of
    //! width presses on one paint curve), into this one, so that one undo reverts both (like
    //! QUndoCommand::mergeWith). True when merged: this command then leads to next's state, and
    //! to_json() and label() are next's. The default refuses.
    virtual bool merge_with(const Command& next) {
        (void)next;
        return false;
    }

    //! Set by the UndoStack when pushed: identifies the document state this command leads to.
    std::uint64_t serial = 0;
};

}  // namespace easytoy
