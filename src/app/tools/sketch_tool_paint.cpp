// What the Sketch tool draws over the view: every curve with its control points, the stroke
// being drawn, the point where a click would insert a control point, and the thickness gauge.
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/curve_overlay.h"
#include "app/editor.h"
#include "app/tools/sketch_tool.h"
#include "app/viewport.h"

namespace easytoy {

namespace {
const QColor kInk(0x33, 0x41, 0x5c);          // the icons' stroke colour
const QColor kActive(41, 115, 242);           // the selection outline's blue
const QColor kStroke(0xe0, 0x7b, 0x20);       // the raw stroke: the icons' warm accent, darker
}  // namespace

void SketchTool::paint_overlay(QPainter& p) {
    const Document& doc = editor_.doc();
    const Camera& now = doc.camera();
    auto selected = [&](const std::string& id) { return std::find(selection_.begin(), selection_.end(), id) != selection_.end(); };
    // Unselected curves first, so the selection is drawn on top where curves cross.
    for (int pass = 0; pass < 2; ++pass) {
        for (const SceneCurve& c : doc.curves()) {
            if (selected(c.id) != (pass == 1) || is_baked(doc, c.id)) continue;  // inside a merged part now
            CurveLook look;
            look.control_points = true;
            look.color = pass == 1 ? kActive : kInk;
            look.filled_points = !selection_.empty() && selection_.back() == c.id;
            look.width_px = pass == 1 ? 2.5 : 2.0;
            const bool dragging = gesture_ == Gesture::DragPoint && pressed_.curve == c.id;
            if (dragging) look.hot_point = pressed_.point;
            else if (hover_.curve == c.id) look.hot_point = hover_.point;
            draw_curve(p, viewport_, now, c, dragging ? dragged_ : c.curve, look);
        }
    }
    // On a curve (not on a control point) a click inserts a point: show where.
    if (gesture_ == Gesture::None && !hover_.curve.empty() && hover_.point < 0) {
        p.setPen(QPen(kActive, 1.5));
        p.setBrush(Qt::white);
        p.drawEllipse(hover_.at, 6, 6);
        p.drawLine(hover_.at - QPointF(3.5, 0), hover_.at + QPointF(3.5, 0));
        p.drawLine(hover_.at - QPointF(0, 3.5), hover_.at + QPointF(0, 3.5));
    }
    paint_stroke(p);
    if (const SceneObject* o = thickness_target()) paint_gauge(p, *o, o->id == thick_id_ ? thick_r_ : o->thickness);
}

void SketchTool::paint_stroke(QPainter& p) const {
    if (gesture_ != Gesture::Stroke || stroke_px_.size() < 2) return;
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(kStroke, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(QPolygonF(QList<QPointF>(stroke_px_.begin(), stroke_px_.end())));
    // A ring around the start: releasing inside it closes the curve.
    const QPointF start = stroke_px_.front();
    const bool closing = stroke_closes();
    p.setPen(QPen(kStroke, closing ? 2 : 1, closing ? Qt::SolidLine : Qt::DotLine));
    if (closing) p.setBrush(QColor(kStroke.red(), kStroke.green(), kStroke.blue(), 60));
    p.drawEllipse(start, kCloseRadiusPx, kCloseRadiusPx);
    p.setBrush(Qt::NoBrush);
}

// The gauge goes in the corner of the view that covers least of the part (it sat in the lower
// left and hid a part drawn there): the part's box, its corners projected, against each corner.
QRectF SketchTool::gauge_box(const SceneObject& o) const {
    const QSizeF size(150, 118);
    constexpr double kMargin = 12;
    const auto [lo, hi] = o.mesh->bounds();
    const Camera& cam = editor_.doc().camera();
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (int k = 0; k < 8; ++k) {
        const Vec3 local{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
        const QPointF px = viewport_.to_pixel(cam.to_view(o.transform.apply(local)));
        x0 = std::min(x0, px.x()), y0 = std::min(y0, px.y()), x1 = std::max(x1, px.x()), y1 = std::max(y1, px.y());
    }
    const QRectF part(QPointF(x0, y0), QPointF(x1, y1));  // (QRectF::united drops empty rects)
    const double w = viewport_.width(), h = viewport_.height();
    const QRectF corners[] = {
        {QPointF(kMargin, h - kMargin - size.height()), size},                 // lower left first
        {QPointF(w - kMargin - size.width(), h - kMargin - size.height()), size},
        {QPointF(kMargin, kMargin), size},
        {QPointF(w - kMargin - size.width(), kMargin), size},
    };
    QRectF best = corners[0];
    double least = std::numeric_limits<double>::infinity();
    for (const QRectF& c : corners) {
        const QRectF over = c.intersected(part);
        const double covered = over.isValid() ? over.width() * over.height() : 0.0;
        if (covered < least) least = covered, best = c;
    }
    return best;
}

void SketchTool::paint_gauge(QPainter& p, const SceneObject& o, double r) const {
    // The cross-section of the part: an ellipse of radii (1, r), the paper's thickness widget.
    const QRectF box = gauge_box(o);
    p.setPen(QPen(QColor(0, 0, 0, 60), 1));
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(box, 6, 6);
    const QPointF c = box.center() + QPointF(0, 10);
    const double unit = std::min(46.0, 40.0 / std::max(r, 1e-3));  // keep tall ellipses in the box
    p.setPen(QPen(QColor(0x33, 0x41, 0x5c, 90), 1, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, unit, unit);  // r = 1, round
    p.drawLine(c - QPointF(unit + 6, 0), c + QPointF(unit + 6, 0));
    p.setPen(QPen(kInk, 1.5));
    p.setBrush(QColor(0xf2, 0xa6, 0x5a, 200));
    p.drawEllipse(c, unit, unit * r);
    p.setPen(kInk);
    QFont f = p.font();
    f.setBold(true);
    p.setFont(f);
    p.drawText(QRectF(box.left(), box.top() + 4, box.width(), 18), Qt::AlignHCenter,
               tr("thickness r = %1").arg(r, 0, 'f', 2));
    f.setBold(false);
    p.setFont(f);
}

}  // namespace easytoy
