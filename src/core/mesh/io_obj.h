// src/core/mesh/io_obj.h — Wavefront OBJ (internal; use io.h).
//
// Reading: `v x y z [w | r g b]` and `f` with 1-based or negative (relative) indices in the forms
// i, i/t, i//n and i/t/n; polygons are triangulated. Everything else (vt, vn, vp, usemtl, mtllib,
// o, g, s, l, p, comments) is ignored. A face may refer to a vertex defined later in the file;
// an index out of range is reported at the line that uses it.
// Writing: one `o NAME` group and material per object, shortest round-trip decimals, and a .mtl
// with each base colour as Kd (sRGB / 255, as OBJ tools expect).
#pragma once
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/mesh/io_common.h"

namespace easytoy::io_detail {

TriangleSoup read_obj(std::string_view bytes, const ReadContext& context);

//! Writes PATH and, when `write_mtl`, PATH with extension .mtl (both atomically).
void write_obj(const std::vector<PlacedSoup>& parts, const std::filesystem::path& path, bool write_mtl);

}  // namespace easytoy::io_detail
