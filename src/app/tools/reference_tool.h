// src/app/tools/reference_tool.h — moves and scales the reference image: drag moves it on the view
// plane, the wheel scales it. Each gesture ends in one "background" step (one undo entry); wheel
// clicks in quick succession are gathered into one step.
#pragma once
#include <QPointF>
#include <QTimer>

#include "app/tools/tool.h"
#include "core/util/geometry.h"

namespace easytoy {

class ReferenceTool : public Tool {
    Q_OBJECT
public:
    ReferenceTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::SizeAllCursor; }
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool wheel(QWheelEvent* event) override;
    void commit_pending() override;

private:
    void commit();
    bool dragging_ = false;
    Vec2 press_uv_{};
    double scale_ = 1;
    QTimer wheel_timer_;
};

}  // namespace easytoy
