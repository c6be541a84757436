#include "app/step_progress.h"

#include <QApplication>
#include <QCoreApplication>
#include <QProgressDialog>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

namespace easytoy {

StepProgress::StepProgress(QWidget* parent, const QString& label)
    : dialog_(std::make_unique<QProgressDialog>(label, QCoreApplication::translate("StepProgress", "Cancel"), 0, 100,
                                                parent)) {
    dialog_->setWindowModality(Qt::WindowModal);
    dialog_->setMinimumDuration(500);
    dialog_->setAutoClose(false);
    dialog_->setAutoReset(false);
    dialog_->setValue(0);
    QApplication::setOverrideCursor(Qt::WaitCursor);
}

StepProgress::~StepProgress() {
    QApplication::restoreOverrideCursor();
    dialog_->close();
}

bool StepProgress::canceled() const { return dialog_->wasCanceled(); }

std::function<bool(double)> StepProgress::callback() {
    return [this](double fraction) {
        // setValue() shows the dialog once the minimum duration has passed.
        dialog_->setValue(std::clamp(int(fraction * 100), 0, 99));
        // Until the (modal) dialog shows, user input waits, so nothing can start a second edit.
        QApplication::processEvents(dialog_->isVisible() ? QEventLoop::AllEvents : QEventLoop::ExcludeUserInputEvents);
        return !dialog_->wasCanceled();
    };
}

QString StepProgress::label_for(const nlohmann::json& step) {
    auto tr = [](const char* s) { return QCoreApplication::translate("StepProgress", s); };
    static const std::map<std::string, const char*> verbs = {
        {"merge", "Merging"},           {"cut", "Cutting"},
        {"symmetrize", "Mirroring"},    {"deform_disk", "Deforming"},
        {"deform_box", "Deforming"},    {"deform_articulate", "Bending"},
        {"sketch", "Inflating"},        {"inflate", "Inflating"},
        {"set_thickness", "Re-inflating"}, {"simplify", "Simplifying"},
        {"smooth", "Smoothing"},        {"refine", "Refining"},
        {"paint_curve", "Painting"},    {"paint_stroke", "Painting"},
        {"fill", "Filling"},            {"paint_layer", "Updating the paint of"},
        {"seam", "Cutting the seam into"}, {"seam_edit", "Updating the seams of"},
        {"patterns", "Building the patterns"}, {"suggest_cut", "Looking for a dart in"},
        {"suggest_seams", "Looking for seams on"}, {"import", "Importing"},
        {"primitive", "Making"},        {"copy", "Copying"},
    };
    const std::string op = step.is_object() && step.contains("op") && step["op"].is_string() ? step["op"].get<std::string>() : "";
    const auto it = verbs.find(op);
    QString label = it != verbs.end() ? tr(it->second) : tr("Running %1").arg(QString::fromStdString(op));
    if (step.is_object() && step.contains("object") && step["object"].is_string())
        label += " " + QString::fromStdString(step["object"].get<std::string>());
    return label + QStringLiteral("…");
}

}  // namespace easytoy
