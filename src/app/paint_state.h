// src/app/paint_state.h — the painting toolbar's current colour and line width, shared by the
// paint tools, the palette, the eyedropper and the layers panel.
#pragma once
#include <QObject>

#include <algorithm>
#include <cmath>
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
    //! Clamped to 0.5 .. 50 mm and rounded to a tenth, as the width box shows it (so one Up is
    //! one change). width_changed() follows when the width is not what it was.
    void set_width_mm(double w) {
        const double before = width_mm_;
        width_mm_ = std::round(std::clamp(w, 0.5, 50.0) * 10) / 10;
        emit changed();
        if (width_mm_ != before) emit width_changed(width_mm_);
    }
    //! The paint curve the curve tool edits (object and layer ids; empty: none): the one just
    //! drawn, or the one double-clicked in the layers panel. A width change applies to it.
    std::string edit_object, edit_layer;

signals:
    void changed();
    //! The width was set to a new value (the width box, Up/Down).
    void width_changed(double width_mm);

private:
    Color color_{0x2b, 0x2b, 0x2b};
    double width_mm_ = 3;
};

}  // namespace easytoy
