#include "app/tools/place_tool.h"

#include "app/editor.h"
#include "app/viewport.h"
#include "core/doc/commands/boolean_commands.h"

namespace easytoy {

void PlaceTool::arm(const QString& what, std::function<void(Vec3)> place, std::function<void()> done) {
    what_ = what;
    place_ = std::move(place);
    done_ = std::move(done);
}

QString PlaceTool::hint() const { return tr("Click where the %1 goes (Esc: cancel)").arg(what_); }

void PlaceTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !place_) return;
    const Vec2 uv = viewport_.to_view_plane(event->position());
    const Camera& cam = editor_.doc().camera();
    Vec3 centre = cam.to_world(uv);
    if (auto hit = pick_object(editor_.doc(), uv)) centre = hit->hit.point;  // on the surface clicked
    auto place = std::move(place_);
    auto done = std::move(done_);
    place_ = nullptr;
    place(centre);
    if (done) done();
}

bool PlaceTool::key_press(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape) return false;
    place_ = nullptr;
    if (done_) std::move(done_)();
    return true;
}

}  // namespace easytoy
