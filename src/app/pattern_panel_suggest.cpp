// The Patterns dock's "Suggest seams" row (issue 9): the seams pattern/suggest_seams proposes for
// the selected object, computed on a worker thread (doc/seam_suggestion remembers them, so
// accepting does not compute again), drawn over the model in their own colour until the user
// accepts them all (one undoable suggest_seams step; each is then an ordinary seam the Seam tool
// removes) or rejects them.
#include <QBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "app/background_job.h"
#include "app/editor.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"
#include "core/doc/seam_suggestion.h"

namespace easytoy {

void PatternPanel::build_suggest_row(QBoxLayout* layout) {
    auto* row = new QHBoxLayout;
    suggest_ = new QPushButton(tr("Suggest seams"), this);
    suggest_->setObjectName("suggest_seams");
    // Its tooltip names the strain target: sync_strain_target_texts().
    accept_ = new QPushButton(tr("Accept all"), this);
    accept_->setObjectName("suggest_accept");
    accept_->setToolTip(tr("Add the proposed seams (one step: Undo takes them all back); each can then be removed "
                           "with the Seam tool"));
    reject_ = new QPushButton(tr("Reject"), this);
    reject_->setObjectName("suggest_reject");
    reject_->setToolTip(tr("Forget the proposed seams"));
    accept_->setEnabled(false);
    reject_->setEnabled(false);
    row->addWidget(suggest_, 1);
    row->addWidget(accept_);
    row->addWidget(reject_);
    layout->addLayout(row);
    suggesting_->on_progress = [this] { status_->setText(tr("Suggesting seams… %1 %").arg(suggesting_->percent())); };
    suggesting_->on_finished = [this] { suggest_->setText(tr("Suggest seams")); };
    suggesting_->on_done = [this](SuggestSeamsResult result) { show_proposal(std::move(result)); };
    suggesting_->on_cancelled = [this] { status_->setText(tr("Suggest seams cancelled")); };
    suggesting_->on_failed = [this](const std::exception& e) { status_->setText(QString::fromStdString(e.what())); };
    connect(suggest_, &QPushButton::clicked, this, &PatternPanel::suggest_seams);
    connect(accept_, &QPushButton::clicked, this, &PatternPanel::accept_suggestion);
    connect(reject_, &QPushButton::clicked, this, &PatternPanel::reject_suggestion);
    // A proposal belongs to the mesh and seams it was made for: any other edit makes it stale.
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (suggestion_ && e.kind != ChangeKind::CameraChanged && e.kind != ChangeKind::BackgroundChanged &&
            e.kind != ChangeKind::History)
            reject_suggestion();
    });
}

void PatternPanel::suggest_seams() {
    if (suggesting_->running()) {  // running: this click cancels
        suggesting_->cancel();
        return;
    }
    const SceneObject* o = editor_.require_selection();
    if (!o) return;
    reject_suggestion();
    suggest_object_ = o->id;
    suggest_target_ = editor_.doc().pattern_settings().max_strain;
    const double target = suggest_target_;
    suggest_->setText(tr("Cancel"));
    status_->setText(tr("Suggesting seams for %1…").arg(QString::fromStdString(o->id)));
    // The object by value: its mesh is shared (never edited in place), so the worker reads it safely.
    suggesting_->start([object = *o, target](const Progress& progress) {
        return suggest_seams_for(object, target, progress);
    });
}

void PatternPanel::show_proposal(SuggestSeamsResult result) {
    suggestion_ = std::move(result);
    const SceneObject* o = editor_.doc().find_object(suggest_object_);
    if (!o || suggestion_->seams.empty()) {
        status_->setText(o ? tr("%1 needs no more seams: %2")
                                 .arg(QString::fromStdString(suggest_object_), QString::fromStdString(suggestion_->message))
                           : tr("The part is gone"));
        suggestion_.reset();
        return;
    }
    status_->setText(tr("Proposed %1 seams (%2 darts) on %3: %4. Accept all or Reject.")
                         .arg(suggestion_->seams.size())
                         .arg(suggestion_->darts)
                         .arg(QString::fromStdString(suggest_object_), QString::fromStdString(suggestion_->message)));
    show_suggestion(true);
}

void PatternPanel::show_suggestion(bool on) {
    if (accept_) accept_->setEnabled(on);
    if (reject_) reject_->setEnabled(on);
    if (on && suggestion_)
        viewport_.set_proposed_seams(suggest_object_, suggestion_->seams);
    else
        viewport_.set_proposed_seams({}, {});
}

void PatternPanel::accept_suggestion() {
    if (!suggestion_) return;
    const std::string object = suggest_object_;
    const double target = suggest_target_;
    suggestion_.reset();  // before the edit: its change event must not reject it again
    show_suggestion(false);
    // The remembered proposal makes this instant (doc/seam_suggestion.h).
    if (editor_.run_step({{"op", "suggest_seams"}, {"object", object}, {"max_strain", target}}))
        status_->setText(tr("Seams added: edit or remove them with the Seam tool, or Undo"));
}

void PatternPanel::reject_suggestion() {
    const bool had = suggestion_.has_value();
    suggestion_.reset();
    show_suggestion(false);
    if (had) status_->setText(tr("Proposal rejected"));
}

}  // namespace easytoy
