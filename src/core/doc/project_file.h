// src/core/doc/project_file.h — the .etoy project file: one zip container holding
// document.json (format version, camera, objects, reference drawings), one binary buffer per
// mesh (meshes/N.bin: exact doubles) and the reference image as it was opened. The format is
// described in docs/file-format.md.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/doc/document.h"

namespace easytoy {

//! The format version this build writes. Older versions are upgraded on reading; newer ones are
//! refused with a message saying which version is needed.
//! 2: paint layers, seams, pattern settings; 3: a reference drawing per view ("backgrounds").
inline constexpr int kProjectFormatVersion = 3;

//! What a project file holds, taken from a Document in a moment: meshes are shared, not copied,
//! so the snapshot is cheap and can be written on another thread while the user goes on.
struct ProjectSnapshot {
    std::vector<SceneObject> objects;
    std::vector<SceneCurve> curves;
    Camera camera;
    std::vector<Background> backgrounds;
    PatternSettings pattern_settings;
};
ProjectSnapshot snapshot_of(const Document& doc);

//! The project as bytes (a zip archive). Deterministic: the same document gives the same bytes.
std::vector<std::uint8_t> project_to_bytes(const Document& doc);
std::vector<std::uint8_t> project_to_bytes(const ProjectSnapshot& snapshot);

//! Saves atomically (temporary file in the same folder, fsync, rename): a failed save leaves the
//! old file untouched. Marks the document saved.
//! \throw IoError naming the path and the reason
void save_project(Document& doc, const std::filesystem::path& path);

struct ProjectLimits {
    std::size_t max_file_bytes = std::size_t{4} << 30;
    std::size_t max_entry_bytes = std::size_t{2} << 30;  //!< uncompressed size of one entry
    std::size_t max_total_bytes = std::size_t{8} << 30;  //!< uncompressed size of all entries
};

//! Replaces the document's content by the project's (the history is cleared). Transactional:
//! everything is read and checked before the document is touched.
//! \throw IoError naming the file and what is wrong in it (entry, field)
void load_project(Document& doc, const std::filesystem::path& path, const ProjectLimits& limits = {});
//! Same from bytes; `name` stands for the file in messages (the fuzz target calls this).
void load_project_from_bytes(Document& doc, std::string_view bytes, const std::string& name,
                             const ProjectLimits& limits = {});

}  // namespace easytoy
