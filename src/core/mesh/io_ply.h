// src/core/mesh/io_ply.h — Stanford PLY (internal; use io.h).
//
// Reading: ascii, binary_little_endian and binary_big_endian; a `vertex` element with scalar
// x, y, z of any type, a `face` element with a list `vertex_indices` (or `vertex_index`) of any
// integer types; other elements and properties are skipped. Element counts are checked against
// the bytes that follow the header before anything is reserved.
// Writing: binary little endian, double x y z, optional uchar red green blue, uchar/int lists.
#pragma once
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/mesh/io_common.h"

namespace easytoy::io_detail {

TriangleSoup read_ply(std::string_view bytes, const ReadContext& context);

void write_ply(const TriangleSoup& soup, const std::vector<Color>* vertex_colors, const std::filesystem::path& path);

}  // namespace easytoy::io_detail
