#include "app/tools/paint_pick_tools.h"

#include <nlohmann/json.hpp>

#include "app/editor.h"
#include "app/paint_state.h"
#include "app/viewport.h"
#include "core/doc/pick_color.h"
#include "core/util/errors.h"

namespace easytoy {

QString EyedropperTool::hint() const {
    return tr("Eyedropper: click the model or the reference drawing to paint with its colour (Shift: the drawing "
              "even over the model)");
}

void EyedropperTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const Vec2 uv = viewport_.to_view_plane(event->position());
    const bool background_only = event->modifiers() & Qt::ShiftModifier;
    try {
        const bool on_model = !background_only && !viewport_.pick(event->position()).empty();
        const Color c = on_model ? pick_surface_color(editor_.doc(), uv) : pick_background_color(editor_.doc(), uv);
        state_.set_color(c);
        emit status(tr("Picked %1 from the %2").arg(QString::fromStdString(to_string(c)), on_model ? tr("model") : tr("drawing")));
    } catch (const Error& e) {
        editor_.report_error(QString::fromStdString(e.what()));
    }
}

QString EraserTool::hint() const { return tr("Eraser: click a paint curve, stroke or fill to remove it (undo brings it back)"); }

void EraserTool::mouse_press(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const auto hit = paint_layer_at(editor_.doc(), viewport_.to_view_plane(event->position()));
    if (!hit) {
        editor_.report_error(tr("There is no paint here to erase"));
        return;
    }
    editor_.run_step({{"op", "paint_layer"}, {"object", hit->object}, {"layer", hit->layer}, {"remove", true}});
}

}  // namespace easytoy
