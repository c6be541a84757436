// src/app/tools/paint_tool.h — the painting toolbar's drawing tools: paint curve (an editable
// B-spline of a width, whose control points can then be dragged, added with a click on the curve
// and deleted with a right-click, the paint following live), freehand stroke, and fill (a closed
// loop on the surface). Each ends in the paint_curve / paint_stroke / fill / paint_layer step.
// Up/Down change the width. While the curve tool is active, a width change (Up/Down, the width
// box) also re-bakes the edited curve at once: one paint_layer width step, and a burst of them on
// one curve is one undo step (Editor::run_gesture_step).
#pragma once
#include <QPointF>

#include <optional>
#include <vector>

#include "app/tools/tool.h"
#include "core/paint/paint_layer.h"
#include "core/util/geometry.h"

namespace easytoy {

class PaintState;

class PaintTool : public Tool {
    Q_OBJECT
public:
    enum class Mode { Curve, Stroke, Fill };
    PaintTool(Mode mode, PaintState& state, Editor& editor, Viewport& viewport, QObject* parent = nullptr);

    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void activate() override;
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

private:
    //! The paint curve being edited, when it exists and was drawn in the current view.
    const PaintLayer* edited_curve() const;
    //! Index of the control point of the edited curve within a few pixels of `px`, or -1.
    int control_point_at(QPointF px) const;
    void finish_stroke();
    void preview_drag(Vec2 to);
    //! Gives the edited curve the current width (the curve tool, while active).
    void apply_width();
    //! The width box shows the edited curve's width again (after an undo or redo of it).
    void show_edited_width();
    //! The edited curve, whatever the view (nullptr if none).
    const PaintLayer* width_target() const;

    Mode mode_;
    PaintState& state_;
    bool active_ = false;
    bool showing_width_ = false;  //!< show_edited_width() is setting the box: not an edit
    bool drawing_ = false;
    std::vector<Vec2> stroke_;  //!< view-plane mm
    int dragged_ = -1;          //!< control point being dragged
    Vec2 drag_to_{};
};

}  // namespace easytoy
