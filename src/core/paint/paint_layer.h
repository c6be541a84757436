// src/core/paint/paint_layer.h — the vector paint of an object (paper: "3D Painting").
//
// An object's paint is its base colour plus a stack of layers, drawn bottom (index 0) to top.
// A layer keeps the source the user drew (a B-spline or the stroke's points, on the view plane of
// the camera it was drawn with) and its `path`: the surface polyline it projects to, as anchors in
// the object's local coordinates. The path is what colours the surface; it re-anchors after any
// geometry change (paint/anchor.h), so paint survives every modelling operation. The per-triangle
// texture atlas is derived from the layers (paint/atlas.h) and never stored as the truth.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/curve/bspline.h"
#include "core/mesh/surface_anchor.h"
#include "core/paint/kit_use.h"
#include "core/util/geometry.h"
#include "core/view/camera.h"

namespace easytoy {

enum class PaintKind {
    Curve,   //!< editable cubic B-spline of a width, projected onto the surface
    Stroke,  //!< freehand polyline of a width
    Fill     //!< closed region: everything inside the closed path
};

struct PaintLayer {
    std::string id;  //!< unique within the object ("paint_1", …)
    PaintKind kind = PaintKind::Stroke;
    Color color{0, 0, 0};
    double width_mm = 3;  //!< line width (Curve, Stroke); unused by Fill
    bool visible = true;
    //! What it becomes in the sewing kit (paint/kit_use.h): printed, an appliqué (fills only) or
    //! an embroidery line (curves and strokes only); set by the paint_layer op.
    KitUse kit = KitUse::Print;

    //! Curve: the editable spline on the view plane of `view` (mm). Empty for the other kinds.
    BSplineCurve curve;
    //! Stroke and Fill: the points as drawn, on the view plane of `view` (mm).
    std::vector<Vec2> points;
    //! The camera the layer was drawn with; its view plane holds `curve` / `points`.
    Camera view;

    //! The surface polyline (Curve, Stroke: open; Fill: closed, not repeating its first anchor,
    //! oriented so that the inside is on the left when seen from outside the surface).
    std::vector<SurfaceAnchor> path;
};

}  // namespace easytoy
