// Fuzz target: the mesh readers. Build with -DEASYTOY_FUZZ_FORMAT="obj" (or ply, stl, off).
// Every input must be read or refused with easytoy::Error; nothing else may escape, crash, hang
// or allocate without bound (libFuzzer's -rss_limit_mb catches the last).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/mesh/io.h"
#include "core/util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    easytoy::MeshReadOptions options;
    options.max_file_bytes = 1 << 20;
    try {
        auto r = easytoy::read_mesh_from_memory(std::string_view(reinterpret_cast<const char*>(data), size),
                                                EASYTOY_FUZZ_FORMAT, "fuzz." EASYTOY_FUZZ_FORMAT, options);
        (void)r;
    } catch (const easytoy::Error&) {
    }
    return 0;
}
