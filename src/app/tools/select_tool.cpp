#include "app/tools/select_tool.h"

#include "app/editor.h"
#include "app/viewport.h"
#include "core/doc/step_args.h"

namespace easytoy {

QString SelectTool::hint() const {
    return tr("Select/Move: click an object to select it, drag it to move it in the screen plane; "
              "R / Shift+R rotate, ] / [ scale, Delete removes");
}

void SelectTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const std::string id = viewport_.pick(event->position());
    editor_.select(id);
    dragged_ = id;
    press_px_ = event->position();
    press_uv_ = viewport_.to_view_plane(event->position());
    moved_ = false;
}

void SelectTool::mouse_move(QMouseEvent* event) {
    if (dragged_.empty()) return;
    // A few pixels of slack, so a click that jitters does not become a move.
    if (!moved_ && (event->position() - press_px_).manhattanLength() < 4) return;
    moved_ = true;
    const Vec2 d = viewport_.to_view_plane(event->position()) - press_uv_;
    const Camera& c = editor_.doc().camera();
    viewport_.set_preview(dragged_, d.x * c.u_axis() + d.y * c.v_axis());
}

void SelectTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || dragged_.empty()) return;
    const std::string id = dragged_;
    const Vec3 offset = viewport_.preview_offset();
    const bool moved = moved_;
    cancel();
    if (moved && norm(offset) > 0)
        editor_.run_step({{"op", "transform"}, {"object", id}, {"translate", to_json(offset)}});
}

bool SelectTool::key_press(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape || dragged_.empty()) return false;
    cancel();
    return true;
}

void SelectTool::cancel() {
    dragged_.clear();
    moved_ = false;
    viewport_.clear_preview();
}

}  // namespace easytoy
