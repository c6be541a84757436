// src/core/pattern/pattern_png.h — a PNG preview of the laid-out pattern.
//
// Contract: the sheets stacked top to bottom 20 mm apart on white, drawn by the same cairo
// routine as the PDF, at px_per_mm pixels per millimetre (so the image is
// ceil(width·px_per_mm) × ceil(height·px_per_mm)). Throws InvalidInput if px_per_mm is not
// positive or the image would exceed 20,000 px a side; IoError naming the path.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/pattern_sheet.h"

namespace easytoy {

std::string pattern_png(const std::vector<Sheet>& sheets, double px_per_mm = 4);
void write_pattern_png(const std::string& path, const std::vector<Sheet>& sheets, double px_per_mm = 4);

}  // namespace easytoy
