#include "app/tools/sketch_tool.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/curve_overlay.h"
#include "app/editor.h"
#include "app/viewport.h"
#include "core/curve/stroke_loops.h"
#include "core/doc/commands/curve_commands.h"
#include "core/doc/part_names.h"
#include "core/doc/step_args.h"
#include "core/util/polygon.h"

namespace easytoy {

namespace {

constexpr double kPointRadiusPx = 7;  // a control point is hit within this distance
constexpr double kCurveRadiusPx = 6;  // the curve itself within this one
constexpr double kClickSlackPx = 4;   // a press that moves less than this is a click
constexpr double kThicknessMin = 0.05, kThicknessMax = 10;

double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

double enclosed_area(const BSplineCurve& c) {
    return c.is_closed() ? std::abs(signed_area(c.polyline(std::max(1e-3, 1e-3 * c.bounds().size())))) : 0.0;
}

}  // namespace

SketchTool::SketchTool(Editor& editor, Viewport& viewport, QObject* parent) : Tool(editor, viewport, parent) {
    // Up/Down presses come in bursts: preview each one at once, commit the burst as one step.
    thick_timer_.setSingleShot(true);
    thick_timer_.setInterval(400);
    connect(&thick_timer_, &QTimer::timeout, this, &SketchTool::commit_thickness);
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (e.kind == ChangeKind::Reset) {
            cancel();
            selection_.clear();
            return;
        }
        if (e.kind == ChangeKind::CurveRemoved) {
            std::erase(selection_, e.id);
            if (e.id == pressed_.curve) cancel();
            hover_ = {};
        }
        // Something else (undo) changed the curve under a drag: the drag's start is stale.
        if (e.kind == ChangeKind::CurveChanged && gesture_ == Gesture::DragPoint && e.id == pressed_.curve) cancel();
        if ((e.kind == ChangeKind::ObjectRemoved || e.kind == ChangeKind::ObjectChanged) && e.id == thick_id_) {
            thick_timer_.stop();
            thick_id_.clear();
            viewport_.clear_preview();
        }
    });
}

QString SketchTool::hint() const {
    return tr("Sketch: drag draws a curve (end at its start to close it); click a curve adds a control point, "
              "right-click deletes one, drag moves one; Enter inflates (Shift+click holes first); Up/Down: thickness");
}

void SketchTool::activate() {
    viewport_.setMouseTracking(true);  // the control point or curve under the cursor is highlighted
    // Coming from Select/Move with an inflated object selected: its curve is ready to edit.
    if (const SceneObject* o = editor_.selected_object(); o && !o->source_curve.empty()) {
        std::vector<std::string> ids = o->hole_curves;
        ids.push_back(o->source_curve);
        selection_ = std::move(ids);
    }
    viewport_.update();
}

void SketchTool::deactivate() {
    cancel();
    commit_thickness();
    viewport_.setMouseTracking(false);
    hover_ = {};
    viewport_.update();
}

void SketchTool::cancel() {
    gesture_ = Gesture::None;
    moved_ = false;
    stroke_px_.clear();
    pressed_ = {};
    dragged_ = {};
    if (!live_meshes_.empty()) {
        live_meshes_.clear();
        viewport_.set_preview_meshes({});
    }
    viewport_.update();
}

