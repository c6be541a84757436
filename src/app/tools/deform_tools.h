// src/app/tools/deform_tools.h — the three deformation tools of the paper's Figure 6. Each
// previews its drag live with the core's selection objects (the same code the command runs) and
// ends in one recipe step (deform_disk, deform_articulate, deform_box), so undo works and a
// session replays. A result whose surface crosses itself is reported in the status bar by the
// command's warning.
#pragma once
#include <QLineF>
#include <QPointF>
#include <QRectF>

#include <memory>
#include <optional>
#include <string>

#include "app/tools/tool.h"
#include "core/mesh/mesh.h"
#include "core/ops/deform_articulate.h"
#include "core/ops/deform_box.h"
#include "core/ops/deform_disk.h"

namespace easytoy {

struct ChangeEvent;

//! The mesh a drag previews: one copy of the object's mesh a drag (not one a mouse move), whose
//! selection the tool moves in place at each move; the viewport then uploads only those vertices
//! (Viewport::update_preview_mesh). The selections write their vertices from the originals, so
//! one copy serves the whole drag; reset() at its end, or a copy made for an older selection
//! would keep what it moved.
class PreviewCopy {
public:
    //! The copy of `source` (made on the first call after reset() or for another source).
    Mesh& of(const MeshPtr& source) {
        if (!copy_ || source_ != source) {
            copy_ = std::make_shared<Mesh>(*source);
            source_ = source;
        }
        return *copy_;
    }
    MeshPtr mesh() const { return copy_; }
    void reset() {
        copy_.reset();
        source_.reset();
    }

private:
    std::shared_ptr<Mesh> copy_;
    MeshPtr source_;
};

//! Local disk (D): click an object to choose O (its normal is drawn as an arrow, the geodesic disk
//! as a colour ramp), Up/Down change r by kRadiusStep (Shift: kFineRadiusStep), drag from O to
//! extrude (towards where the arrow points on screen) or intrude; release commits. The radius
//! label stands beside O on the side away from the arrow.
class DiskDeformTool : public Tool {
    Q_OBJECT
public:
    DiskDeformTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void deactivate() override;
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

    //! Up/Down multiply or divide the radius by this (Shift: the fine step).
    static constexpr double kRadiusStep = 1.05, kFineRadiusStep = 1.01;

    double radius() const { return radius_; }
    const DiskSelection* selection() const { return disk_.get(); }
    //! What the overlay draws for O, in widget pixels: the arrow from O to its tip (zero length
    //! when no disk), and the radius label's box.
    QLineF arrow_px() const;
    QRectF radius_label_px() const;

private:
    bool choose(Vec2 uv);
    void rebuild();
    void on_change(const ChangeEvent& e);
    void cancel_drag();
    QString radius_text() const;

    std::string object_;
    Vec2 center_uv_{};
    VertexId center_;
    double radius_ = 0;
    std::unique_ptr<DiskSelection> disk_;
    bool dragging_ = false, moved_ = false;
    QPointF press_px_;
    double magnitude_ = 0;
    PreviewCopy preview_;
};

//! Articulate (J): click the joint, click the bone's end, then drag the bone's end: the part
//! beyond the joint turns about it on the screen plane, blended across a band (Up/Down change
//! its width); release commits. Escape or a right click starts over.
class ArticulateTool : public Tool {
    Q_OBJECT
public:
    ArticulateTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void deactivate() override { reset(); }
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

private:
    void reset();
    bool rebuild();

    enum class Stage { Joint, BoneEnd, Ready } stage_ = Stage::Joint;
    std::string object_;
    Vec2 joint_{}, bone_end_{}, to_{};
    double band_ = 0;  //!< 0: the default, 0.4 × the bone
    std::unique_ptr<ArticulateSelection> part_;
    bool dragging_ = false;
    PreviewCopy preview_;
};

//! Bounding box (G): click on an object and click again to give the axis; the box with its
//! control points appears. Drag a control point (release commits, and the box fits the new shape
//! again), click a side to add a control point there, right-click one to delete it.
class BoxDeformTool : public Tool {
    Q_OBJECT
public:
    BoxDeformTool(Editor& editor, Viewport& viewport, QObject* parent = nullptr);
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
    void deactivate() override { reset(); }
    void mouse_press(QMouseEvent* event) override;
    void mouse_move(QMouseEvent* event) override;
    void mouse_release(QMouseEvent* event) override;
    bool key_press(QKeyEvent* event) override;
    void paint_overlay(QPainter& painter) override;

private:
    void reset();
    bool rebuild();
    int control_point_at(QPointF px) const;

    std::string object_;
    int clicks_ = 0;
    Vec2 axis_from_{}, axis_to_{};
    int nu_ = 0, nv_ = 0;
    std::optional<BoxLattice> lattice_;
    std::unique_ptr<BoxSelection> box_;
    int dragged_ = -1;
    Vec2 drag_from_{};
    PreviewCopy preview_;
};

}  // namespace easytoy
