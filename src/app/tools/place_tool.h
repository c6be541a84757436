// src/app/tools/place_tool.h — a one-shot tool for putting a new primitive where the user clicks
// (a primitive's action with Shift held arms it): on an object's surface the click's surface point
// becomes the centre, elsewhere the point on the view plane. Esc goes back without adding.
#pragma once
#include <functional>

#include "app/tools/tool.h"
#include "core/util/geometry.h"

namespace easytoy {

class PlaceTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    //! Arms the tool: `what` names the primitive in the hint; `place` gets the world centre.
    void arm(const QString& what, std::function<void(Vec3)> place, std::function<void()> done);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void mouse_press(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;

private:
    QString what_;
    std::function<void(Vec3)> place_;
    std::function<void()> done_;
};

}  // namespace easytoy
