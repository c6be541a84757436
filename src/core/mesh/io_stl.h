// src/core/mesh/io_stl.h — STL (internal; use io.h).
//
// Reading: binary, or ascii when the file starts with "solid", is text, and its size is not
// exactly that of a binary STL with the count in its header (binary files may start with "solid"
// too). Identical corner positions are welded exactly (bit-equal coordinates; -0 equals 0), so a
// closed STL becomes a closed mesh. The binary triangle count is checked against the file size
// before anything is reserved; a truncated file is refused, extra bytes after the last triangle
// give a warning. Normals in the file are ignored (the corners' order defines the orientation).
// Writing: binary, float coordinates, normals from the corners.
#pragma once
#include <filesystem>
#include <string_view>

#include "core/mesh/io_common.h"

namespace easytoy::io_detail {

TriangleSoup read_stl(std::string_view bytes, const ReadContext& context);

void write_stl(const TriangleSoup& soup, const std::filesystem::path& path);

}  // namespace easytoy::io_detail
