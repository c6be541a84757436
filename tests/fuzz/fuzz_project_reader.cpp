// Fuzz target: the .etoy project reader (zip container, document.json, mesh and anchor buffers).
//
// An input starting with "PK" is a whole .etoy file. A mutated zip rarely gets past the archive's
// CRC checks, though, so the fuzzer could never reach what is inside (the paint-layer and seam
// JSON, the binary mesh and anchor buffers). Any other input is therefore read as the entries of
// a project, each introduced by a line "\0ETOY-ENTRY <name>\n", and packed into a valid zip
// (stored, no compression) before it is read: mutations then land in the entries themselves.
// tests/fuzz/etoy_to_entries.py turns a .etoy into that form for the corpus.
#include <zip.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/util/errors.h"

namespace {

constexpr std::string_view kEntryMarker{"\0ETOY-ENTRY ", 12};

//! The entries of an input in the marker form (name, bytes); empty if the input has no marker.
std::vector<std::pair<std::string, std::string_view>> split_entries(std::string_view in) {
    std::vector<std::pair<std::string, std::string_view>> entries;
    std::size_t at = in.find(kEntryMarker);
    while (at != std::string_view::npos) {
        const std::size_t name_at = at + kEntryMarker.size();
        const std::size_t eol = in.find('\n', name_at);
        if (eol == std::string_view::npos) break;
        const std::size_t next = in.find(kEntryMarker, eol + 1);
        const std::size_t end = next == std::string_view::npos ? in.size() : next;
        entries.emplace_back(std::string(in.substr(name_at, eol - name_at)), in.substr(eol + 1, end - eol - 1));
        at = next;
    }
    return entries;
}

//! A zip archive (entries stored) holding `entries`; empty if libzip refuses (e.g. a bad name).
std::string pack(const std::vector<std::pair<std::string, std::string_view>>& entries) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(nullptr, 0, 0, &error);
    if (!source) return {};
    zip_source_keep(source);
    zip_t* archive = zip_open_from_source(source, ZIP_TRUNCATE, &error);
    if (!archive) {
        zip_source_free(source);
        return {};
    }
    bool ok = true;
    for (const auto& [name, data] : entries) {
        zip_source_t* s = zip_source_buffer(archive, data.data(), data.size(), 0);
        if (!s) { ok = false; break; }
        const zip_int64_t index = zip_file_add(archive, name.c_str(), s, ZIP_FL_ENC_UTF_8 | ZIP_FL_OVERWRITE);
        if (index < 0) {
            zip_source_free(s);
            ok = false;
            break;
        }
        zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0);
    }
    std::string out;
    if (ok && zip_close(archive) == 0) {
        zip_stat_t st;
        if (zip_source_stat(source, &st) == 0 && zip_source_open(source) == 0) {
            out.resize(st.size);
            const zip_int64_t n = zip_source_read(source, out.data(), st.size);
            zip_source_close(source);
            if (n < 0 || static_cast<zip_uint64_t>(n) != st.size) out.clear();
        }
    } else {
        zip_discard(archive);
    }
    zip_source_free(source);
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    std::string packed;
    if (!in.starts_with("PK")) {
        const auto entries = split_entries(in);
        if (entries.empty() || entries.size() > 64) return 0;
        packed = pack(entries);
        if (packed.empty()) return 0;
    }
    easytoy::Document doc;
    easytoy::ProjectLimits limits;
    limits.max_entry_bytes = 64 << 20;
    limits.max_total_bytes = 128 << 20;
    try {
        easytoy::load_project_from_bytes(doc, packed.empty() ? in : std::string_view(packed), "fuzz.etoy", limits);
    } catch (const easytoy::Error&) {
        return 0;
    }
    // What was read must save, and read back to the same bytes (the round trip is exact).
    const std::vector<std::uint8_t> saved = easytoy::project_to_bytes(doc);
    easytoy::Document again;
    easytoy::load_project_from_bytes(again, std::string_view(reinterpret_cast<const char*>(saved.data()), saved.size()),
                                     "fuzz round trip");
    if (easytoy::project_to_bytes(again) != saved) __builtin_trap();
    return 0;
}
