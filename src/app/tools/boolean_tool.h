// src/app/tools/boolean_tool.h — the Merge, Cut and Symmetrize tools of the modeling toolbar. Each
// gathers a stroke or clicks on the view plane and ends in the merge / cut / symmetrize recipe
// step, so the Document decides, a refusal shows beside the cursor and undo works.
#pragma once
#include <QPointF>

#include <vector>

#include "app/tools/tool.h"
#include "core/util/geometry.h"

namespace easytoy {

class BooleanTool : public Tool {
    Q_OBJECT
public:
    enum class Mode { Merge, Cut, Symmetrize };
    BooleanTool(Mode mode, Editor& editor, Viewport& viewport, QObject* parent = nullptr);

    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

private:
    void finish_stroke(Qt::KeyboardModifiers modifiers);
    Mode mode_;
    bool drawing_ = false;
    std::vector<Vec2> stroke_;  //!< view-plane mm
    std::vector<Vec2> clicks_;  //!< symmetrize: the line's two points
};

}  // namespace easytoy