void SketchTool::regenerate_live() {
    const Document& doc = editor_.doc();
    if (!is_inflated(doc, pressed_.curve)) return;
    // Skip moves while the last inflation is still "paying off": at most half the time is spent
    // inflating, so the curve itself keeps following the mouse on a slow machine.
    if (live_clock_.isValid() && live_clock_.elapsed() < 2 * live_cost_ms_) return;
    live_clock_.start();
    SceneCurve replaced = doc.curve(pressed_.curve);
    replaced.curve = dragged_;
    for (const SceneObject& o : doc.objects()) {
        if (o.source_curve != replaced.id &&
            std::find(o.hole_curves.begin(), o.hole_curves.end(), replaced.id) == o.hole_curves.end())
            continue;
        try {
            // A draft (InflateOptions::draft): half the time, so the shape keeps up with the
            // mouse; the move command on release inflates it in full.
            live_meshes_[o.id] = std::make_shared<const Mesh>(
                inflate_curves(doc, o.source_curve, o.hole_curves, o.thickness, o.edge_mm, &replaced, true));
        } catch (const std::exception&) {
            // Mid-drag the curve may cross itself: keep showing the last shape that inflated.
        }
    }
    live_cost_ms_ = live_clock_.elapsed();
    viewport_.set_preview_meshes(live_meshes_);
}

SketchTool::Hit SketchTool::hit_test(QPointF px) const {
    const Document& doc = editor_.doc();
    const Camera& now = doc.camera();
    const double mm_px = viewport_.mm_per_pixel();
    Hit best;
    double best_point = kPointRadiusPx, best_curve = kCurveRadiusPx;
    for (const SceneCurve& c : doc.curves()) {
        if (!editable_here(c, now) || is_baked(doc, c.id)) continue;
        // The active curve wins ties: its points are the ones drawn filled.
        const double bias = !selection_.empty() && selection_.back() == c.id ? 0.5 : 0.0;
        for (int i = 0; i < c.curve.control_point_count(); ++i) {
            const double d = distance(px, curve_to_pixel(viewport_, now, c, c.curve.control_point(i))) - bias;
            if (d <= best_point) {
                best_point = d;
                best = {c.id, i, 0, {}};
            }
        }
    }
    if (best.point >= 0) return best;
    for (const SceneCurve& c : doc.curves()) {
        if (!editable_here(c, now) || is_baked(doc, c.id)) continue;
        const ClosestPoint cp = c.curve.closest_point(pixel_to_curve(viewport_, now, c, px));
        if (cp.distance / mm_px <= best_curve) {
            best_curve = cp.distance / mm_px;
            best = {c.id, -1, cp.u, curve_to_pixel(viewport_, now, c, cp.point)};
        }
    }
    return best;
}

std::string SketchTool::closed_curve_around(QPointF px) const {
    const Document& doc = editor_.doc();
    std::string best;
    double best_area = std::numeric_limits<double>::infinity();
    for (const SceneCurve& c : doc.curves()) {
        if (!c.curve.is_closed() || !editable_here(c, doc.camera()) || is_baked(doc, c.id)) continue;
        const std::vector<Vec2> polygon = c.curve.polyline(std::max(1e-3, viewport_.mm_per_pixel()));
        if (!polygon_contains(polygon, pixel_to_curve(viewport_, doc.camera(), c, px))) continue;
        // The innermost curve: a click inside a hole picks the hole, not the outline around it.
        const double area = std::abs(signed_area(polygon));
        if (area < best_area) {
            best_area = area;
            best = c.id;
        }
    }
    return best;
}

const SceneObject* SketchTool::thickness_target() const {
    const SceneObject* o = editor_.selected_object();
    return o && !o->source_curve.empty() ? o : nullptr;
}

void SketchTool::select_curves(std::vector<std::string> ids) { set_selection(std::move(ids)); }

void SketchTool::set_selection(std::vector<std::string> ids) {
    selection_ = std::move(ids);
    // The object made from the active curve becomes the selected object, so Up/Down, Delete and
    // the colour swatches act on it.
    std::string object;
    if (!selection_.empty())
        for (const SceneObject& o : editor_.doc().objects())
            if (o.source_curve == selection_.back()) object = o.id;
    if (object != editor_.selected()) commit_thickness();
    editor_.select(object);
    viewport_.update();
}

