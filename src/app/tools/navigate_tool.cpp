#include "app/tools/navigate_tool.h"

#include "app/viewport.h"

namespace easytoy {

NavigateTool::NavigateTool(Mode mode, Editor& editor, Viewport& viewport, QObject* parent)
    : Tool(editor, viewport, parent), mode_(mode) {}

QString NavigateTool::hint() const {
    return mode_ == Mode::Orbit ? tr("Orbit: drag to turn the view around the model; wheel zooms")
                                : tr("Pan: drag to slide the view; wheel zooms");
}

void NavigateTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    dragging_ = true;
    last_ = event->position();
}

void NavigateTool::mouse_move(QMouseEvent* event) {
    if (!dragging_) return;
    const QPointF d = event->position() - last_;
    last_ = event->position();
    if (mode_ == Mode::Orbit) viewport_.orbit(d);
    else viewport_.pan(d);
}

void NavigateTool::mouse_release(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) dragging_ = false;
}

}  // namespace easytoy
