#include "app/tools/select_tool.h"

#include <QPainter>

#include <cmath>
#include <numbers>

#include "app/editor.h"
#include "app/view_math.h"
#include "app/viewport.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/step_args.h"

namespace easytoy {

namespace {
constexpr double kHandlePx = 7, kRotateOffsetPx = 26;

double angle_of(QPointF d) { return std::atan2(-d.y(), d.x()) * 180 / std::numbers::pi; }  // widget y runs down
}  // namespace

QString SelectTool::hint() const {
    return tr("Select/Move: click an object to select it, drag it to move it in the screen plane; drag the round "
              "handle to turn it (Shift: 15° steps), the square one to scale it; R / Shift+R rotate, ] / [ scale, "
              "Delete removes");
}

std::optional<SelectTool::Handles> SelectTool::handles() const {
    const SceneObject* o = editor_.selected_object();
    if (!o || !o->mesh || o->mesh->empty() || !o->visible) return std::nullopt;
    const Camera& cam = editor_.doc().camera();
    auto [lo, hi] = o->mesh->bounds();
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int k = 0; k < 8; ++k) {
        const Vec3 p{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
        const QPointF q = viewport_.to_pixel(cam.to_view(o->transform.apply(p)));
        x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
    }
    Handles h;
    h.box = QRectF(QPointF(x0, y0), QPointF(x1, y1));
    h.centre = viewport_.to_pixel(cam.to_view(o->transform.apply(0.5 * (lo + hi))));
    h.rotate = QPointF(h.box.center().x(), y0 - kRotateOffsetPx);
    h.scale = QPointF(x1, y1);
    return h;
}

void SelectTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    if (auto h = handles()) {
        auto near = [&](QPointF c) { return std::hypot(event->position().x() - c.x(), event->position().y() - c.y()) <= kHandlePx + 3; };
        const Handle grabbed = near(h->rotate) ? Handle::Rotate : near(h->scale) ? Handle::Scale : Handle::None;
        if (grabbed != Handle::None) {
            handle_ = grabbed;
            dragged_ = editor_.selected();
            press_px_ = event->position();
            angle_deg_ = 0;
            factor_ = 1;
            moved_ = false;
            return;
        }
    }
    const std::string id = viewport_.pick(event->position());
    editor_.select(id);
    dragged_ = id;
    press_px_ = event->position();
    press_uv_ = viewport_.to_view_plane(event->position());
    moved_ = false;
}

void SelectTool::mouse_move(QMouseEvent* event) {
    if (dragged_.empty()) return;
    if (handle_ != Handle::None) {
        const auto h = handles();
        const SceneObject* o = editor_.doc().find_object(dragged_);
        if (!h || !o) return;
        moved_ = true;
        const Camera& cam = editor_.doc().camera();
        if (handle_ == Handle::Rotate) {
            angle_deg_ = angle_of(event->position() - h->centre) - angle_of(press_px_ - h->centre);
            if (event->modifiers() & Qt::ShiftModifier) angle_deg_ = 15 * std::round(angle_deg_ / 15);
            viewport_.set_preview_transform(dragged_, transformed(*o, {}, euler_deg_about_axis(cam.w_axis(), angle_deg_), {1, 1, 1}));
        } else {
            const double d0 = std::hypot(press_px_.x() - h->centre.x(), press_px_.y() - h->centre.y());
            const double d1 = std::hypot(event->position().x() - h->centre.x(), event->position().y() - h->centre.y());
            factor_ = std::clamp(d0 > 1 ? d1 / d0 : 1.0, 0.05, 20.0);
            viewport_.set_preview_transform(dragged_, transformed(*o, {}, {}, {factor_, factor_, factor_}));
        }
        emit status(handle_ == Handle::Rotate ? tr("Turn %1°").arg(angle_deg_, 0, 'f', 1)
                                              : tr("Scale %1 %").arg(factor_ * 100, 0, 'f', 0));
        return;
    }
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
    const Handle handle = handle_;
    const double angle = angle_deg_, factor = factor_;
    cancel();
    if (handle == Handle::Rotate) {
        if (moved && std::abs(angle) > 1e-9)
            editor_.run_step({{"op", "transform"},
                              {"object", id},
                              {"rotate_deg", to_json(euler_deg_about_axis(editor_.doc().camera().w_axis(), angle))}});
        return;
    }
    if (handle == Handle::Scale) {
        if (moved && std::abs(factor - 1) > 1e-9) editor_.run_step({{"op", "transform"}, {"object", id}, {"scale", factor}});
        return;
    }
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
    handle_ = Handle::None;
    viewport_.clear_preview();
}

void SelectTool::paint_overlay(QPainter& p) {
    const auto h = handles();
    if (!h) return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    const QColor ink(0x29, 0x73, 0xf2);
    p.setPen(QPen(ink, 1, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawRect(h->box);
    p.drawLine(QPointF(h->box.center().x(), h->box.top()), h->rotate);
    p.setPen(QPen(ink, 1.5));
    p.setBrush(QColor(255, 255, 255));
    p.drawEllipse(h->rotate, kHandlePx, kHandlePx);
    p.drawRect(QRectF(h->scale - QPointF(kHandlePx - 1, kHandlePx - 1), QSizeF(2 * kHandlePx - 2, 2 * kHandlePx - 2)));
    p.restore();
}

}  // namespace easytoy
