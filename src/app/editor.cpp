#include "app/editor.h"

#include <memory>

#include "app/step_progress.h"

#include "core/doc/command_registry.h"
#include "core/util/progress.h"
#include "core/util/errors.h"

namespace easytoy {

Editor::Editor(QObject* parent) : QObject(parent) {
    token_ = doc_.subscribe([this](const ChangeEvent& e) {
        // A removed object cannot stay selected (undo of an add, delete, reset, open).
        if (!selected_.empty() && ((e.kind == ChangeKind::ObjectRemoved && e.id == selected_) || e.kind == ChangeKind::Reset)) {
            selected_.clear();
            emit selection_changed();
        }
        emit changed(e);
    });
}

Editor::~Editor() { doc_.unsubscribe(token_); }

bool Editor::run_step(const nlohmann::json& step, std::function<bool(double)> progress) {
    return run(step, std::move(progress), false);
}

bool Editor::run_gesture_step(const nlohmann::json& step, const std::string& gesture) {
    const bool merge = !gesture.empty() && gesture == gesture_ && doc_.history().state() == gesture_state_ &&
                       doc_.history().state() != 0;
    if (!run(step, {}, merge)) return false;
    gesture_ = gesture;
    gesture_state_ = doc_.history().state();
    return true;
}

bool Editor::run(const nlohmann::json& step, std::function<bool(double)> progress, bool merge) {
    if (busy_) {
        emit error(tr("Another operation is still running: wait for it or cancel it first"));
        return false;
    }
    struct Busy {
        bool& flag;
        explicit Busy(bool& f) : flag(f) { flag = true; }
        ~Busy() { flag = false; }
    } busy(busy_);
    std::unique_ptr<StepProgress> dialog;
    if (!progress && progress_parent_) {
        dialog = std::make_unique<StepProgress>(progress_parent_, StepProgress::label_for(step));
        progress = dialog->callback();
    }
    std::vector<std::string> warnings;
    StepContext ctx;
    ctx.warnings = &warnings;
    ctx.progress = std::move(progress);
    try {
        auto command = CommandRegistry::builtin().make(step, doc_, ctx);
        if (merge) doc_.execute_merged(std::move(command));
        else doc_.execute(std::move(command));
    } catch (const OperationCancelled&) {
        emit warning(tr("Cancelled: nothing was changed"));
        return false;
    } catch (const Error& e) {
        emit error(QString::fromStdString(e.what()));
        return false;
    } catch (const std::bad_alloc&) {
        emit error(tr("Not enough memory for this operation"));
        return false;
    } catch (const std::exception& e) {
        // Not one of ours (a library's): still an operation that failed, not a reason to crash.
        emit error(tr("The operation failed: %1").arg(e.what()));
        return false;
    }
    for (const std::string& w : warnings) emit warning(QString::fromStdString(w));
    return true;
}

bool Editor::undo() {
    try {
        return doc_.undo();
    } catch (const Error& e) {
        emit error(QString::fromStdString(e.what()));
        return false;
    }
}

bool Editor::redo() {
    try {
        return doc_.redo();
    } catch (const Error& e) {
        emit error(QString::fromStdString(e.what()));
        return false;
    }
}

const SceneObject* Editor::selected_object() const {
    return selected_.empty() ? nullptr : doc_.find_object(selected_);
}

void Editor::select(const std::string& id) {
    if (id == selected_) return;
    selected_ = id;
    emit selection_changed();
}

const SceneObject* Editor::require_selection() {
    const SceneObject* o = selected_object();
    if (!o) emit error(tr("Select an object first (click it with the Select/Move tool)"));
    return o;
}

}  // namespace easytoy
