#include "app/tools/reference_tool.h"

#include <cmath>

#include "app/editor.h"
#include "app/viewport.h"
#include "core/doc/step_args.h"

namespace easytoy {

ReferenceTool::ReferenceTool(Editor& editor, Viewport& viewport, QObject* parent) : Tool(editor, viewport, parent) {
    wheel_timer_.setSingleShot(true);
    wheel_timer_.setInterval(400);
    connect(&wheel_timer_, &QTimer::timeout, this, &ReferenceTool::commit);
}

QString ReferenceTool::hint() const {
    return tr("Move reference image: drag to move the drawing, wheel to make it larger or smaller");
}

void ReferenceTool::commit_pending() {
    if (!wheel_timer_.isActive()) return;
    wheel_timer_.stop();
    commit();
}

void ReferenceTool::deactivate() {
    commit_pending();
    dragging_ = false;
    viewport_.set_background_preview({}, 1);
}

void ReferenceTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    if (!editor_.doc().background()) {
        editor_.report_error(tr("There is no reference image in this view: open one first (View > Open reference image)"));
        return;
    }
    dragging_ = true;
    press_uv_ = viewport_.to_view_plane(event->position());
}

void ReferenceTool::mouse_move(QMouseEvent* event) {
    if (!dragging_) return;
    viewport_.set_background_preview(viewport_.to_view_plane(event->position()) - press_uv_, scale_);
}

void ReferenceTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    commit();
}

bool ReferenceTool::wheel(QWheelEvent* event) {
    if (!editor_.doc().background()) return false;
    scale_ *= std::pow(1.1, event->angleDelta().y() / 120.0);
    viewport_.set_background_preview(viewport_.background_preview_offset(), scale_);
    wheel_timer_.start();
    return true;
}

void ReferenceTool::commit() {
    const Background* bg = editor_.doc().background();
    const Vec2 offset = viewport_.background_preview_offset();
    const double scale = scale_;
    scale_ = 1;
    viewport_.set_background_preview({}, 1);
    if (!bg || (offset == Vec2{} && scale == 1)) return;
    editor_.run_step({{"op", "background"},
                      {"center", to_json(bg->center + offset)},
                      {"width_mm", bg->width_mm * scale}});
}

}  // namespace easytoy
