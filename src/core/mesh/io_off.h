// src/core/mesh/io_off.h — Object File Format (internal; use io.h).
//
// Reading: ascii OFF and its variants COFF, NOFF, CNOFF, STOFF… (the extra per-vertex values
// and per-face colours are ignored); `#` comments; the counts may follow the keyword on its line.
// One vertex or face per line, as every OFF writer does. Binary OFF is refused.
// Writing: ascii OFF with shortest round-trip decimals.
#pragma once
#include <filesystem>
#include <string_view>

#include "core/mesh/io_common.h"

namespace easytoy::io_detail {

TriangleSoup read_off(std::string_view bytes, const ReadContext& context);

void write_off(const TriangleSoup& soup, const std::filesystem::path& path);

}  // namespace easytoy::io_detail
