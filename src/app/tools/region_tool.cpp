#include "app/tools/region_tool.h"

#include <QPainter>

#include "app/editor.h"
#include "app/region_selection.h"
#include "app/viewport.h"

namespace easytoy {

RegionTool::RegionTool(Editor& editor, Viewport& viewport, RegionSelection& region, QObject* parent)
    : Tool(editor, viewport, parent), region_(region) {}

QString RegionTool::hint() const {
    return tr("Lasso region: draw a closed loop over an object to select the faces inside (hold Shift when you let "
              "go to select through to the back); Simplify, Smooth and Refine then act on it; Esc clears it");
}

void RegionTool::deactivate() {
    drawing_ = false;
    stroke_px_.clear();
    viewport_.update();
}

void RegionTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    drawing_ = true;
    stroke_px_ = {event->position()};
    viewport_.update();
}

void RegionTool::mouse_move(QMouseEvent* event) {
    if (!drawing_) return;
    if ((event->position() - stroke_px_.back()).manhattanLength() < 2) return;
    stroke_px_.push_back(event->position());
    viewport_.update();
}

void RegionTool::mouse_release(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !drawing_) return;
    drawing_ = false;
    std::vector<QPointF> px = std::move(stroke_px_);
    stroke_px_.clear();
    viewport_.update();
    if (px.size() < 3) {
        emit status(tr("Draw a loop around the faces to select"));
        return;
    }
    // The object: the one under the loop's start, else under its middle, else the selected one.
    std::string id = viewport_.pick(px.front());
    if (id.empty()) {
        QPointF c;
        for (QPointF q : px) c += q;
        id = viewport_.pick(c / double(px.size()));
    }
    if (id.empty()) id = editor_.selected();
    if (id.empty()) {
        editor_.report_error(tr("Draw the loop over an object"));
        return;
    }
    std::vector<Vec2> uv;
    uv.reserve(px.size());
    for (QPointF q : px) uv.push_back(viewport_.to_view_plane(q));
    const bool through = event->modifiers() & Qt::ShiftModifier;
    const QString error = region_.set(id, std::move(uv), editor_.doc().camera(), through);
    if (!error.isEmpty()) {
        editor_.report_error(error);
        return;
    }
    editor_.select(id);
    emit status(tr("%1 faces of %2 selected%3: Simplify (Shift+S), Smooth (Shift+M) or Refine (Shift+D) act on them")
                    .arg(region_.face_count())
                    .arg(QString::fromStdString(id))
                    .arg(through ? tr(" through to the back") : QString()));
}

bool RegionTool::key_press(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape) return false;
    if (drawing_) {
        deactivate();
        return true;
    }
    if (!region_.active()) return false;
    region_.clear();
    emit status(tr("Region cleared: the tools act on the whole selected object"));
    return true;
}

void RegionTool::paint_overlay(QPainter& p) {
    if (stroke_px_.size() < 2) return;
    p.save();
    p.setPen(QPen(QColor(20, 60, 160), 2));
    QPolygonF poly;
    for (QPointF q : stroke_px_) poly << q;
    p.drawPolyline(poly);
    p.setPen(QPen(QColor(20, 60, 160), 1, Qt::DotLine));
    p.drawLine(stroke_px_.back(), stroke_px_.front());  // where the loop will close
    p.restore();
}

}  // namespace easytoy
