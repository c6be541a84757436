// src/app/tools/paint_pick_tools.h — the eyedropper (click the model or the reference drawing to
// take its colour; Shift: always the drawing) and the eraser (click a paint layer to remove it).
#pragma once
#include "app/tools/tool.h"

namespace easytoy {

class PaintState;

class EyedropperTool : public Tool {
    Q_OBJECT
public:
    EyedropperTool(PaintState& state, Editor& editor, Viewport& viewport, QObject* parent = nullptr)
        : Tool(editor, viewport, parent), state_(state) {}
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::PointingHandCursor; }
    void mouse_press(QMouseEvent* event) override;

private:
    PaintState& state_;
};

class EraserTool : public Tool {
    Q_OBJECT
public:
    EraserTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr) : Tool(editor, viewport, parent) {}
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::PointingHandCursor; }
    void mouse_press(QMouseEvent* event) override;
};

}  // namespace easytoy
