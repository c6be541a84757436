#include "app/tools/paint_tool.h"

#include <QPainter>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "app/editor.h"
#include "app/paint_state.h"
#include "app/viewport.h"
#include "core/doc/step_args.h"
#include "core/paint/anchor.h"
#include "core/util/errors.h"
#include "core/view/view_orientation.h"

namespace easytoy {

namespace {

constexpr double kGrabPx = 7;

QColor qcolor(Color c) { return QColor(c.r, c.g, c.b); }

}  // namespace

PaintTool::PaintTool(Mode mode, PaintState& state, Editor& editor, Viewport& viewport, QObject* parent)
    : Tool(editor, viewport, parent), mode_(mode), state_(state) {
    if (mode_ != Mode::Curve) return;
    connect(&state_, &PaintState::width_changed, this, &PaintTool::apply_width);
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (active_ && e.kind == ChangeKind::ObjectChanged && e.id == state_.edit_object) show_edited_width();
    });
}

QString PaintTool::hint() const {
    switch (mode_) {
        case Mode::Curve:
            return tr("Paint curve: draw a line on the surface (Up/Down: width); then drag its control points, click "
                      "on the curve to add one, right-click one to delete it");
        case Mode::Stroke: return tr("Freehand stroke: paint on the surface as with a brush (Up/Down: width)");
        case Mode::Fill: return tr("Fill: draw a closed loop on the surface; the inside takes the colour");
    }
    return {};
}

void PaintTool::activate() {
    active_ = true;
    viewport_.update();
}

void PaintTool::deactivate() {
    active_ = false;
    drawing_ = false;
    stroke_.clear();
    if (dragged_ >= 0) viewport_.set_preview_paint({}, {});
    dragged_ = -1;
    viewport_.update();
}

const PaintLayer* PaintTool::edited_curve() const {
    if (mode_ != Mode::Curve || state_.edit_object.empty()) return nullptr;
    const SceneObject* o = editor_.doc().find_object(state_.edit_object);
    if (!o) return nullptr;
    for (const PaintLayer& l : o->paint)
        if (l.id == state_.edit_layer && l.kind == PaintKind::Curve && !l.curve.empty() &&
            same_orientation(l.view, editor_.doc().camera()))  // its control points map by a shift
            return &l;
    return nullptr;
}

int PaintTool::control_point_at(QPointF px) const {
    const PaintLayer* l = edited_curve();
    if (!l) return -1;
    const Camera& now = editor_.doc().camera();
    int best = -1;
    double best_d = kGrabPx;
    for (int i = 0; i < l->curve.control_point_count(); ++i) {
        const QPointF q = viewport_.to_pixel(now.to_view(l->view.to_world(l->curve.control_point(i))));
        const double d = std::hypot(q.x() - px.x(), q.y() - px.y());
        if (d < best_d) best_d = d, best = i;
    }
    return best;
}

void PaintTool::mouse_press(QMouseEvent* event) {
    const Vec2 uv = viewport_.to_view_plane(event->position());
    if (mode_ == Mode::Curve) {
        const int i = control_point_at(event->position());
        if (event->button() == Qt::RightButton && i >= 0) {
            editor_.run_step({{"op", "paint_layer"},
                              {"object", state_.edit_object},
                              {"layer", state_.edit_layer},
                              {"remove_point", i}});
            viewport_.update();
            return;
        }
        if (event->button() == Qt::LeftButton && i >= 0) {
            dragged_ = i;
            drag_to_ = uv;
            return;
        }
        if (event->button() == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier)) {
            // A click on the edited curve adds a control point there (the shape stays).
            if (const PaintLayer* l = edited_curve()) {
                const Camera& now = editor_.doc().camera();
                const Vec2 in_curve_view = l->view.to_view(now.to_world(uv));
                const ClosestPoint c = l->curve.closest_point(in_curve_view);
                if (c.distance < kGrabPx * viewport_.mm_per_pixel()) {
                    editor_.run_step({{"op", "paint_layer"},
                                      {"object", state_.edit_object},
                                      {"layer", state_.edit_layer},
                                      {"insert_at", c.u}});
                    viewport_.update();
                    return;
                }
            }
        }
    }
    if (event->button() != Qt::LeftButton) return;
    drawing_ = true;
    stroke_ = {uv};
}

