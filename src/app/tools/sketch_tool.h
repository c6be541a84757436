// src/app/tools/sketch_tool.h — the Sketch tool (the paper's "Creating 3D Shapes from Planar
// Sketching Curves"): draw a curve on the screen plane, edit its control points, inflate a
// closed one into a round part and set its thickness r.
//
// Left drag draws a stroke (shown raw while drawing); on release it becomes a `sketch` step,
// closed when its last quarter comes back within kCloseRadiusPx of where it began. Left click on a curve inserts a
// control point there (`curve_edit insert_at`), right click on a control point removes it
// (`curve_edit remove`, the reported deviation goes to the status bar), dragging a control point
// previews the edited curve — and re-inflates a part made from it, throttled to what the machine
// keeps up with — and lands as ONE `curve_edit move` on release (one undo step; that command
// regenerates the part for good). A click inside a closed curve
// selects it, Shift+click adds curves to the selection. Enter (or a double click inside it)
// inflates the selection: the largest curve is the outline, the others are holes. Up/Down or a
// right drag change the thickness of the selected inflated object: previewed at once as a
// scale along its local z (exactly what `set_thickness` does to the mesh), and committed as one
// `set_thickness` after a short pause, on release of the drag, or on Enter.
#pragma once
#include <QElapsedTimer>
#include <QPointF>
#include <QTimer>

#include <map>
#include <string>
#include <vector>

#include <QRectF>

#include "app/tools/tool.h"
#include "core/curve/bspline.h"
#include "core/mesh/mesh.h"
#include "core/util/geometry.h"

namespace easytoy {

struct SceneCurve;
struct SceneObject;

class SketchTool : public Tool {
    Q_OBJECT
public:
    //! A stroke whose last quarter comes this close to its start (pixels) is closed.
    static constexpr double kCloseRadiusPx = 12;

    SketchTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void activate() override;
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    void mouse_double_click(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;
    bool shows_curves() const override { return true; }
    void commit_pending() override { commit_thickness(); }

    //! Where the thickness gauge of part `o` is drawn (view pixels): the corner of the view that
    //! covers least of the part.
    QRectF gauge_box(const SceneObject& o) const;
    //! The selected curves, the active one (drawn with filled control points) last.
    const std::vector<std::string>& selection() const { return selection_; }
    //! Makes these curves the selection (E: the outline and holes of an object, for editing).
    void select_curves(std::vector<std::string> ids);
    //! Inflates the selection (Enter); false after reporting why not.
    bool inflate_selection();
    //! Changes the previewed thickness of the selected inflated object by `delta` (Up/Down).
    bool nudge_thickness(double delta);
    //! Runs the pending `set_thickness`, if any (also on the pause timer).
    void commit_thickness();

private:
    enum class Gesture { None, Stroke, OnCurve, DragPoint, Thickness };
    struct Hit {
        std::string curve;
        int point = -1;   //!< control point index, or -1 when on the curve itself
        double u = 0;     //!< curve parameter (on the curve)
        QPointF at;       //!< the closest point of the curve, in pixels (on the curve)
    };

    Hit hit_test(QPointF px) const;
    //! The smallest editable closed curve around a pixel, empty if none.
    std::string closed_curve_around(QPointF px) const;
    const SceneObject* thickness_target() const;
    void set_selection(std::vector<std::string> ids);
    //! True when the stroke being drawn comes back to its start (see kCloseRadiusPx).
    bool stroke_closes() const;
    void finish_stroke();
    void preview_thickness(double r);
    //! Re-inflates the parts made from the dragged curve, as often as the machine keeps up.
    void regenerate_live();
    void cancel();

    // sketch_tool_paint.cpp
    void paint_stroke(QPainter& p) const;
    void paint_gauge(QPainter& p, const SceneObject& o, double r) const;

    std::vector<std::string> selection_;
    Gesture gesture_ = Gesture::None;
    QPointF press_px_;
    bool moved_ = false;
    std::vector<QPointF> stroke_px_;
    Hit pressed_;            //!< what the press hit (OnCurve, DragPoint)
    BSplineCurve dragged_;   //!< the curve being edited by a control point drag
    Hit hover_;
    // Live regeneration during a drag: the preview meshes and what the last one cost.
    std::map<std::string, MeshPtr> live_meshes_;
    QElapsedTimer live_clock_;
    qint64 live_cost_ms_ = 0;
    // Thickness: the object, its committed r and the previewed one.
    std::string thick_id_;
    double thick_from_ = 1, thick_r_ = 1, thick_press_r_ = 1;
    QTimer thick_timer_;
};

}  // namespace easytoy
