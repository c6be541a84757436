// src/core/util/atomic_file.h — all-or-nothing file output.
//
// Every file EasyToy writes (mesh exports, patterns, projects) goes through here, so a crash, a
// full disk or a failing writer never leaves a half-written file where a good one was.
#pragma once
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace easytoy {

//! Writes `target` all at once: `writer` fills a temporary file in the same folder, which is
//! flushed, fsync'ed and renamed over `target`, and then the folder is fsync'ed. The new file gets
//! the permissions of the file it replaces, or 0666 & ~umask when it is new.
//! On any failure (cannot create, write, sync or rename; the stream goes bad inside `writer`) the
//! temporary file is removed, `target` is left exactly as it was, and IoError is thrown naming
//! the path and the reason (strerror). An exception thrown by `writer` itself is rethrown
//! unchanged after the same clean-up. The stream is binary and buffered (64 KiB).
//! \throw IoError, or whatever `writer` throws
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& writer);

//! Same, for bytes already in memory.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace easytoy
