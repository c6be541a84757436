#include "app/tools/boolean_tool.h"

#include <QPainter>

#include <nlohmann/json.hpp>

#include "app/editor.h"
#include "app/viewport.h"
#include "core/doc/step_args.h"

namespace easytoy {

BooleanTool::BooleanTool(Mode mode, Editor& editor, Viewport& viewport, QObject* parent)
    : Tool(editor, viewport, parent), mode_(mode) {}

QString BooleanTool::hint() const {
    switch (mode_) {
        case Mode::Merge:
            return tr("Merge: draw a stroke from one part to the other, near where they meet (the result keeps the "
                      "first part's name)");
        case Mode::Cut:
            return tr("Cut: draw a stroke across the part's outline; the smaller side is removed (Shift: keep both "
                      "sides, Ctrl: keep the left side, Ctrl+Shift: the right side)");
        case Mode::Symmetrize:
            return clicks_.empty()     ? tr("Symmetrize: click the first point of the mirror line")
                   : clicks_.size() == 1 ? tr("Symmetrize: click the second point of the mirror line")
                                         : tr("Symmetrize: click on the side to keep");
    }
    return {};
}

void BooleanTool::deactivate() {
    drawing_ = false;
    stroke_.clear();
    clicks_.clear();
    viewport_.update();
}

void BooleanTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const Vec2 uv = viewport_.to_view_plane(event->position());
    if (mode_ == Mode::Symmetrize) {
        if (clicks_.size() < 2) {
            clicks_.push_back(uv);
            emit status(hint());
        } else {
            const Vec2 a = clicks_[0], b = clicks_[1];
            clicks_.clear();
            editor_.run_step({{"op", "symmetrize"}, {"line", {to_json(a), to_json(b)}}, {"keep", to_json(uv)}});
            emit status(hint());
        }
        viewport_.update();
        return;
    }
    drawing_ = true;
    stroke_ = {uv};
}

void BooleanTool::mouse_move(QMouseEvent* event) {
    if (!drawing_) return;
    const Vec2 uv = viewport_.to_view_plane(event->position());
    if (norm(uv - stroke_.back()) > 0.5 * viewport_.mm_per_pixel()) stroke_.push_back(uv);
    viewport_.update();
}

void BooleanTool::mouse_release(QMouseEvent* event) {
    if (!drawing_ || event->button() != Qt::LeftButton) return;
    drawing_ = false;
    stroke_.push_back(viewport_.to_view_plane(event->position()));
    finish_stroke(event->modifiers());
    stroke_.clear();
    viewport_.update();
}

void BooleanTool::finish_stroke(Qt::KeyboardModifiers modifiers) {
    if (stroke_.size() < 2 || norm(stroke_.back() - stroke_.front()) < 2 * viewport_.mm_per_pixel()) return;
    nlohmann::json points = nlohmann::json::array();
    // A mouse stroke has a point every pixel or so: thin it to about every 2 mm for the step.
    Vec2 last = stroke_.front();
    points.push_back(to_json(last));
    for (std::size_t i = 1; i + 1 < stroke_.size(); ++i)
        if (norm(stroke_[i] - last) >= 2.0) {
            last = stroke_[i];
            points.push_back(to_json(last));
        }
    points.push_back(to_json(stroke_.back()));
    if (mode_ == Mode::Merge) {
        // Say what became of what (a merge said nothing: the status bar kept the old hint).
        std::vector<std::pair<std::string, const void*>> before;  // id, mesh: the kept part's mesh is new
        for (const SceneObject& o : editor_.doc().objects()) before.push_back({o.id, o.mesh.get()});
        if (!editor_.run_step({{"op", "merge"}, {"stroke", points}})) return;
        QStringList gone;
        std::string kept;
        for (const auto& [id, mesh] : before) {
            const SceneObject* o = editor_.doc().find_object(id);
            if (!o) gone << QString("“%1”").arg(QString::fromStdString(id));
            else if (o->mesh.get() != mesh) kept = id;
        }
        emit status(tr("Merged %1 into “%2”: %n part(s) in the design now. Ctrl+Z undoes it", nullptr,
                       static_cast<int>(editor_.doc().objects().size()))
                        .arg(gone.join(", "), QString::fromStdString(kept)));
        return;
    }
    std::string keep = "larger";  // the default: the smaller side is removed
    const bool shift = modifiers & Qt::ShiftModifier, ctrl = modifiers & Qt::ControlModifier;
    if (shift && ctrl) keep = "right";
    else if (ctrl) keep = "left";
    else if (shift) keep = "both";
    editor_.run_step({{"op", "cut"}, {"stroke", points}, {"keep", keep}});
}

bool BooleanTool::key_press(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape || (!drawing_ && clicks_.empty())) return false;
    deactivate();
    emit status(hint());
    return true;
}

void BooleanTool::paint_overlay(QPainter& p) {
    p.setRenderHint(QPainter::Antialiasing);
    const QColor ink(200, 60, 40);
    if (!stroke_.empty()) {
        QPolygonF poly;
        for (Vec2 uv : stroke_) poly << viewport_.to_pixel(uv);
        p.setPen(QPen(ink, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawPolyline(poly);
    }
    if (!clicks_.empty()) {
        p.setPen(QPen(ink, 2));
        for (Vec2 uv : clicks_) p.drawEllipse(viewport_.to_pixel(uv), 4, 4);
        if (clicks_.size() == 2) {
            // The plane's trace, drawn across the view.
            const Vec2 a = clicks_[0], d = clicks_[1] - clicks_[0];
            const double len = norm(d);
            if (len > 0) {
                const double far = 1e4;
                p.setPen(QPen(ink, 1.5, Qt::DashLine));
                p.drawLine(viewport_.to_pixel(a - (far / len) * d), viewport_.to_pixel(a + (far / len) * d));
            }
        }
    }
}

}  // namespace easytoy
