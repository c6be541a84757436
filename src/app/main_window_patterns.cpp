// The sewing actions of the seams toolbar: the outline seam (front/back split), seams where parts
// join (each merged limb its own piece), the Patterns dock
// with the flat pieces, Suggest seams and exporting the pattern (the Seam tool is registered with
// the other tools, main_window_actions.cpp).
#include <QAction>
#include <QStatusBar>
#include <QToolBar>

#include "app/editor.h"
#include "app/main_window.h"
#include "app/paint_layers_panel.h"
#include "app/parts_panel.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"

namespace easytoy {

void MainWindow::build_pattern_actions() {
    connect(make_action("seam_outline", tr("Outline seam"), "seam_outline", {QKeySequence(Qt::SHIFT | Qt::Key_N)},
                        tr("Sew the selected part along its outline as seen now: the classic front and back pieces")),
            &QAction::triggered, this, [this] {
                const SceneObject* o = editor_->require_selection();
                if (!o) return;
                const QString id = QString::fromStdString(o->id);
                if (editor_->run_step({{"op", "seam"}, {"outline", o->id}}))
                    statusBar()->showMessage(tr("“%1” is sewn along its outline: a front and a back piece. "
                                                "The Patterns view (Ctrl+P) shows them")
                                                 .arg(id),
                                             8000);
            });
    connect(make_action("seam_joins", tr("Seams where parts join"), "seam_joins", {QKeySequence(Qt::SHIFT | Qt::Key_J)},
                        tr("Sew the selected part where parts were merged into it: each ear, leg or head its own piece, "
                           "as plush makers sew limbs on")),
            &QAction::triggered, this, [this] {
                const SceneObject* o = editor_->require_selection();
                if (!o) return;
                const QString id = QString::fromStdString(o->id);
                const int before = static_cast<int>(o->seams.size());
                if (editor_->run_step({{"op", "seam"}, {"joins", o->id}})) {
                    const SceneObject* after = editor_->doc().find_object(id.toStdString());
                    const int added = after ? static_cast<int>(after->seams.size()) - before : 0;
                    const QString seams = added == 1 ? tr("1 new seam") : tr("%1 new seams").arg(added);
                    statusBar()->showMessage(tr("“%1” is sewn where its parts join: %2. The Patterns view (Ctrl+P) "
                                                "shows the pieces; Suggest seams opens what is left into flat pieces")
                                                 .arg(id, seams),
                                             8000);
                }
            });
    QAction* show = make_action("seams_show", tr("Show seams"), "seams_show", {QKeySequence(Qt::ALT | Qt::Key_N)},
                                tr("Show or hide the seams drawn on the model"));
    show->setCheckable(true);
    show->setChecked(true);
    connect(show, &QAction::toggled, viewport_, &Viewport::set_seams_visible);

    patterns_panel_ = new PatternPanel(*editor_, *viewport_, this);
    addDockWidget(Qt::RightDockWidgetArea, patterns_panel_);
    // The paint layers and the patterns share the right side as tabs (the view keeps its width).
    if (layers_panel_) {
        tabifyDockWidget(layers_panel_, patterns_panel_);
        patterns_panel_->raise();
    }
    // The parts list, a third tab there (issue 21: names, colours, show/hide in one place).
    auto* parts = new PartsPanel(*editor_, this);
    addDockWidget(Qt::RightDockWidgetArea, parts);
    tabifyDockWidget(patterns_panel_, parts);
    patterns_panel_->raise();
    make_dock_action(parts, "parts_view", tr("Parts"), "", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L),
                     tr("Show the list of parts: select, rename, recolour, show or hide them"));
    make_dock_action(patterns_panel_, "patterns_view", tr("Patterns view"), "patterns", QKeySequence(Qt::CTRL | Qt::Key_P),
                     tr("Show the flat pattern pieces the seams make, beside the model"));
    connect(patterns_panel_, &QDockWidget::visibilityChanged, this, [this](bool on) {
        if (on) patterns_panel_->rebuild();
    });
    // Suggest seams: proposals on a worker thread, shown in the Patterns dock (Accept all / Reject).
    connect(make_action("seam_suggest", tr("Suggest seams"), "seam_suggest", {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N)},
                        tr("Propose seams for the selected part so every piece stretches less than the strain target, "
                           "with few pieces; accept or reject them in the Patterns view")),
            &QAction::triggered, this, [this] {
                patterns_panel_->show();
                patterns_panel_->raise();
                patterns_panel_->suggest_seams();
            });
    connect(make_action("pattern_export", tr("Export pattern…"), "pattern_export",
                        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E)},
                        tr("Write the pattern pieces: PDF at 1:1 tiled on paper, SVG, DXF, PNG or the JSON report")),
            &QAction::triggered, this, [this] {
                patterns_panel_->show();
                patterns_panel_->export_to_file();  // waits for the pieces if they are being made
            });
}

}  // namespace easytoy
