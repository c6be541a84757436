#include "app/seam_overlay.h"

#include <QPainter>
#include <QPainterPath>

#include "app/viewport.h"

namespace easytoy {

// A seam anchor in widget pixels, and whether it faces the viewer.
std::vector<ScreenPoint> seam_on_screen(const Viewport& viewport, const Camera& cam, const SceneObject& o, const Seam& s) {
    std::vector<ScreenPoint> out;
    out.reserve(s.path.size());
    const Affine& m = o.transform;
    for (const SurfaceAnchor& a : s.path) {
        const Vec3 w = m.apply(a.point);
        // Normals by the cofactor (inverse transpose up to scale) of the linear part.
        const auto& k = m.m;
        const Vec3 n{(k[4] * k[8] - k[5] * k[7]) * a.normal.x + (k[5] * k[6] - k[3] * k[8]) * a.normal.y +
                         (k[3] * k[7] - k[4] * k[6]) * a.normal.z,
                     (k[2] * k[7] - k[1] * k[8]) * a.normal.x + (k[0] * k[8] - k[2] * k[6]) * a.normal.y +
                         (k[1] * k[6] - k[0] * k[7]) * a.normal.z,
                     (k[1] * k[5] - k[2] * k[4]) * a.normal.x + (k[2] * k[3] - k[0] * k[5]) * a.normal.y +
                         (k[0] * k[4] - k[1] * k[3]) * a.normal.z};
        const double facing = dot(n, cam.w_axis()) * (m.determinant() < 0 ? -1 : 1);
        out.push_back({viewport.to_pixel(cam.to_view(w)), facing >= -1e-6});
    }
    return out;
}

namespace {

// One seam: the side facing the viewer solid, the far side dotted, its label near the middle.
void draw_seam(QPainter& p, const Viewport& viewport, const Camera& cam, const SceneObject& o, const Seam& s,
               const QColor& ink) {
    const auto pts = seam_on_screen(viewport, cam, o, s);
    const std::size_t n = pts.size();
    QColor faint = ink;
    faint.setAlpha(90);
    for (std::size_t i = 0; i + 1 < n + (s.closed ? 1 : 0); ++i) {
        const ScreenPoint& a = pts[i];
        const ScreenPoint& b = pts[(i + 1) % n];
        const bool front = a.front && b.front;
        p.setPen(QPen(front ? ink : faint, front ? 2.2 : 1.2, front ? Qt::SolidLine : Qt::DotLine, Qt::RoundCap));
        p.drawLine(a.px, b.px);
    }
    // The label at the first front-facing anchor near the middle.
    for (std::size_t k = 0; k < n; ++k) {
        const ScreenPoint& q = pts[(n / 2 + k) % n];
        if (!q.front) continue;
        // Text as a path: the OpenGL paint engine's glyph cache garbles small text on
        // some drivers (Mesa's llvmpipe), a filled path draws the same everywhere.
        QFont font = p.font();
        font.setPixelSize(11);
        font.setBold(true);
        QPainterPath text;
        text.addText(0, 0, font, QString::fromStdString(s.id));
        const QRectF tb = text.boundingRect();
        const QRectF r(q.px + QPointF(6, -18), QSizeF(tb.width() + 8, 15));
        p.setPen(Qt::NoPen);
        p.setBrush(ink);
        p.drawRoundedRect(r, 4, 4);
        p.setBrush(QColor(255, 255, 255));
        p.drawPath(text.translated(r.left() + 4 - tb.left(), r.center().y() - tb.center().y()));
        break;
    }
}

}  // namespace

void draw_seams(QPainter& p, const Viewport& viewport, const Document& doc) {
    const Camera& cam = doc.camera();
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    const QColor ink(20, 90, 200);
    for (const SceneObject& o : doc.objects()) {
        if (!o.visible) continue;
        for (const Seam& s : o.seams) draw_seam(p, viewport, cam, o, s, ink);
    }
    p.restore();
}

void draw_proposed_seams(QPainter& p, const Viewport& viewport, const Document& doc, const std::string& object,
                         const std::vector<Seam>& seams) {
    const SceneObject* o = doc.find_object(object);
    if (!o || !o->visible) return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    for (const Seam& s : seams) draw_seam(p, viewport, doc.camera(), *o, s, QColor(214, 30, 160));
    p.restore();
}

}  // namespace easytoy