void SketchTool::mouse_press(QMouseEvent* event) {
    const QPointF px = event->position();
    if (gesture_ != Gesture::None) return;  // a second button during a gesture
    commit_thickness();
    press_px_ = px;
    moved_ = false;
    const Hit hit = hit_test(px);
    if (event->button() == Qt::RightButton) {
        if (hit.point >= 0) {
            hover_ = {};
            editor_.run_step({{"op", "curve_edit"}, {"curve", hit.curve}, {"remove", hit.point}});
        } else if (const SceneObject* o = thickness_target()) {
            gesture_ = Gesture::Thickness;
            thick_press_r_ = o->thickness;
        }
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (event->modifiers() & Qt::ShiftModifier) {
        // Shift+click adds a curve to the selection, or takes it out again.
        const std::string id = hit.curve.empty() ? closed_curve_around(px) : hit.curve;
        if (id.empty()) return;
        std::vector<std::string> ids = selection_;
        if (std::erase(ids, id) == 0) ids.push_back(id);
        set_selection(std::move(ids));
        return;
    }
    if (hit.point >= 0) {
        gesture_ = Gesture::DragPoint;
        pressed_ = hit;
        dragged_ = editor_.doc().curve(hit.curve).curve;
        if (selection_.empty() || selection_.back() != hit.curve) set_selection({hit.curve});
        return;
    }
    gesture_ = hit.curve.empty() ? Gesture::Stroke : Gesture::OnCurve;
    pressed_ = hit;
    stroke_px_ = {px};
}

void SketchTool::mouse_move(QMouseEvent* event) {
    const QPointF px = event->position();
    if (gesture_ == Gesture::None) {
        if (event->buttons() != Qt::NoButton) return;
        const Hit h = hit_test(px);
        if (h.curve != hover_.curve || h.point != hover_.point || h.at != hover_.at) {
            hover_ = h;
            viewport_.setCursor(h.point >= 0 ? Qt::SizeAllCursor : h.curve.empty() ? Qt::CrossCursor : Qt::PointingHandCursor);
            viewport_.update();
        }
        return;
    }
    if (!moved_ && distance(px, press_px_) >= kClickSlackPx) moved_ = true;
    switch (gesture_) {
        case Gesture::OnCurve:
            // Pressing on a curve and dragging on draws a new stroke from there.
            if (moved_) gesture_ = Gesture::Stroke;
            [[fallthrough]];
        case Gesture::Stroke:
            if (distance(px, stroke_px_.back()) >= 1) stroke_px_.push_back(px);
            viewport_.update();
            break;
        case Gesture::DragPoint: {
            if (!moved_) break;
            const SceneCurve& c = editor_.doc().curve(pressed_.curve);
            dragged_ = c.curve;
            dragged_.move_control_point(pressed_.point, pixel_to_curve(viewport_, editor_.doc().camera(), c, px));
            regenerate_live();
            viewport_.update();
            break;
        }
        case Gesture::Thickness:
            // Up makes it fatter: doubling every 120 px, so both thin ears and fat bodies are a
            // short drag away.
            preview_thickness(thick_press_r_ * std::pow(2.0, (press_px_.y() - px.y()) / 120.0));
            break;
        case Gesture::None:
            break;
    }
}

void SketchTool::mouse_release(QMouseEvent* event) {
    const QPointF px = event->position();
    const Gesture g = gesture_;
    if (g == Gesture::Thickness && event->button() == Qt::RightButton) {
        gesture_ = Gesture::None;
        commit_thickness();
        return;
    }
    if (event->button() != Qt::LeftButton || g == Gesture::None || g == Gesture::Thickness) return;
    const Hit pressed = pressed_;
    const bool moved = moved_;
    const BSplineCurve edited = dragged_;
    if (g == Gesture::Stroke) stroke_px_.push_back(px);
    const std::vector<QPointF> stroke = stroke_px_;
    cancel();
    hover_ = {};
    if (g == Gesture::DragPoint) {
        if (!moved) return;
        const Vec2 to = edited.control_point(pressed.point);
        editor_.run_step({{"op", "curve_edit"}, {"curve", pressed.curve}, {"move", pressed.point}, {"to", to_json(to)}});
    } else if (g == Gesture::OnCurve) {
        set_selection({pressed.curve});
        editor_.run_step({{"op", "curve_edit"}, {"curve", pressed.curve}, {"insert_at", pressed.u}});
    } else if (!moved) {
        // A click off every curve: inside a closed curve selects it (the start of a double click
        // keeps a Shift-built selection that contains it); elsewhere it selects the object under
        // the cursor, if any (so E can bring back its curve), and no curve.
        const std::string id = closed_curve_around(px);
        if (id.empty()) {
            set_selection({});
            editor_.select(viewport_.pick(px));
        } else if (std::find(selection_.begin(), selection_.end(), id) == selection_.end()) set_selection({id});
    } else {
        stroke_px_ = stroke;
        finish_stroke();
        stroke_px_.clear();
    }
}

bool SketchTool::stroke_closes() const {
    if (stroke_px_.size() < 3) return false;
    double total = 0;
    for (std::size_t i = 1; i < stroke_px_.size(); ++i) total += distance(stroke_px_[i - 1], stroke_px_[i]);
    // A short scribble is not a loop, however near its ends are.
    if (total <= 4 * kCloseRadiusPx) return false;
    // Closed when the last quarter of the stroke comes back near the start: a hand overshoots
    // more often than it stops exactly there, and the fit cuts an overshoot off.
    double from_end = 0;
    for (std::size_t i = stroke_px_.size() - 1; i > 0 && from_end <= 0.25 * total; --i) {
        if (distance(stroke_px_[i], stroke_px_.front()) <= kCloseRadiusPx) return true;
        from_end += distance(stroke_px_[i - 1], stroke_px_[i]);
    }
    return false;
}

void SketchTool::finish_stroke() {
    const bool closed = stroke_closes();
    nlohmann::json points = nlohmann::json::array();
    for (QPointF q : stroke_px_) points.push_back(to_json(viewport_.to_view_plane(q)));
    const std::string id = editor_.doc().unique_id("curve");
    if (!editor_.run_step({{"op", "sketch"}, {"id", id}, {"points", points}, {"closed", closed}})) return;
    set_selection({id});
    const SceneCurve& c = editor_.doc().curve(id);
    emit status(closed ? tr("Closed curve “%1” (%2 control points): Enter inflates it; Shift+click curves inside it "
                            "first to make holes")
                             .arg(QString::fromStdString(id))
                             .arg(c.curve.control_point_count())
                       : tr("Open curve “%1” (%2 control points): only closed curves inflate — end a stroke near its "
                            "start to close it")
                             .arg(QString::fromStdString(id))
                             .arg(c.curve.control_point_count()));
}

void SketchTool::mouse_double_click(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) {
        mouse_press(event);
        return;
    }
    // On a curve or a control point the first click already did its edit; a second one there
    // would repeat it, so it is ignored.
    if (!hit_test(event->position()).curve.empty()) return;
    const std::string id = closed_curve_around(event->position());
    if (id.empty()) {
        mouse_press(event);
        return;
    }
    if (std::find(selection_.begin(), selection_.end(), id) == selection_.end()) set_selection({id});
    inflate_selection();
}

