// src/app/tools/select_tool.h — click selects the object under the cursor (empty space clears);
// dragging a selected object moves it in the view plane. The selected object shows two handles on
// its screen bounding box: the round one above turns it in the screen plane (Shift: 15° steps),
// the square one at the corner scales it (uniformly, about its centre). Every gesture is
// previewed while dragging and becomes one "transform" step on release: a single undo entry.
#pragma once
#include <QPointF>

#include <optional>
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
    void paint_overlay(QPainter& painter) override;

    enum class Handle { None, Rotate, Scale };
    //! The selected object's screen bounding box (widget px) and its handles' centres.
    struct Handles {
        QRectF box;
        QPointF rotate, scale, centre;
    };
    //! Nothing when no object is selected.
    std::optional<Handles> handles() const;

private:
    void cancel();
    Handle handle_ = Handle::None;
    double angle_deg_ = 0, factor_ = 1;
    std::string dragged_;
    QPointF press_px_;
    Vec2 press_uv_{};
    bool moved_ = false;
};

}  // namespace easytoy
