// src/app/tools/navigate_tool.h — left drag orbits (or pans) the camera. The same moves are on
// Alt+drag and the middle button in every tool, for laptops and for the impatient.
#pragma once
#include <QPointF>

#include "app/tools/tool.h"

namespace easytoy {

class NavigateTool : public Tool {
    Q_OBJECT
public:
    enum class Mode { Orbit, Pan };
    NavigateTool(Mode mode, Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return mode_ == Mode::Orbit ? Qt::SizeAllCursor : Qt::OpenHandCursor; }
    void deactivate() override { dragging_ = false; }
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;

private:
    Mode mode_;
    bool dragging_ = false;
    QPointF last_;
};

}  // namespace easytoy
