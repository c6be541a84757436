// src/app/editor.h — the window's hold on the Document: runs recipe steps as commands, keeps the
// selection, and relays the Document's change events as a Qt signal.
//
// Every GUI edit goes through run_step(): the tool builds the recipe step (the JSON of
// ../shared/docs/RECIPES.md), the CommandRegistry makes the command, the Document executes it. So a
// GUI session and a recipe share one code path and undo works for everything.
#pragma once
#include <QObject>
#include <QString>
#include <QWidget>
#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "core/doc/document.h"

namespace easytoy {

class Editor : public QObject {
    Q_OBJECT
public:
    explicit Editor(QObject* parent = nullptr);
    ~Editor() override;

    Document& doc() { return doc_; }
    const Document& doc() const { return doc_; }

    //! Makes and executes the step's command. On an easytoy::Error the scene is unchanged,
    //! error() is emitted with the message and false is returned. Repair warnings (import) go to
    //! warning().
    //! `progress` (optional) is told how far a long step is; returning false cancels it. Without
    //! one, and with a progress parent set, a step that runs past half a second shows a
    //! StepProgress dialog with Cancel. A step asked for while another runs (from a timer during
    //! the progress dialog) is refused with error() and false.
    bool run_step(const nlohmann::json& step, std::function<bool(double)> progress = {});
    //! run_step() for the repeated steps of one gesture (Up/Down on a paint curve's width): when
    //! the newest undo step was run here with the same `gesture` and nothing was done or undone
    //! since, the two become one undo step (Command::merge_with).
    bool run_gesture_step(const nlohmann::json& step, const std::string& gesture);
    //! The window the progress dialogs of long steps belong to (nullptr: no dialogs).
    void set_progress_parent(QWidget* parent) { progress_parent_ = parent; }
    //! True while a step runs.
    bool busy() const { return busy_; }
    bool undo();
    bool redo();

    //! The selected object's id, empty when nothing is selected.
    const std::string& selected() const { return selected_; }
    const SceneObject* selected_object() const;
    void select(const std::string& id);
    //! The selected object, or nullptr after emitting error("Select an object first…").
    const SceneObject* require_selection();

    //! Shows an error the way operation errors are shown (near the cursor and in the status bar).
    void report_error(const QString& message) { emit error(message); }

signals:
    void changed(const easytoy::ChangeEvent& event);
    void selection_changed();
    void error(const QString& message);
    void warning(const QString& message);

private:
    bool run(const nlohmann::json& step, std::function<bool(double)> progress, bool merge);

    Document doc_;
    int token_ = 0;
    std::string selected_;
    QWidget* progress_parent_ = nullptr;
    bool busy_ = false;
    //! The gesture of the newest step run_gesture_step() ran, and the history state it left.
    std::string gesture_;
    std::uint64_t gesture_state_ = 0;
};

}  // namespace easytoy
