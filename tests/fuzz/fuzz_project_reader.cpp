// Fuzz target: the .etoy project reader (zip container, document.json, mesh buffers).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    easytoy::Document doc;
    easytoy::ProjectLimits limits;
    limits.max_entry_bytes = 64 << 20;
    limits.max_total_bytes = 128 << 20;
    try {
        easytoy::load_project_from_bytes(doc, std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.etoy",
                                         limits);
    } catch (const easytoy::Error&) {
    }
    return 0;
}
