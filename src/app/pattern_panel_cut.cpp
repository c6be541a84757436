// The Patterns dock's "Suggest cut" row (issue 9): the dart pattern/suggest_cut proposes for the
// selected piece (or the most stretched one), drawn on the model as a dashed line
// (Viewport::set_proposal) until the user accepts it (the undoable suggest_cut step) or rejects it.
#include <QBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "app/editor.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"
#include "core/pattern/suggest_cut.h"
#include "core/util/errors.h"

namespace easytoy {

void PatternPanel::build_cut_row(QBoxLayout* layout, QWidget* body) {
    auto* darts = new QHBoxLayout;
    suggest_cut_ = new QPushButton(tr("Suggest cut"), body);
    suggest_cut_->setObjectName("suggest_cut");
    suggest_cut_->setToolTip(tr("Propose a dart into the selected piece's most stretched area (no piece selected: "
                                "the most stretched piece), shown on the model"));
    accept_cut_ = new QPushButton(tr("Accept"), body);
    accept_cut_->setObjectName("suggest_cut_accept");
    accept_cut_->setToolTip(tr("Add the proposed dart as a seam (undoable)"));
    reject_cut_ = new QPushButton(tr("Reject"), body);
    reject_cut_->setObjectName("suggest_cut_reject");
    reject_cut_->setToolTip(tr("Forget the proposed dart"));
    accept_cut_->setEnabled(false);
    reject_cut_->setEnabled(false);
    darts->addWidget(suggest_cut_);
    darts->addWidget(accept_cut_);
    darts->addWidget(reject_cut_);
    darts->addStretch(1);
    layout->addLayout(darts);
    connect(suggest_cut_, &QPushButton::clicked, this, &PatternPanel::propose_cut);
    connect(accept_cut_, &QPushButton::clicked, this, &PatternPanel::accept_cut);
    connect(reject_cut_, &QPushButton::clicked, this, &PatternPanel::clear_cut_proposal);
}

void PatternPanel::propose_cut() {
    clear_cut_proposal();
    if (!set_ || busy()) {
        status_->setText(set_ ? tr("The pieces are being remade: Suggest cut again in a moment")
                              : tr("No pattern pieces yet: draw seams first"));
        return;
    }
    int piece = view_->selected();
    auto strain_of = [this](int i) {
        const auto [oi, patch] = set_->piece_source[std::size_t(i)];
        return set_->objects[std::size_t(oi)].flats[std::size_t(patch)].mean_edge_strain;
    };
    if (piece < 0 || piece >= int(set_->pieces.size())) {
        piece = -1;
        for (int i = 0; i < int(set_->pieces.size()); ++i)
            if (piece < 0 || strain_of(i) > strain_of(piece)) piece = i;
        if (piece < 0) return;
        view_->select(piece);
        highlight(piece);
    }
    const auto [oi, patch] = set_->piece_source[std::size_t(piece)];
    const ObjectPattern& op = set_->objects[std::size_t(oi)];
    const SceneObject* o = editor_.doc().find_object(op.object);
    if (!o) return;
    SuggestedCut cut;
    try {
        cut = suggest_cut(op.cut.patches[std::size_t(patch)], op.flats[std::size_t(patch)]);
    } catch (const Error& e) {
        status_->setText(QString::fromStdString(e.what()));
        return;
    }
    const QString name = QString::fromStdString(set_->pieces[std::size_t(piece)].name);
    if (cut.path.size() < 2) {
        status_->setText(tr("%1: no dart to suggest").arg(name));
        return;
    }
    std::vector<Vec3> world;
    for (const CutPoint& c : cut.path) world.push_back(o->transform.apply(c.position));
    viewport_.set_proposal(std::move(world));
    proposal_object_ = op.object;
    proposal_patch_ = patch;
    accept_cut_->setEnabled(true);
    reject_cut_->setEnabled(true);
    status_->setText(tr("%1 (mean strain %2 %): a %3 mm dart into its most stretched area. Accept or Reject?")
                         .arg(name)
                         .arg(strain_of(piece) * 100, 0, 'f', 1)
                         .arg(cut.length, 0, 'f', 0));
}

void PatternPanel::accept_cut() {
    if (proposal_patch_ < 0) return;
    const nlohmann::json step = {{"op", "suggest_cut"}, {"object", proposal_object_}, {"piece", proposal_patch_ + 1}};
    clear_cut_proposal();
    editor_.run_step(step);  // errors go to the window's error report; the pieces rebuild on the change
}

void PatternPanel::clear_cut_proposal() {
    proposal_patch_ = -1;
    proposal_object_.clear();
    if (accept_cut_) accept_cut_->setEnabled(false);
    if (reject_cut_) reject_cut_->setEnabled(false);
    if (!viewport_.proposal().empty()) viewport_.set_proposal({});
}

}  // namespace easytoy
