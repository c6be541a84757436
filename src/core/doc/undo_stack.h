// src/core/doc/undo_stack.h — the history of commands: no fixed depth, bounded by memory.
//
// Meshes are shared (copy-on-write), so a step costs only what it changed. The budget counts each
// mesh held by the history once, excluding meshes the document currently shows; when a new
// command pushes the total over the budget, the oldest steps are dropped first.
#pragma once
#include <cstddef>
#include <deque>
#include <memory>
#include <vector>

#include "core/doc/command.h"

namespace easytoy {

class UndoStack {
public:
    static constexpr std::size_t kDefaultBudgetBytes = std::size_t{1} << 30;  // 1 GiB

    bool can_undo() const { return !done_.empty(); }
    bool can_redo() const { return !undone_.empty(); }
    std::size_t undo_count() const { return done_.size(); }
    std::size_t redo_count() const { return undone_.size(); }
    const Command* next_undo() const { return done_.empty() ? nullptr : done_.back().get(); }
    const Command* next_redo() const { return undone_.empty() ? nullptr : undone_.back().get(); }
    //! Commands from oldest to newest (undoable ones only).
    std::vector<const Command*> done() const;

    //! Records an applied command; clears the redo list. `current` lists the meshes the document
    //! shows now (not charged to the history).
    void push(std::unique_ptr<Command> command, const std::vector<const Mesh*>& current);
    //! Records an applied command into the newest one when that one takes it (Command::merge_with)
    //! and nothing is waiting to be redone; else as push(). The merged step gets a new state().
    //! True when merged.
    bool push_merged(std::unique_ptr<Command> command, const std::vector<const Mesh*>& current);
    std::unique_ptr<Command> take_undo();
    void put_undone(std::unique_ptr<Command> command) { undone_.push_back(std::move(command)); }
    std::unique_ptr<Command> take_redo();
    void put_done(std::unique_ptr<Command> command) { done_.push_back(std::move(command)); }
    void clear();

    void set_budget(std::size_t bytes) { budget_ = bytes; }
    std::size_t budget() const { return budget_; }
    //! Bytes the history holds beyond the current document.
    std::size_t memory_bytes(const std::vector<const Mesh*>& current) const;
    //! Number of oldest steps dropped so far to respect the budget.
    std::size_t dropped() const { return dropped_; }

    //! Identifies the document state reached by the done commands (the newest one's serial; 0
    //! when nothing is done). Undo then redo gives the same state back: "modified" compares it.
    std::uint64_t state() const { return done_.empty() ? 0 : done_.back()->serial; }

private:
    std::deque<std::unique_ptr<Command>> done_;
    std::vector<std::unique_ptr<Command>> undone_;
    std::size_t budget_ = kDefaultBudgetBytes;
    std::size_t dropped_ = 0;
    std::uint64_t next_serial_ = 1;
};

}  // namespace easytoy
