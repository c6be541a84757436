// src/core/pattern/pattern_dxf.h — the laid-out pattern as DXF R12 (AC1009), written directly.
//
// Contract: units mm ($INSUNITS 4, $MEASUREMENT 1), y up as the sheets; sheets side by side
// along x, 20 mm apart. One LAYER per piece ("P<N>_<name>", non [A-Za-z0-9_-] characters as
// '_'); on it the cutting line (closed POLYLINE, colour 1) and the sewing line (closed POLYLINE,
// colour 7), notches as short LINEs, the grain arrow as LINEs, labels as TEXT (height in mm).
// Read by ezdxf and LibreCAD. write_pattern_dxf writes atomically; throws IoError naming the path.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/pattern_sheet.h"

namespace easytoy {

std::string pattern_dxf(const std::vector<Sheet>& sheets);
void write_pattern_dxf(const std::string& path, const std::vector<Sheet>& sheets);

//! The layer name of a piece in the DXF.
std::string dxf_layer_name(int piece, const std::string& name);

}  // namespace easytoy
