// The smoothness actions of the modeling toolbar: Clear region, Simplify, Smooth and Refine (the
// region lasso tool itself is registered with the others, main_window_actions.cpp). Each action builds the recipe step of docs/recipes.md (with the region's
// lasso when one is active, else for the whole selected object) and runs it through the Editor,
// so it is one undoable command. Long operations show a progress dialog with Cancel after half a
// second; cancelling leaves the object as it was.
#include <QAction>
#include <QStatusBar>

#include "app/editor.h"
#include "app/main_window.h"
#include "app/region_selection.h"
#include "app/tools/tool.h"
#include "app/viewport.h"
#include "core/doc/step_args.h"

namespace easytoy {

void MainWindow::build_ops_actions() {
    QAction* clear = make_action("region_clear", tr("Clear region"), "lasso_clear", {QKeySequence(Qt::SHIFT | Qt::Key_L)},
                                 tr("Forget the lassoed region: the tools act on the whole selected object again"));
    connect(clear, &QAction::triggered, this, [this] {
        region_->clear();
        statusBar()->showMessage(tr("Region cleared"), 4000);
    });
    auto sync = [this, clear] { clear->setEnabled(region_->active()); };
    connect(region_, &RegionSelection::changed, this, sync);
    sync();

    connect(make_action("simplify", tr("Simplify"), "simplify", {QKeySequence(Qt::SHIFT | Qt::Key_S)},
                        tr("Halve the triangles (quadric error metrics) of the lassoed region, or of the selected "
                           "object; the border of a region stays put")),
            &QAction::triggered, this, [this] { run_smoothness_op("simplify"); });
    connect(make_action("smooth", tr("Smooth"), "smooth", {QKeySequence(Qt::SHIFT | Qt::Key_M)},
                        tr("Smooth the lassoed region, or the selected object: 10 umbrella steps that even out the "
                           "triangles, keeping the volume; a region fades out at its border")),
            &QAction::triggered, this, [this] { run_smoothness_op("smooth"); });
    connect(make_action("refine", tr("Refine"), "refine", {QKeySequence(Qt::SHIFT | Qt::Key_D)},
                        tr("Split every triangle of the lassoed region, or of the selected object, in four (the "
                           "triangles around a region in two)")),
            &QAction::triggered, this, [this] { run_smoothness_op("refine"); });
}

void MainWindow::run_smoothness_op(const std::string& op) {
    if (viewport_->tool()) viewport_->tool()->commit_pending();
    std::string object;
    nlohmann::json step = {{"op", op}};
    // An edit keeps the camera. The step reads its lasso on the current view plane, so a lasso
    // drawn before a zoom or pan is shifted onto it; after a turn of the view the step runs in
    // the lasso's own view and the camera comes back (a camera move is not an edit).
    std::optional<Camera> come_back;
    if (region_->active()) {
        object = region_->object();
        std::optional<std::vector<Vec2>> stroke = region_->stroke_in(editor_->doc().camera());
        if (!stroke) {
            come_back = editor_->doc().camera();
            editor_->doc().set_camera(region_->view());
            stroke = region_->stroke();
        }
        nlohmann::json lasso = nlohmann::json::array();
        for (Vec2 p : *stroke) lasso.push_back(to_json(p));
        step["region"] = std::move(lasso);
        if (region_->through()) step["through"] = true;
    } else {
        const SceneObject* o = editor_->require_selection();
        if (!o) return;
        object = o->id;
    }
    step["object"] = object;
    if (op == "simplify") step["ratio"] = 0.5;
    if (op == "smooth") step["iterations"] = 10;

    const SceneObject& before = editor_->doc().object(object);
    const std::size_t faces_before = before.mesh ? before.mesh->num_faces() : 0;
    const bool ok = editor_->run_step(step);  // a progress dialog with Cancel after half a second
    if (come_back) editor_->doc().set_camera(*come_back);
    if (!ok) return;
    const SceneObject* after = editor_->doc().find_object(object);
    const std::size_t faces_after = after && after->mesh ? after->mesh->num_faces() : 0;
    const QString done = op == "simplify" ? tr("Simplified") : op == "smooth" ? tr("Smoothed") : tr("Refined");
    statusBar()->showMessage(tr("%1 %2%3: %4 → %5 triangles (Ctrl+Z undoes)")
                                 .arg(done)
                                 .arg(QString::fromStdString(object))
                                 .arg(region_->active() ? tr(" (region)") : QString())
                                 .arg(faces_before)
                                 .arg(faces_after),
                             8000);
}

}  // namespace easytoy
