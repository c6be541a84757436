// src/app/tools/seam_tool.h — the Seam tool (pattern toolbar): draw a sewing line on the surface
// from any view (Shift when letting go closes it into a loop); a stroke starting or ending near the
// end of an existing seam snaps onto it so loops close. Right-click a seam to remove it. Every
// object's seams are drawn over the view while the tool is active.
#pragma once
#include <QPointF>

#include <vector>

#include "app/tools/tool.h"
#include "core/util/geometry.h"

namespace easytoy {

class SeamTool : public Tool {
    Q_OBJECT
public:
    SeamTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

private:
    bool drawing_ = false;
    std::vector<Vec2> stroke_;
};

}  // namespace easytoy
