// src/app/paint_state.h — the painting toolbar's current colour and line width, shared by the
// paint tools, the palette, the eyedropper and the layers panel.
#pragma once
#include <QObject>

#include <algorithm>
#include <string>

#include "core/util/geometry.h"

namespace easytoy {

class PaintState : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    Color color() const { return color_; }
    double width_mm() const { return width_mm_; }
    void set_color(Color c) {
        color_ = c;
        emit changed();
    }
    //! Clamped to 0.5 .. 50 mm.
    void set_width_mm(double w) {
        width_mm_ = std::clamp(w, 0.5, 50.0);
        emit changed();
    }
    //! The paint curve the curve tool edits (object and layer ids; empty: none).
    std::string edit_object, edit_layer;

signals:
    void changed();

private:
    Color color_{0x2b, 0x2b, 0x2b};
    double width_mm_ = 3;
};

}  // namespace easytoy
