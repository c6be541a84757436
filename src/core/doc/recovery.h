// src/core/doc/recovery.h — autosave and crash recovery.
//
// While a design has unsaved changes, the window writes it to a recovery file in a per-user
// folder: recovery-<pid>.etoy (the project, written atomically like any save) plus
// recovery-<pid>.json (which project it belongs to, when, how many objects). The running program
// holds an flock on recovery-<pid>.lock for its whole life; the kernel drops that lock when the
// process ends in any way (kill -9 included), so a recovery file whose lock can be taken belongs
// to a program that did not close properly: the next start offers it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace easytoy {

class Document;
struct ProjectSnapshot;

struct RecoveryInfo {
    std::filesystem::path project;   //!< the recovery .etoy
    std::filesystem::path metadata;  //!< its .json
    std::string original_path;       //!< the project file the design came from ("" if never saved)
    std::int64_t written_at = 0;     //!< seconds since the epoch
    std::size_t objects = 0;
};

//! One running program's recovery files. Creating it takes the lock; destroying it removes the
//! files (a clean exit leaves nothing to recover).
class RecoveryWriter {
public:
    //! \throw IoError when the folder cannot be made or the lock file cannot be opened
    explicit RecoveryWriter(std::filesystem::path dir);
    ~RecoveryWriter();
    RecoveryWriter(const RecoveryWriter&) = delete;
    RecoveryWriter& operator=(const RecoveryWriter&) = delete;

    //! Writes the document (atomically: a crash during the write leaves the previous recovery file).
    //! \throw IoError naming the file and the reason
    void write(const Document& doc, const std::string& original_path);
    //! Same from a snapshot; may run on another thread. `generation` is generation() read when
    //! the snapshot was taken: a write that a discard() has overtaken meanwhile does nothing.
    void write(const ProjectSnapshot& snapshot, const std::string& original_path, std::uint64_t generation);
    //! Removes the recovery files (after a save, or when the design is back to its saved state).
    //! Thread-safe with write().
    void discard();
    std::uint64_t generation() const;
    bool has_file() const;
    const std::filesystem::path& project_file() const { return project_; }

private:
    std::filesystem::path dir_, project_, metadata_, lock_;
    int lock_fd_ = -1;
    mutable std::mutex mutex_;  //!< the files and the fields below
    bool written_ = false;
    std::uint64_t generation_ = 0;  //!< incremented by discard()
};

//! Recovery files in `dir` left by programs that are no longer running, newest first. Files of a
//! running program (its lock is held) are skipped; unreadable metadata is skipped too.
std::vector<RecoveryInfo> find_orphaned_recoveries(const std::filesystem::path& dir);

//! Loads a recovery file into the document; the document counts as modified afterwards (the
//! design is not saved anywhere yet).
//! \throw IoError as load_project does
void load_recovery(Document& doc, const RecoveryInfo& info);

//! Deletes a recovery's files (the user chose to discard it, or it was recovered and is now
//! rewritten under the new program's name).
void discard_recovery(const RecoveryInfo& info);

}  // namespace easytoy
