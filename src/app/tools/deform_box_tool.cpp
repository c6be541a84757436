// The bounding-box tool: two clicks give the axis, the box and its control points appear; a drag
// of a control point deforms live and lands as one deform_box step; a click on a side adds a
// control point to it, a right click on one deletes it.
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
const QColor kBox(41, 115, 242);
constexpr double kGrabPx = 9, kSidePx = 6;

double segment_distance(QPointF p, QPointF a, QPointF b) {
    const QPointF ab = b - a;
    const double l2 = QPointF::dotProduct(ab, ab);
    const double t = l2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}
}  // namespace

BoxDeformTool::BoxDeformTool(Editor& editor, Viewport& viewport, QObject* parent) : Tool(editor, viewport, parent) {
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (clicks_ == 0 || dragged_ >= 0) return;
        if (e.kind == ChangeKind::CameraChanged || e.kind == ChangeKind::Reset ||
            (e.kind == ChangeKind::ObjectRemoved && e.id == object_))
            reset();
        else if (e.kind == ChangeKind::ObjectChanged && e.id == object_ && clicks_ == 2)
            rebuild();  // the box fits the new shape again
    });
}

QString BoxDeformTool::hint() const {
    if (clicks_ == 0) return tr("Bounding box (G): click on the object for the axis' first point");
    if (clicks_ == 1) return tr("Bounding box: click the axis' second point");
    return tr("Bounding box: drag a control point to deform; click a side to add a control point, right-click one "
              "to delete it; Esc ends");
}

void BoxDeformTool::reset() {
    clicks_ = 0;
    dragged_ = -1;
    lattice_.reset();
    box_.reset();
    object_.clear();
    nu_ = nv_ = 0;
    preview_.reset();
    viewport_.set_preview_meshes({});
}

bool BoxDeformTool::rebuild() {
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o) return false;
    try {
        const Camera& cam = editor_.doc().camera();
        lattice_ = object_box_lattice(*o, cam, axis_from_, axis_to_, nu_, nv_);
        nu_ = lattice_->nu(), nv_ = lattice_->nv();
        box_ = std::make_unique<BoxSelection>(*o->mesh, object_to_view(*o, cam), *lattice_);
    } catch (const Error& e) {
        editor_.report_error(QString::fromStdString(e.what()));
        return false;
    }
    viewport_.update();
    return true;
}

int BoxDeformTool::control_point_at(QPointF px) const {
    if (!lattice_) return -1;
    int best = -1;
    double best_d = kGrabPx;
    for (int i = 0; i < lattice_->nu(); ++i)
        for (int j = 0; j < lattice_->nv(); ++j) {
            const QPointF q = viewport_.to_pixel(lattice_->point(i, j));
            const double d = std::hypot(q.x() - px.x(), q.y() - px.y());
            if (d <= best_d) best_d = d, best = i * lattice_->nv() + j;
        }
    return best;
}

