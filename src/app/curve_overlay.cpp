#include "app/curve_overlay.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

#include "app/viewport.h"

namespace easytoy {

bool editable_here(const SceneCurve& curve, const Camera& now) {
    // Panning moves the target and zooming changes the scale: both keep the plane's axes, and the
    // mapping through the world below absorbs them.
    return norm(curve.view.u_axis() - now.u_axis()) < 1e-9 && norm(curve.view.v_axis() - now.v_axis()) < 1e-9;
}

QPointF curve_to_pixel(const Viewport& viewport, const Camera& now, const SceneCurve& curve, Vec2 uv) {
    return viewport.to_pixel(now.to_view(curve.view.to_world(uv)));
}

Vec2 pixel_to_curve(const Viewport& viewport, const Camera& now, const SceneCurve& curve, QPointF px) {
    return curve.view.to_view(now.to_world(viewport.to_view_plane(px)));
}

void draw_curve(QPainter& p, const Viewport& viewport, const Camera& now, const SceneCurve& curve,
                const BSplineCurve& shape, const CurveLook& look) {
    if (shape.empty()) return;
    const bool here = editable_here(curve, now);
    // A quarter pixel is below what the eye sees and keeps long curves to a few hundred points.
    const double tol = std::max(1e-3, 0.25 * viewport.mm_per_pixel());
    const std::vector<Vec2> line = shape.polyline(tol);
    QPainterPath path;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const QPointF q = curve_to_pixel(viewport, now, curve, line[i]);
        if (i == 0) path.moveTo(q);
        else path.lineTo(q);
    }
    if (shape.is_closed()) path.closeSubpath();
    p.setBrush(Qt::NoBrush);
    if (!here) {
        p.setPen(QPen(QColor(90, 98, 112, 170), 1.5, Qt::DashLine));
        p.drawPath(path);
        return;
    }
    // A light halo under the line keeps it readable over dark fabric and over the background.
    p.setPen(QPen(QColor(255, 255, 255, 150), look.width_px + 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(path);
    p.setPen(QPen(look.color, look.width_px, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(path);
    if (!look.control_points) return;

    const int n = shape.control_point_count();
    std::vector<QPointF> pts;
    pts.reserve(std::size_t(n));
    for (int i = 0; i < n; ++i) pts.push_back(curve_to_pixel(viewport, now, curve, shape.control_point(i)));
    // The control polygon: control points of a B-spline lie off the curve, the polygon shows
    // which part of the curve each one pulls.
    QPolygonF polygon(QList<QPointF>(pts.begin(), pts.end()));
    if (shape.is_closed() && !pts.empty()) polygon << pts.front();
    QColor faint = look.color;
    faint.setAlpha(110);
    p.setPen(QPen(faint, 1, Qt::DashLine));
    p.drawPolyline(polygon);
    for (int i = 0; i < n; ++i) {
        const double half = i == look.hot_point ? 5.5 : 3.5;
        const QRectF box(pts[std::size_t(i)] - QPointF(half, half), QSizeF(2 * half, 2 * half));
        p.setPen(QPen(look.color, 1.3));
        p.setBrush(look.filled_points || i == look.hot_point ? QBrush(look.color) : QBrush(Qt::white));
        p.drawRect(box);
    }
    p.setBrush(Qt::NoBrush);
}

bool is_inflated(const Document& doc, const std::string& curve_id) {
    return std::any_of(doc.objects().begin(), doc.objects().end(), [&](const SceneObject& o) {
        auto in = [&](const std::vector<std::string>& ids) {
            return std::find(ids.begin(), ids.end(), curve_id) != ids.end();
        };
        return o.source_curve == curve_id || in(o.hole_curves) || in(o.drawn_from);
    });
}

bool is_baked(const Document& doc, const std::string& curve_id) {
    return std::any_of(doc.objects().begin(), doc.objects().end(), [&](const SceneObject& o) {
        return std::find(o.drawn_from.begin(), o.drawn_from.end(), curve_id) != o.drawn_from.end();
    });
}

void draw_free_curves(QPainter& p, const Viewport& viewport, const Document& doc) {
    CurveLook look;
    look.width_px = 1.5;
    for (const SceneCurve& c : doc.curves())
        if (!is_inflated(doc, c.id)) draw_curve(p, viewport, doc.camera(), c, c.curve, look);
}

}  // namespace easytoy
