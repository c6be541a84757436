// The articulate tool: joint, bone end, a live turn of the part beyond the joint, one
// deform_articulate step on release.
#include <QPainter>

#include <cmath>
#include <numbers>

#include "app/editor.h"
#include "app/tools/deform_tools.h"
#include "app/viewport.h"
#include "core/doc/commands/deform_commands.h"
#include "core/doc/step_args.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {
const QColor kInk(0x33, 0x41, 0x5c);
const QColor kBone(41, 115, 242);
constexpr double kGrabPx = 14;
}  // namespace

ArticulateTool::ArticulateTool(Editor& editor, Viewport& viewport, QObject* parent) : Tool(editor, viewport, parent) {
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (stage_ == Stage::Joint || dragging_) return;
        // The joint and bone are points on the screen: another view, or the object gone, ends them.
        if (e.kind == ChangeKind::CameraChanged || e.kind == ChangeKind::Reset ||
            (e.kind == ChangeKind::ObjectRemoved && e.id == object_))
            reset();
        else if (e.kind == ChangeKind::ObjectChanged && e.id == object_ && stage_ == Stage::Ready)
            rebuild();
    });
}

QString ArticulateTool::hint() const {
    switch (stage_) {
        case Stage::Joint: return tr("Articulate (J): click the joint on an object");
        case Stage::BoneEnd: return tr("Articulate: click the end of the bone (the part beyond the joint turns)");
        case Stage::Ready: break;
    }
    return tr("Articulate: drag the bone's end to turn the part about the joint; Up/Down change the blending band; "
              "Esc or right click starts over");
}

void ArticulateTool::reset() {
    stage_ = Stage::Joint;
    dragging_ = false;
    part_.reset();
    object_.clear();
    preview_.reset();
    viewport_.set_preview_meshes({});
}

bool ArticulateTool::rebuild() {
    part_.reset();
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o) return false;
    try {
        std::optional<VertexId> seed;
        if (auto end = pick_surface(editor_.doc(), bone_end_, object_)) seed = nearest_corner(*o->mesh, end->face, end->local);
        ArticulateOptions options;
        options.band_mm = band_;
        part_ = std::make_unique<ArticulateSelection>(*o->mesh, object_to_view(*o, editor_.doc().camera()), joint_,
                                                      bone_end_, seed, nullptr, options);
    } catch (const Error& e) {
        editor_.report_error(QString::fromStdString(e.what()));
        return false;
    }
    viewport_.update();
    return true;
}

void ArticulateTool::mouse_press(QMouseEvent* event) {
    if (event->button() == Qt::RightButton) {
        reset();
        emit status(hint());
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    const Vec2 uv = viewport_.to_view_plane(event->position());
    if (stage_ == Stage::Ready) {
        const QPointF end = viewport_.to_pixel(bone_end_);
        if (std::hypot(event->position().x() - end.x(), event->position().y() - end.y()) <= kGrabPx && part_) {
            dragging_ = true;
            to_ = bone_end_;
            return;
        }
        reset();  // a click elsewhere starts a new joint
    }
    if (stage_ == Stage::Joint) {
        const auto pick = pick_surface(editor_.doc(), uv);
        if (!pick) {
            emit status(tr("The joint must be on an object: click on one"));
            return;
        }
        object_ = pick->object;
        joint_ = uv;
        stage_ = Stage::BoneEnd;
    } else if (stage_ == Stage::BoneEnd) {
        if (norm(uv - joint_) * 1.0 < viewport_.mm_per_pixel() * 4) return;
        bone_end_ = uv;
        if (!rebuild()) return;
        stage_ = Stage::Ready;
    }
    emit status(hint());
    viewport_.update();
}

void ArticulateTool::mouse_move(QMouseEvent* event) {
    if (!dragging_ || !part_) return;
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o) return reset();
    to_ = viewport_.to_view_plane(event->position());
    const double angle = articulate_angle(joint_, bone_end_, to_);
    part_->apply(preview_.of(o->mesh), angle);
    viewport_.update_preview_mesh(object_, preview_.mesh(), part_->vertices());
    emit status(tr("Turn %1°").arg(angle * 180 / std::numbers::pi, 0, 'f', 1));
}

void ArticulateTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    if (norm(to_ - bone_end_) > viewport_.mm_per_pixel() * 2 && norm(to_ - joint_) > 1e-3) {
        nlohmann::json step = {{"op", "deform_articulate"}, {"joint", to_json(joint_)}, {"bone_end", to_json(bone_end_)},
                               {"to", to_json(to_)}};
        if (band_ > 0) step["band"] = band_;
        const Vec2 next = to_;
        if (editor_.run_step(step)) {
            bone_end_ = next;  // the bone now points where it was dragged: the next drag goes on from there
            rebuild();
        }
    }
    preview_.reset();
    viewport_.set_preview_meshes({});
}

bool ArticulateTool::key_press(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && stage_ != Stage::Joint) {
        reset();
        emit status(hint());
        return true;
    }
    if ((event->key() != Qt::Key_Up && event->key() != Qt::Key_Down) || stage_ != Stage::Ready || dragging_) return false;
    const double current = band_ > 0 ? band_ : 0.4 * norm(bone_end_ - joint_);
    const double step = event->modifiers() & Qt::ShiftModifier ? 1.03 : 1.15;
    band_ = std::clamp(event->key() == Qt::Key_Up ? current * step : current / step, 0.2, 2000.0);
    rebuild();
    emit status(tr("Blending band %1 mm wide").arg(band_, 0, 'f', 1));
    return true;
}

void ArticulateTool::paint_overlay(QPainter& p) {
    if (stage_ == Stage::Joint) return;
    p.setRenderHint(QPainter::Antialiasing);
    const QPointF j = viewport_.to_pixel(joint_);
    if (stage_ == Stage::Ready) {
        const Vec2 end = dragging_ ? to_ : bone_end_;
        const QPointF e = viewport_.to_pixel(end);
        // The band's two edges, perpendicular to the bone.
        const Vec2 bone = bone_end_ - joint_;
        const Vec2 dir = (1.0 / norm(bone)) * bone, side{-dir.y, dir.x};
        const double half = 0.5 * (part_ ? part_->band() : 0.4 * norm(bone));
        const double reach = 0.6 * norm(bone) + 10;
        p.setPen(QPen(kBone, 1.2, Qt::DashLine));
        for (const double s : {-half, half})
            p.drawLine(viewport_.to_pixel(joint_ + s * dir - reach * side), viewport_.to_pixel(joint_ + s * dir + reach * side));
        if (dragging_) {
            p.setPen(QPen(kBone, 1.5, Qt::DotLine));
            p.drawLine(j, viewport_.to_pixel(bone_end_));
        }
        p.setPen(QPen(kBone, 3, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(j, e);
        p.setPen(QPen(kInk, 1.5));
        p.setBrush(QColor(0xf2, 0xa6, 0x5a));
        p.drawEllipse(e, 6, 6);
    }
    p.setPen(QPen(kInk, 1.5));
    p.setBrush(Qt::white);
    p.drawEllipse(j, 6, 6);
    p.setBrush(kInk);
    p.drawEllipse(j, 2, 2);
}

}  // namespace easytoy
