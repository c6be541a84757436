// src/core/pattern/pattern_svg.h — the laid-out pattern as SVG at 1:1.
//
// Contract: the document's width and height are in mm ("…mm") and its viewBox is in mm, so one
// user unit is one millimetre; sheets are stacked top to bottom 20 mm apart. Sheet y (up) maps
// to SVG y (down) by y_svg = top + height − y, which keeps pieces unmirrored. Each piece is a
// <g class="piece" id="piece-N">: <path class="fill">, <path class="cutting"> (bold),
// <path class="sewing"> (thin), <line class="notch">s, <path class="grain">, <text>s.
// write_pattern_svg writes atomically; throws IoError naming the path.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/pattern_sheet.h"

namespace easytoy {

std::string pattern_svg(const std::vector<Sheet>& sheets);
void write_pattern_svg(const std::string& path, const std::vector<Sheet>& sheets);

}  // namespace easytoy