bool SketchTool::key_press(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Escape:
            if (gesture_ != Gesture::None) {
                if (gesture_ == Gesture::Thickness) {
                    thick_id_.clear();
                    viewport_.clear_preview();
                }
                cancel();
                return true;
            }
            if (selection_.empty()) return false;
            set_selection({});
            return true;
        case Qt::Key_Return:
        case Qt::Key_Enter:
            if (gesture_ != Gesture::None) return true;
            // Enter after Up/Down confirms the thickness; otherwise it inflates.
            if (!thick_id_.empty()) commit_thickness();
            else inflate_selection();
            return true;
        case Qt::Key_Up:
        case Qt::Key_Down: {
            const double step = event->modifiers() & Qt::ShiftModifier ? 0.02 : 0.1;
            nudge_thickness(event->key() == Qt::Key_Up ? step : -step);
            return true;
        }
        default:
            return false;
    }
}

bool SketchTool::inflate_selection() {
    const Document& doc = editor_.doc();
    std::erase_if(selection_, [&](const std::string& id) { return !doc.find_curve(id); });
    if (selection_.empty()) {
        editor_.report_error(tr("Draw a closed curve first (or click inside one), then press Enter to inflate it"));
        return false;
    }
    for (const std::string& id : selection_)
        if (is_inflated(doc, id)) {
            // The hint after inflating says "Enter confirms": a second Enter does that, it is not
            // an error (it said 'Curve curve is already inflated').
            const SceneObject* part = nullptr;
            for (const SceneObject& o : doc.objects())
                if (o.source_curve == id) part = &o;
            emit status(tr("“%1” is done. Next: sketch another part (S) or add one (Alt+1), then Merge (M) the parts "
                           "that touch; its curve stays editable (E)")
                            .arg(QString::fromStdString(part ? part->id : id)));
            return false;
        }
    // The largest curve is the outline, the others are its holes (the core checks they lie inside).
    std::vector<std::string> ids = selection_;
    std::stable_sort(ids.begin(), ids.end(), [&](const std::string& a, const std::string& b) {
        return enclosed_area(doc.curve(a).curve) > enclosed_area(doc.curve(b).curve);
    });
    const std::string id = sketched_part_name(doc);  // Body, Head, Part 3…
    nlohmann::json step = {{"op", "inflate"}, {"id", id}, {"thickness", 1.0}};
    if (ids.size() == 1) step["curve"] = ids.front();
    else step["curves"] = ids;
    if (!editor_.run_step(step)) return false;
    std::rotate(ids.begin(), ids.begin() + 1, ids.end());  // the outline is the active curve
    set_selection(std::move(ids));
    emit status(tr("Inflated %1: Up/Down (Shift: finer) or a right drag set its thickness r; Enter confirms")
                    .arg(QString::fromStdString(id)));
    return true;
}