void BoxDeformTool::mouse_press(QMouseEvent* event) {
    const QPointF px = event->position();
    const Vec2 uv = viewport_.to_view_plane(px);
    if (event->button() == Qt::RightButton) {
        const int k = control_point_at(px);
        if (k < 0) {
            reset();
            emit status(hint());
            return;
        }
        const int i = k / nv_, j = k % nv_;
        const bool u_side = j == 0 || j == nv_ - 1, v_side = i == 0 || i == nu_ - 1;
        if (u_side && v_side) {
            editor_.report_error(tr("A corner of the box cannot be deleted"));
            return;
        }
        int& count = u_side ? nu_ : nv_;
        if (count <= 2) {
            editor_.report_error(tr("A side keeps at least its two corners"));
            return;
        }
        --count;
        rebuild();
        emit status(tr("%1 × %2 control points").arg(nu_).arg(nv_));
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (clicks_ == 2) {
        const int k = control_point_at(px);
        if (k >= 0) {
            dragged_ = k;
            drag_from_ = lattice_->point(k / nv_, k % nv_);
            return;
        }
        // A click on a side adds a control point to it (one more along that side's direction).
        const Vec2 c00 = lattice_->rest(0, 0), c10 = lattice_->rest(nu_ - 1, 0), c01 = lattice_->rest(0, nv_ - 1),
                   c11 = lattice_->rest(nu_ - 1, nv_ - 1);
        auto near = [&](Vec2 a, Vec2 b) { return segment_distance(px, viewport_.to_pixel(a), viewport_.to_pixel(b)) <= kSidePx; };
        const bool u_side = near(c00, c10) || near(c01, c11), v_side = near(c00, c01) || near(c10, c11);
        if (u_side || v_side) {
            int& count = u_side ? nu_ : nv_;
            if (count >= BoxLattice::kMaxPoints) {
                editor_.report_error(tr("A side holds at most %1 control points").arg(BoxLattice::kMaxPoints));
                return;
            }
            ++count;
            rebuild();
            emit status(tr("%1 × %2 control points").arg(nu_).arg(nv_));
            return;
        }
        reset();  // elsewhere: a new axis
    }
    if (clicks_ == 0) {
        const auto pick = pick_surface(editor_.doc(), uv);
        if (!pick) {
            emit status(tr("Click on the object to deform: its box follows the axis you give"));
            return;
        }
        object_ = pick->object;
        axis_from_ = uv;
        clicks_ = 1;
    } else if (clicks_ == 1) {
        if (norm(uv - axis_from_) < viewport_.mm_per_pixel() * 4) return;
        axis_to_ = uv;
        if (!rebuild()) return reset();
        clicks_ = 2;
    }
    emit status(hint());
    viewport_.update();
}

void BoxDeformTool::mouse_move(QMouseEvent* event) {
    if (dragged_ < 0 || !lattice_) return;
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o) return reset();
    lattice_->set_point(dragged_ / nv_, dragged_ % nv_, viewport_.to_view_plane(event->position()));
    box_->apply(preview_.of(o->mesh), *lattice_);
    viewport_.update_preview_mesh(object_, preview_.mesh(), box_->vertices());
}

void BoxDeformTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || dragged_ < 0) return;
    const int k = dragged_;
    dragged_ = -1;
    const Vec2 to = lattice_->point(k / nv_, k % nv_);
    if (norm(to - drag_from_) > 0) {
        const nlohmann::json step = {
            {"op", "deform_box"},
            {"object", object_},
            {"axis", {to_json(axis_from_), to_json(axis_to_)}},
            {"grid", {nu_, nv_}},
            {"drags", {{{"from", to_json(drag_from_)}, {"to", to_json(to)}}}}};
        if (!editor_.run_step(step)) rebuild();
        else emit status(tr("Deformed %1: drag another control point; click a side to add one, right-click one to "
                            "delete it; Esc ends").arg(QString::fromStdString(object_)));
    }
    preview_.reset();
    viewport_.set_preview_meshes({});
}

bool BoxDeformTool::key_press(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape || clicks_ == 0) return false;
    reset();
    emit status(hint());
    return true;
}

void BoxDeformTool::paint_overlay(QPainter& p) {
    if (clicks_ == 0) return;
    p.setRenderHint(QPainter::Antialiasing);
    if (clicks_ == 1 || !lattice_) {
        p.setPen(QPen(kBox, 1.5));
        p.setBrush(Qt::white);
        p.drawEllipse(viewport_.to_pixel(axis_from_), 5, 5);
        return;
    }
    const BoxLattice& l = *lattice_;
    // The box's boundary as the deformation maps it.
    auto at = [&](double s, double t) {
        const Vec2 rest = l.origin() + (s * l.length_u()) * l.axis_u() + (t * l.length_v()) * l.axis_v();
        return viewport_.to_pixel(l.map(rest));
    };
    QPolygonF outline;
    const int n = 32;
    for (int k = 0; k <= n; ++k) outline << at(double(k) / n, 0);
    for (int k = 0; k <= n; ++k) outline << at(1, double(k) / n);
    for (int k = n; k >= 0; --k) outline << at(double(k) / n, 1);
    for (int k = n; k >= 0; --k) outline << at(0, double(k) / n);
    p.setPen(QPen(kBox, 1.8));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(outline);
    // The axis, and the control points.
    p.setPen(QPen(kBox, 1, Qt::DashLine));
    p.drawLine(viewport_.to_pixel(axis_from_), viewport_.to_pixel(axis_to_));
    p.setPen(QPen(kInk, 1.5));
    for (int i = 0; i < l.nu(); ++i)
        for (int j = 0; j < l.nv(); ++j) {
            const bool hot = dragged_ == i * l.nv() + j;
            p.setBrush(hot ? kBox : QColor(Qt::white));
            const QPointF q = viewport_.to_pixel(l.point(i, j));
            p.drawRect(QRectF(q.x() - 4.5, q.y() - 4.5, 9, 9));
        }
}

}  // namespace easytoy
