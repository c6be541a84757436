// src/app/tools/region_tool.h — the lasso: a closed stroke drawn over an object selects the faces
// whose projection it encloses (the visible side; with Shift held at release, through to the
// back). The region stays highlighted after the stroke, in every tool, until Esc or Clear region.
#pragma once
#include <QPointF>

#include <vector>

#include "app/tools/tool.h"
#include "core/util/geometry.h"

namespace easytoy {

class RegionSelection;

class RegionTool : public Tool {
    Q_OBJECT
public:
    RegionTool(Editor& editor, Viewport& viewport, RegionSelection& region, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

private:
    RegionSelection& region_;
    std::vector<QPointF> stroke_px_;
    bool drawing_ = false;
};

}  // namespace easytoy