void PaintTool::mouse_move(QMouseEvent* event) {
    const Vec2 uv = viewport_.to_view_plane(event->position());
    if (dragged_ >= 0) {
        drag_to_ = uv;
        preview_drag(uv);
        viewport_.update();
        return;
    }
    if (!drawing_) return;
    if (norm(uv - stroke_.back()) > 0.5 * viewport_.mm_per_pixel()) stroke_.push_back(uv);
    viewport_.update();
}

void PaintTool::preview_drag(Vec2 to) {
    const PaintLayer* l = edited_curve();
    const SceneObject* o = editor_.doc().find_object(state_.edit_object);
    if (!l || !o) return;
    std::vector<PaintLayer> layers = o->paint;
    const MeshPicker& picker = viewport_.picker_for(*o);
    for (PaintLayer& m : layers) {
        if (m.id != l->id) continue;
        m.curve.move_control_point(dragged_, l->view.to_view(editor_.doc().camera().to_world(to)));
        try {
            rebuild_path(m, *o->mesh, picker, o->transform, std::clamp(m.width_mm / 3, 0.25, 1.0));
        } catch (const Error&) {
            return;  // off the surface for now: keep the last preview
        }
    }
    viewport_.set_preview_paint(o->id, std::move(layers));
}

void PaintTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    if (dragged_ >= 0) {
        const int i = dragged_;
        dragged_ = -1;
        const PaintLayer* l = edited_curve();
        viewport_.set_preview_paint({}, {});
        if (l) {
            const Vec2 to = l->view.to_view(editor_.doc().camera().to_world(viewport_.to_view_plane(event->position())));
            editor_.run_step({{"op", "paint_layer"},
                              {"object", state_.edit_object},
                              {"layer", state_.edit_layer},
                              {"move_point", i},
                              {"to", to_json(to)}});
        }
        viewport_.update();
        return;
    }
    if (!drawing_) return;
    drawing_ = false;
    stroke_.push_back(viewport_.to_view_plane(event->position()));
    finish_stroke();
    stroke_.clear();
    viewport_.update();
}

void PaintTool::finish_stroke() {
    double length = 0;
    for (std::size_t i = 1; i < stroke_.size(); ++i) length += norm(stroke_[i] - stroke_[i - 1]);
    if (stroke_.size() < 2 || length < 3 * viewport_.mm_per_pixel()) return;
    // Thin the mouse samples to about a pixel apart (and 0.5 mm at most).
    nlohmann::json points = nlohmann::json::array();
    const double spacing = std::min(0.5, viewport_.mm_per_pixel());
    Vec2 last = stroke_.front();
    points.push_back(to_json(last));
    for (std::size_t i = 1; i + 1 < stroke_.size(); ++i)
        if (norm(stroke_[i] - last) >= spacing) {
            last = stroke_[i];
            points.push_back(to_json(last));
        }
    points.push_back(to_json(stroke_.back()));
    const std::string color = to_string(state_.color());
    // The object under the stroke's start (a fill's loop may start beside it: the core then
    // takes the object the loop lies on most).
    const std::string object = mode_ == Mode::Fill ? std::string() : viewport_.pick(viewport_.to_pixel(stroke_.front()));
    nlohmann::json step;
    switch (mode_) {
        case Mode::Curve:
            step = {{"op", "paint_curve"}, {"points", points}, {"color", color}, {"width", state_.width_mm()}};
            break;
        case Mode::Stroke:
            step = {{"op", "paint_stroke"}, {"points", points}, {"color", color}, {"width", state_.width_mm()}};
            break;
        case Mode::Fill: step = {{"op", "fill"}, {"region", points}, {"color", color}}; break;
    }
    if (!object.empty()) step["object"] = object;
    if (!editor_.run_step(step)) return;
    if (mode_ == Mode::Curve) {
        // The new curve is the one its control points are shown for.
        if (const SceneObject* o = editor_.doc().find_object(object); o && !o->paint.empty()) {
            state_.edit_object = o->id;
            state_.edit_layer = o->paint.back().id;
        }
        emit status(tr("Drag the curve's control points to reshape it; click on it to add one, right-click one to "
                       "delete it"));
    }
}

