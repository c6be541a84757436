// src/app/tools/select_tool.h — click selects the object under the cursor (empty space clears);
// dragging a selected object moves it in the view plane. The move is previewed while dragging and
// becomes one "transform" step on release, so it is a single undo entry.
#pragma once
#include <QPointF>

#include <string>

#include "app/tools/tool.h"
#include "core/util/geometry.h"

namespace easytoy {

class SelectTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString hint() const override;
    void deactivate() override { cancel(); }
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;

private:
    void cancel();
    std::string dragged_;
    QPointF press_px_;
    Vec2 press_uv_{};
    bool moved_ = false;
};

}  // namespace easytoy
