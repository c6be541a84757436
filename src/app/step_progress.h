// src/app/step_progress.h — the progress dialog of one long recipe step run from the window.
//
// Contract: construct it before the step, pass callback() as the step's progress; the dialog
// stays hidden for the first half second (so quick edits never flash a dialog), then shows the
// fraction done with a Cancel button. Until it shows, user input waits (the window cannot start a
// second edit); once shown it is window-modal. Pressing Cancel makes the callback return false,
// which cancels the step (OperationCancelled: the document is unchanged). The wait cursor is
// shown while the step runs. Destroying it closes the dialog and restores the cursor.
#pragma once
#include <QString>

#include <functional>
#include <memory>

#include <nlohmann/json_fwd.hpp>

class QProgressDialog;
class QWidget;

namespace easytoy {

class StepProgress {
public:
    StepProgress(QWidget* parent, const QString& label);
    ~StepProgress();
    StepProgress(const StepProgress&) = delete;
    StepProgress& operator=(const StepProgress&) = delete;

    //! Reports a fraction 0..1; false once the user has pressed Cancel.
    std::function<bool(double)> callback();
    bool canceled() const;

    //! What the dialog says for a step: "Merging…", "Cutting body…", "Painting head…".
    static QString label_for(const nlohmann::json& step);

private:
    std::unique_ptr<QProgressDialog> dialog_;
};

}  // namespace easytoy
