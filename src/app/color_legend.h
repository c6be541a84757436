// src/app/color_legend.h — the heat colours of the window and their legend: one home for the
// scale that colours the pattern pieces and the model by fabric strain, and the stuffed preview by
// its distance from the design, and for the colour bar that says what those colours mean (a
// two-piece toy looked almost all red, with nothing saying what red was).
#pragma once
#include <QColor>
#include <QPainter>
#include <QRect>
#include <QString>

namespace easytoy {

//! 0 → green, `target` → yellow, 2 × target or more → red (target > 0).
QColor heat_color(double value, double target);

//! What a heat map shows: a title and the values at green, yellow and red, as text.
struct ColorLegend {
    QString title;                 //!< e.g. "Fabric stretch"; empty: no legend
    QString low, mid, high;        //!< the labels under the bar's left end, middle and right end
    bool empty() const { return title.isEmpty(); }
};

//! A fraction as the window prints it: 0.03 -> "3 %", 0.015 -> "1.5 %" (three digits at most).
QString percent_text(double fraction);

//! The legend of the strain colours, heat_color(strain, target): 0 %, target, 2 × target or more.
ColorLegend strain_legend(double target);

//! Draws `legend` as a colour bar with its title and labels in the bottom-right (`right`) or
//! bottom-left corner of `area`, on a pale box so that it reads over the model. Nothing when empty.
void draw_color_legend(QPainter& p, const QRect& area, const ColorLegend& legend, bool right);

}  // namespace easytoy
