// src/core/pattern/pattern_cairo.h — the one cairo drawing routine behind the PDF and PNG exports.
//
// Contract: draw_sheet(cr, sheet) draws the sheet's pieces (fill, the painted texture inside the
// sewing line when the piece has one, cutting line 0.6 mm, sewing line 0.3 mm, notches, grain
// arrow, texts) in the current user space taken as millimetres with y
// down and the sheet spanning [0, width] × [0, height] (sheet y up maps to height − y). The
// caller sets the scale (PDF: 72/25.4 pt per mm; PNG: px per mm) and any clip.
#pragma once
#include "core/pattern/pattern_sheet.h"

struct _cairo;

namespace easytoy {

void draw_sheet(_cairo* cr, const Sheet& sheet);

//! Centred text at (x, y) on a baseline turned by angle (radians, clockwise, y down).
void draw_text(_cairo* cr, double x, double y, double angle, double size_mm, const std::string& text);

}  // namespace easytoy
