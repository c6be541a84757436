// The local disk tool: O and its normal arrow, the geodesic disk as a colour ramp, Up/Down for r,
// a live drag, one deform_disk step on release.
#include <QFontMetricsF>
#include <QPainter>

#include <cmath>

#include "app/editor.h"
#include "app/tools/deform_tools.h"
#include "app/viewport.h"
#include "core/doc/commands/deform_commands.h"
#include "core/doc/step_args.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {
const QColor kInk(0x33, 0x41, 0x5c);
constexpr double kGrabPx = 14;
constexpr double kArrowPx = 60;   // the arrow of a normal in the view plane
constexpr double kFlatArrow = 0.05;  // shorter (relative): the normal points at the viewer, no head
constexpr double kRingPx = 9;     // the ⊙ drawn around O then

// The colour ramp of the disk: pale yellow at the rim (c = 0) to red at O (c = 1).
QColor ramp(double c) { return QColor::fromHsvF(0.16 * (1 - c), 0.35 + 0.6 * c, 1.0); }
}  // namespace

DiskDeformTool::DiskDeformTool(Editor& editor, Viewport& viewport, QObject* parent) : Tool(editor, viewport, parent) {
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) { on_change(e); });
}

QString DiskDeformTool::hint() const {
    return tr("Local disk (D): click an object to choose the disk's centre; Up/Down change the radius (Shift: finer); "
              "drag from the centre along the arrow to extrude, against it to intrude");
}

void DiskDeformTool::deactivate() {
    cancel_drag();
    disk_.reset();
    object_.clear();
    viewport_.update();
}

void DiskDeformTool::on_change(const ChangeEvent& e) {
    if (object_.empty() || dragging_) return;
    if (e.kind == ChangeKind::Reset || (e.kind == ChangeKind::ObjectRemoved && e.id == object_)) {
        disk_.reset();
        object_.clear();
    } else if (e.kind == ChangeKind::ObjectChanged && e.id == object_) {
        rebuild();  // the same vertex O on the new surface (after a drag, undo or redo)
    }
}

bool DiskDeformTool::choose(Vec2 uv) {
    const auto pick = pick_surface(editor_.doc(), uv);
    if (!pick) return false;
    const SceneObject& o = editor_.doc().object(pick->object);
    object_ = o.id;
    center_ = nearest_corner(*o.mesh, pick->face, pick->local);
    if (!(radius_ > 0)) {
        // A first radius that suits the object: a sixth of its size.
        const Mesh world = o.world_mesh();
        auto [lo, hi] = world.bounds();
        radius_ = std::max(2.0, std::round(norm(hi - lo) / 6));
    }
    rebuild();
    return disk_ != nullptr;
}

void DiskDeformTool::rebuild() {
    disk_.reset();
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o || center_.idx() >= o->mesh->surface().num_vertices()) {
        object_.clear();
        return;
    }
    try {
        disk_ = std::make_unique<DiskSelection>(*o->mesh, center_, radius_, o->transform);
    } catch (const Error& e) {
        editor_.report_error(QString::fromStdString(e.what()));
        object_.clear();
    }
    viewport_.update();
}

void DiskDeformTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const QPointF px = event->position();
    const Camera& cam = editor_.doc().camera();
    const bool on_center = disk_ && std::hypot(px.x() - viewport_.to_pixel(cam.to_view(disk_->center_world())).x(),
                                               px.y() - viewport_.to_pixel(cam.to_view(disk_->center_world())).y()) <= kGrabPx;
    if (!on_center && !choose(viewport_.to_view_plane(px))) {
        disk_.reset();
        object_.clear();
        viewport_.update();
        emit status(tr("Click on an object to choose the disk's centre"));
        return;
    }
    dragging_ = true;
    moved_ = false;
    press_px_ = px;
    magnitude_ = 0;
    emit status(tr("Disk of radius %1 mm around the centre: %2 vertices; drag to extrude or intrude")
                    .arg(radius_, 0, 'f', 1)
                    .arg(disk_->vertices().size()));
}

void DiskDeformTool::mouse_move(QMouseEvent* event) {
    if (!dragging_ || !disk_) return;
    if (!moved_ && (event->position() - press_px_).manhattanLength() < 4) return;
    moved_ = true;
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o) return cancel_drag();
    const Camera& cam = editor_.doc().camera();
    const Vec2 drag = viewport_.to_view_plane(event->position()) - viewport_.to_view_plane(press_px_);
    const Vec3 n = disk_->normal_world();
    magnitude_ = disk_drag_magnitude(drag, {dot(n, cam.u_axis()), dot(n, cam.v_axis())});
    disk_->apply(preview_.of(o->mesh), magnitude_);
    viewport_.update_preview_mesh(object_, preview_.mesh(), disk_->vertices());
    emit status(magnitude_ >= 0 ? tr("Extrude %1 mm").arg(magnitude_, 0, 'f', 1)
                                : tr("Intrude %1 mm").arg(-magnitude_, 0, 'f', 1));
}

void DiskDeformTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    const bool moved = moved_ && magnitude_ != 0;
    const Vec2 drag = viewport_.to_view_plane(event->position()) - viewport_.to_view_plane(press_px_);
    dragging_ = false;
    moved_ = false;
    if (moved && disk_) {
        // The centre as the command finds it again: O's own place on the screen.
        const Vec2 center = editor_.doc().camera().to_view(disk_->center_world());
        editor_.run_step({{"op", "deform_disk"}, {"center", to_json(center)}, {"radius", radius_}, {"drag", to_json(drag)}});
    }
    preview_.reset();
    viewport_.set_preview_meshes({});
}

bool DiskDeformTool::key_press(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape) {
        if (dragging_) cancel_drag();
        else deactivate();
        return true;
    }
    if ((event->key() != Qt::Key_Up && event->key() != Qt::Key_Down) || dragging_) return false;
    const double step = event->modifiers() & Qt::ShiftModifier ? kFineRadiusStep : kRadiusStep;
    if (!(radius_ > 0)) radius_ = 10;
    radius_ = std::clamp(event->key() == Qt::Key_Up ? radius_ * step : radius_ / step, 0.5, 2000.0);
    if (!object_.empty()) rebuild();
    emit status(tr("Disk radius %1 mm%2")
                    .arg(radius_, 0, 'f', 1)
                    .arg(disk_ ? tr(": %1 vertices").arg(disk_->vertices().size()) : QString()));
    return true;
}

void DiskDeformTool::cancel_drag() {
    dragging_ = false;
    moved_ = false;
    preview_.reset();
    viewport_.set_preview_meshes({});
}

void DiskDeformTool::paint_overlay(QPainter& p) {
    const SceneObject* o = disk_ ? editor_.doc().find_object(object_) : nullptr;
    if (!o) return;
    const Camera& cam = editor_.doc().camera();
    const Vec3 w = cam.w_axis();
    const Mesh& mesh = *o->mesh;
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    // The disk, on the side facing the viewer, coloured by c(r'); during a drag where it now is.
    const Vec3 shift = magnitude_ * disk_->normal_world();
    const auto& vs = disk_->vertices();
    const auto& ws = disk_->weights();
    for (std::size_t i = 0; i < vs.size(); ++i) {
        const Vec3 n = o->transform.apply_linear(vertex_normal(mesh, vs[i]));
        if (dot(n, w) < 0) continue;
        Vec3 q = o->transform.apply(mesh.position(vs[i]));
        if (dragging_) q = q + ws[i] * shift;
        p.setBrush(ramp(ws[i]));
        p.drawEllipse(viewport_.to_pixel(cam.to_view(q)), 2.2, 2.2);
    }
    // O and its normal, as an arrow on the screen (a ring when the normal points at the viewer).
    const QLineF arrow = arrow_px();
    const QPointF c = arrow.p1(), tip = arrow.p2(), d = (tip - c) / kArrowPx;
    p.setPen(QPen(kInk, 2.5, Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    p.drawLine(c, tip);
    const double len = std::hypot(d.x(), d.y());
    if (len > kFlatArrow) {
        const QPointF u = d / len, side(-u.y(), u.x());
        p.setBrush(kInk);
        p.drawPolygon(QPolygonF({tip + 4 * u, tip - 8 * u + 5 * side, tip - 8 * u - 5 * side}));
    }
    if (dot(disk_->normal_world(), w) > 0.9) {  // pointing out of the screen: the usual ⊙
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(c, kRingPx, kRingPx);
    }
    p.setBrush(Qt::white);
    p.setPen(QPen(kInk, 1.5));
    p.drawEllipse(c, 4.5, 4.5);
    // The label on a light card (it stands over the colour ramp), away from the arrow.
    const QRectF label = radius_label_px();
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 200));
    p.drawRoundedRect(label, 3, 3);
    p.setPen(kInk);
    p.drawText(label, Qt::AlignCenter, radius_text());
}

QLineF DiskDeformTool::arrow_px() const {
    if (!disk_) return {};
    const Camera& cam = editor_.doc().camera();
    const Vec3 shift = dragging_ ? magnitude_ * disk_->normal_world() : Vec3{};
    const Vec3 nw = disk_->normal_world();
    const QPointF c = viewport_.to_pixel(cam.to_view(disk_->center_world() + shift));
    const QPointF d(dot(nw, cam.u_axis()), -dot(nw, cam.v_axis()));
    return {c, c + kArrowPx * d};
}

QString DiskDeformTool::radius_text() const { return tr("r = %1 mm").arg(radius_, 0, 'f', 1); }

QRectF DiskDeformTool::radius_label_px() const {
    const QLineF arrow = arrow_px();
    const QSizeF size = QFontMetricsF(viewport_.font()).size(0, radius_text()) + QSizeF(8, 4);
    // Straight back from the arrow (to the right when it points at the viewer), clear of O's ring
    // and of the arrowhead, which can reach back past O when the arrow is short.
    const double len = arrow.length();
    const QPointF back = len > kFlatArrow * kArrowPx ? -(arrow.p2() - arrow.p1()) / len : QPointF(1, 0);
    const double reach = std::abs(back.x()) * size.width() / 2 + std::abs(back.y()) * size.height() / 2;
    QRectF r(QPointF(), size);
    r.moveCenter(arrow.p1() + (kRingPx + 4 + reach) * back);
    return r;
}

}  // namespace easytoy