bool SketchTool::nudge_thickness(double delta) {
    const SceneObject* o = thickness_target();
    if (!o) {
        editor_.report_error(tr("Select an inflated part first: press Enter on a closed curve, or click inside one"));
        return false;
    }
    const double r = o->id == thick_id_ ? thick_r_ : o->thickness;
    preview_thickness(std::round((r + delta) * 100) / 100);
    thick_timer_.start();
    return true;
}

void SketchTool::preview_thickness(double r) {
    const SceneObject* o = thickness_target();
    if (!o) return;
    if (thick_id_ != o->id) commit_thickness();
    thick_id_ = o->id;
    thick_r_ = std::clamp(r, kThicknessMin, kThicknessMax);
    // set_thickness scales the mesh's local z by r / r_old; the same scale in the transform shows
    // it now, without touching the mesh.
    viewport_.set_preview_transform(o->id, o->transform.compose(Affine::scaling({1, 1, thick_r_ / o->thickness})));
}

void SketchTool::commit_thickness() {
    thick_timer_.stop();
    if (thick_id_.empty()) return;
    const std::string id = thick_id_;
    const double r = thick_r_;
    thick_id_.clear();
    viewport_.clear_preview();
    const SceneObject* o = editor_.doc().find_object(id);
    if (!o || std::abs(o->thickness - r) < 1e-9) return;
    if (editor_.run_step({{"op", "set_thickness"}, {"object", id}, {"thickness", r}}))
        emit status(tr("Thickness of %1: r = %2").arg(QString::fromStdString(id)).arg(r, 0, 'f', 2));
}

}  // namespace easytoy