const PaintLayer* PaintTool::width_target() const {
    const SceneObject* o = state_.edit_object.empty() ? nullptr : editor_.doc().find_object(state_.edit_object);
    if (!o) return nullptr;
    for (const PaintLayer& l : o->paint)
        if (l.id == state_.edit_layer && l.kind == PaintKind::Curve) return &l;
    return nullptr;
}

void PaintTool::apply_width() {
    if (!active_ || showing_width_ || dragged_ >= 0) return;
    const PaintLayer* l = width_target();
    if (!l || l->width_mm == state_.width_mm()) return;
    editor_.run_gesture_step(
        {{"op", "paint_layer"}, {"object", state_.edit_object}, {"layer", l->id}, {"width", state_.width_mm()}},
        "paint width " + state_.edit_object + "/" + l->id);
    viewport_.update();
}

void PaintTool::show_edited_width() {
    const PaintLayer* l = width_target();
    if (!l || l->width_mm == state_.width_mm()) return;
    showing_width_ = true;
    state_.set_width_mm(l->width_mm);
    showing_width_ = false;
}

bool PaintTool::key_press(QKeyEvent* event) {
    if (mode_ != Mode::Fill && (event->key() == Qt::Key_Up || event->key() == Qt::Key_Down)) {
        const double w = state_.width_mm();
        state_.set_width_mm(event->key() == Qt::Key_Up ? w * 1.25 : w / 1.25);
        emit status(tr("Line width %1 mm").arg(state_.width_mm(), 0, 'f', 1));
        viewport_.update();
        return true;
    }
    if (event->key() == Qt::Key_Escape && (drawing_ || dragged_ >= 0)) {
        deactivate();
        return true;
    }
    return false;
}

void PaintTool::paint_overlay(QPainter& p) {
    p.setRenderHint(QPainter::Antialiasing);
    const double px_per_mm = 1.0 / viewport_.mm_per_pixel();
    if (stroke_.size() >= 2) {
        QPolygonF poly;
        for (Vec2 uv : stroke_) poly << viewport_.to_pixel(uv);
        QColor ink = qcolor(state_.color());
        if (mode_ == Mode::Fill) {
            ink.setAlpha(90);
            p.setPen(QPen(qcolor(state_.color()), 1.5));
            p.setBrush(ink);
            p.drawPolygon(poly);
        } else {
            ink.setAlpha(200);
            p.setPen(QPen(ink, std::max(1.0, state_.width_mm() * px_per_mm), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            p.drawPolyline(poly);
        }
    }
    if (const PaintLayer* l = edited_curve()) {
        const Camera& now = editor_.doc().camera();
        QPolygonF poly;
        for (int i = 0; i < l->curve.control_point_count(); ++i) {
            Vec2 cp = l->curve.control_point(i);
            QPointF q = viewport_.to_pixel(now.to_view(l->view.to_world(cp)));
            if (i == dragged_) q = viewport_.to_pixel(drag_to_);
            poly << q;
        }
        p.setPen(QPen(QColor(40, 40, 40, 140), 1, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawPolyline(poly);
        p.setPen(QPen(QColor(30, 30, 30), 1.5));
        p.setBrush(QColor(255, 255, 255));
        for (QPointF q : poly) p.drawEllipse(q, 4.5, 4.5);
    }
    // The brush size under the cursor would need mouse tracking; the status bar says the width.
}

}  // namespace easytoy
