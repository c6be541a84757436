// src/app/color_chip.h — a colour drawn as a chip: the paint swatches, the current-colour chip and
// the Parts dock's fabric colours share it.
#pragma once
#include <QColor>
#include <QPixmap>
#include <QSize>
#include <QString>

namespace easytoy {

//! A rounded chip of `color` with the icons' ink border (`border` px, inset by 1.5 × that), and
//! an optional caption in black or white, whichever reads on the colour.
QPixmap color_chip(QColor color, QSize size, double border, double radius, const QString& caption = {});

}  // namespace easytoy
