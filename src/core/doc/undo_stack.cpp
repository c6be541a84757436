#include "core/doc/undo_stack.h"

#include <unordered_set>

#include "core/mesh/mesh.h"

namespace easytoy {

std::vector<const Command*> UndoStack::done() const {
    std::vector<const Command*> out;
    for (const auto& c : done_) out.push_back(c.get());
    return out;
}

std::size_t UndoStack::memory_bytes(const std::vector<const Mesh*>& current) const {
    std::unordered_set<const Mesh*> seen(current.begin(), current.end());
    std::vector<const Mesh*> held;
    std::size_t bytes = 0;
    auto count = [&](const Command& c) {
        held.clear();
        c.held_meshes(held);
        for (const Mesh* m : held)
            if (m && seen.insert(m).second) bytes += m->memory_bytes();
        bytes += c.extra_bytes();
    };
    for (const auto& c : done_) count(*c);
    for (const auto& c : undone_) count(*c);
    return bytes;
}

void UndoStack::push(std::unique_ptr<Command> command, const std::vector<const Mesh*>& current) {
    undone_.clear();
    command->serial = next_serial_++;
    done_.push_back(std::move(command));
    // Keep at least the newest step so the user can always undo the last thing they did.
    while (done_.size() > 1 && memory_bytes(current) > budget_) {
        done_.pop_front();
        ++dropped_;
    }
}

bool UndoStack::push_merged(std::unique_ptr<Command> command, const std::vector<const Mesh*>& current) {
    if (done_.empty() || !undone_.empty() || !done_.back()->merge_with(*command)) {
        push(std::move(command), current);
        return false;
    }
    done_.back()->serial = next_serial_++;  // a state of its own: "modified" sees the change
    while (done_.size() > 1 && memory_bytes(current) > budget_) {
        done_.pop_front();
        ++dropped_;
    }
    return true;
}

std::unique_ptr<Command> UndoStack::take_undo() {
    if (done_.empty()) return nullptr;
    auto c = std::move(done_.back());
    done_.pop_back();
    return c;
}

std::unique_ptr<Command> UndoStack::take_redo() {
    if (undone_.empty()) return nullptr;
    auto c = std::move(undone_.back());
    undone_.pop_back();
    return c;
}

void UndoStack::clear() {
    done_.clear();
    undone_.clear();
}

}  // namespace easytoy
