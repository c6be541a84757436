#include "app/region_selection.h"

#include <QImage>
#include <QPainter>

#include <algorithm>

#include "app/editor.h"
#include "app/viewport.h"
#include "core/util/errors.h"
#include "core/view/view_orientation.h"

namespace easytoy {

RegionSelection::RegionSelection(Editor& editor, QObject* parent) : QObject(parent), editor_(editor) {
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (!active()) return;
        if (e.kind == ChangeKind::Reset || (e.kind == ChangeKind::ObjectRemoved && e.id == object_)) clear();
        else if (e.kind == ChangeKind::ObjectChanged || e.kind == ChangeKind::ObjectAdded) refresh();
    });
}

QString RegionSelection::set(const std::string& object, std::vector<Vec2> stroke, const Camera& view, bool through) {
    const SceneObject* o = editor_.doc().find_object(object);
    if (!o || !o->mesh) return tr("There is no object under the lasso");
    try {
        region_ = select_region(*o->mesh, o->transform, view, stroke, {.through = through});
    } catch (const Error& e) {
        return QString::fromStdString(e.what());
    }
    object_ = object;
    stroke_ = std::move(stroke);
    view_ = view;
    through_ = through;
    mesh_ = o->mesh;
    transform_ = o->transform;
    emit changed();
    return {};
}

std::optional<std::vector<Vec2>> RegionSelection::stroke_in(const Camera& now) const {
    if (!same_orientation(now, view_)) return std::nullopt;
    std::vector<Vec2> out;
    out.reserve(stroke_.size());
    for (Vec2 uv : stroke_) out.push_back(now.to_view(view_.to_world(uv)));
    return out;
}

void RegionSelection::clear() {
    if (!active()) return;
    object_.clear();
    stroke_.clear();
    region_ = {};
    mesh_.reset();
    emit changed();
}

void RegionSelection::refresh() {
    const SceneObject* o = editor_.doc().find_object(object_);
    if (!o || !o->mesh) return clear();
    // Recoloured: the same faces. Moved: the lasso stays on the screen, so the faces under it now
    // are the region (as the step will find them).
    if (o->mesh == mesh_ && o->transform == transform_) return;
    try {
        region_ = select_region(*o->mesh, o->transform, view_, stroke_, {.through = through_});
        mesh_ = o->mesh;
        transform_ = o->transform;
        emit changed();
    } catch (const Error&) {
        clear();
    }
}

void RegionSelection::paint(QPainter& p, const Viewport& viewport) const {
    const SceneObject* o = active() ? editor_.doc().find_object(object_) : nullptr;
    if (!o || !o->mesh) return;
    const Camera& now = editor_.doc().camera();
    auto px = [&](Vec3 world) { return viewport.to_pixel(now.to_view(world)); };
    // The faces are filled opaque, one by one and without antialiasing, into a mask the size of
    // the view, which is then laid over it once, translucent: no seams between neighbouring
    // triangles and no darker overlaps. (One QPainterPath of all the faces, filled once, cost
    // the OpenGL paint engine a triangulation with every crossing of its edges, in each frame:
    // 2 s for the 26k faces of the teddy lassoed through, 15 s for 103k, a minute for 413k;
    // the monkey test found it. The mask takes tens of milliseconds.)
    const qreal dpr = p.device() ? p.device()->devicePixelRatioF() : 1.0;
    QImage mask(QSize(viewport.width(), viewport.height()) * dpr, QImage::Format_ARGB32_Premultiplied);
    mask.setDevicePixelRatio(dpr);
    mask.fill(Qt::transparent);
    {
        QPainter fill(&mask);
        fill.setPen(Qt::NoPen);
        fill.setBrush(QColor(40, 110, 235));  // blue: it must show on any fabric colour
        const QRectF view(0, 0, viewport.width(), viewport.height());
        const Mesh& m = *o->mesh;
        for (std::uint32_t f : region_.faces) {
            if (f >= m.surface().num_faces()) continue;
            const auto c = m.corners(FaceId(f));
            QPointF tri[3];
            for (int k = 0; k < 3; ++k) tri[k] = px(o->transform.apply(m.position(c[std::size_t(k)])));
            const double x0 = std::min({tri[0].x(), tri[1].x(), tri[2].x()}), x1 = std::max({tri[0].x(), tri[1].x(), tri[2].x()});
            const double y0 = std::min({tri[0].y(), tri[1].y(), tri[2].y()}), y1 = std::max({tri[0].y(), tri[1].y(), tri[2].y()});
            if (x1 < view.left() - 1 || x0 > view.right() + 1 || y1 < view.top() - 1 || y0 > view.bottom() + 1) continue;
            fill.drawPolygon(tri, 3);
        }
    }
    p.save();
    p.setOpacity(120.0 / 255);
    p.drawImage(QPointF(0, 0), mask);
    p.setOpacity(1);
    // The lasso as drawn, in its own view's plane.
    QPolygonF lasso;
    for (Vec2 uv : stroke_) lasso << px(view_.to_world(uv));
    QPen pen(QColor(20, 60, 160), 1.5, Qt::DashLine);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(lasso);
    p.restore();
}

}  // namespace easytoy
