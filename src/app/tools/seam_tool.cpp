#include "app/tools/seam_tool.h"

#include <QPainter>

#include <nlohmann/json.hpp>

#include <cmath>

#include "app/editor.h"
#include "app/viewport.h"
#include "app/seam_overlay.h"
#include "core/doc/step_args.h"

namespace easytoy {

namespace {

constexpr double kPickPx = 6;

double distance_to_segment(QPointF p, QPointF a, QPointF b) {
    const QPointF d = b - a;
    const double len2 = d.x() * d.x() + d.y() * d.y();
    double t = len2 > 0 ? ((p - a).x() * d.x() + (p - a).y() * d.y()) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const QPointF q = a + t * d;
    return std::hypot(p.x() - q.x(), p.y() - q.y());
}

}  // namespace

SeamTool::SeamTool(Editor& editor, Viewport& viewport, QObject* parent) : Tool(editor, viewport, parent) {}

QString SeamTool::hint() const {
    return tr("Seam: draw a sewing line on the surface, from any view (hold Shift when you let go to close it into a "
              "loop); start or end on a seam's end to join it. Right-click a seam to remove it");
}

void SeamTool::deactivate() {
    drawing_ = false;
    stroke_.clear();
    viewport_.update();
}

void SeamTool::mouse_press(QMouseEvent* event) {
    if (event->button() == Qt::RightButton) {
        // The seam nearest the click on screen, within a few pixels.
        const Camera& cam = editor_.doc().camera();
        double best = kPickPx;
        std::string object, seam;
        for (const SceneObject& o : editor_.doc().objects()) {
            if (!o.visible) continue;
            for (const Seam& s : o.seams) {
                const auto pts = seam_on_screen(viewport_, cam, o, s);
                for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
                    if (!pts[i].front) continue;
                    const double d = distance_to_segment(event->position(), pts[i].px, pts[i + 1].px);
                    if (d < best) best = d, object = o.id, seam = s.id;
                }
            }
        }
        if (seam.empty()) {
            editor_.report_error(tr("Right-click on a seam to remove it"));
            return;
        }
        editor_.run_step({{"op", "seam_edit"}, {"object", object}, {"seam", seam}, {"remove", true}});
        viewport_.update();
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    drawing_ = true;
    stroke_ = {viewport_.to_view_plane(event->position())};
}

void SeamTool::mouse_move(QMouseEvent* event) {
    if (!drawing_) return;
    const Vec2 uv = viewport_.to_view_plane(event->position());
    if (norm(uv - stroke_.back()) > viewport_.mm_per_pixel()) stroke_.push_back(uv);
    viewport_.update();
}

void SeamTool::mouse_release(QMouseEvent* event) {
    if (!drawing_ || event->button() != Qt::LeftButton) return;
    drawing_ = false;
    stroke_.push_back(viewport_.to_view_plane(event->position()));
    const bool closed = event->modifiers() & Qt::ShiftModifier;
    double length = 0;
    for (std::size_t i = 1; i < stroke_.size(); ++i) length += norm(stroke_[i] - stroke_[i - 1]);
    if (stroke_.size() >= 2 && length > 4 * viewport_.mm_per_pixel()) {
        nlohmann::json points = nlohmann::json::array();
        Vec2 last = stroke_.front();
        points.push_back(to_json(last));
        for (std::size_t i = 1; i + 1 < stroke_.size(); ++i)
            if (norm(stroke_[i] - last) >= 1.0) {
                last = stroke_[i];
                points.push_back(to_json(last));
            }
        points.push_back(to_json(stroke_.back()));
        nlohmann::json step = {{"op", "seam"}, {"points", points}};
        if (closed) step["closed"] = true;
        const std::string object = viewport_.pick(viewport_.to_pixel(stroke_[stroke_.size() / 2]));
        if (!object.empty()) step["object"] = object;
        if (editor_.run_step(step)) emit status(tr("Seam added: Patterns (Ctrl+P view) shows the pieces it makes"));
    }
    stroke_.clear();
    viewport_.update();
}

bool SeamTool::key_press(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape || !drawing_) return false;
    deactivate();
    return true;
}

void SeamTool::paint_overlay(QPainter& p) {
    if (stroke_.size() < 2) return;
    p.setRenderHint(QPainter::Antialiasing);
    QPolygonF poly;
    for (Vec2 uv : stroke_) poly << viewport_.to_pixel(uv);
    p.setPen(QPen(QColor(20, 90, 200), 2, Qt::DashLine, Qt::RoundCap));
    p.drawPolyline(poly);
}

}  // namespace easytoy
