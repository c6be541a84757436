#include "core/doc/recovery.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace easytoy {

namespace fs = std::filesystem;

namespace {

std::string errno_text() { return std::strerror(errno); }

//! True when nobody holds the lock file (its program has ended); a missing lock file counts too.
bool lock_is_free(const fs::path& lock) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) return errno == ENOENT;
    const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    ::close(fd);  // also releases the lock just taken
    return free;
}

}  // namespace

RecoveryWriter::RecoveryWriter(fs::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw IoError(dir_.string() + ": cannot create the recovery folder (" + ec.message() + ")");
    const std::string stem = "recovery-" + std::to_string(::getpid());
    project_ = dir_ / (stem + ".etoy");
    metadata_ = dir_ / (stem + ".json");
    lock_ = dir_ / (stem + ".lock");
    lock_fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (lock_fd_ < 0) throw IoError(lock_.string() + ": cannot create the recovery lock (" + errno_text() + ")");
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
        const std::string why = errno_text();
        ::close(lock_fd_);
        lock_fd_ = -1;
        throw IoError(lock_.string() + ": the recovery lock is held by another program (" + why + ")");
    }
    // A previous program with the same pid that crashed left files under this name: they are
    // that program's work, so keep them under another name for find_orphaned_recoveries().
    if (fs::exists(metadata_, ec)) {
        const std::string moved = stem + "-" + std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
        fs::rename(project_, dir_ / (moved + ".etoy"), ec);
        fs::rename(metadata_, dir_ / (moved + ".json"), ec);
    }
}

RecoveryWriter::~RecoveryWriter() {
    discard();
    if (lock_fd_ >= 0) {
        std::error_code ec;
        fs::remove(lock_, ec);
        ::close(lock_fd_);
    }
}

void RecoveryWriter::write(const Document& doc, const std::string& original_path) {
    write(snapshot_of(doc), original_path, generation());
}

std::uint64_t RecoveryWriter::generation() const {
    std::lock_guard lock(mutex_);
    return generation_;
}

bool RecoveryWriter::has_file() const {
    std::lock_guard lock(mutex_);
    return written_;
}

void RecoveryWriter::write(const ProjectSnapshot& snapshot, const std::string& original_path, std::uint64_t generation) {
    const std::vector<std::uint8_t> bytes = project_to_bytes(snapshot);
    std::lock_guard lock(mutex_);
    if (generation != generation_) return;  // discarded since the snapshot was taken
    write_file_atomically(project_, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    const auto now = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch()).count();
    const nlohmann::json meta = {{"easytoy_recovery", 1},
                                 {"original_path", original_path},
                                 {"written_at", now},
                                 {"objects", snapshot.objects.size()},
                                 {"project_bytes", bytes.size()}};
    write_file_atomically(metadata_, meta.dump(2) + "\n");
    written_ = true;
}

void RecoveryWriter::discard() {
    std::lock_guard lock(mutex_);
    ++generation_;
    std::error_code ec;
    // Metadata first: without it the project file is ignored, so a crash in between is harmless.
    fs::remove(metadata_, ec);
    fs::remove(project_, ec);
    written_ = false;
}

std::vector<RecoveryInfo> find_orphaned_recoveries(const fs::path& dir) {
    std::vector<RecoveryInfo> found;
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    if (ec) return found;
    for (; it != end; it.increment(ec)) {
        if (ec) break;
        const fs::path meta = it->path();
        const std::string name = meta.filename().string();
        if (meta.extension() != ".json" || name.rfind("recovery-", 0) != 0) continue;
        const std::string stem = meta.stem().string();
        // recovery-<pid>[-<time>]: the lock belongs to recovery-<pid>.
        const std::size_t dash = stem.find('-', std::strlen("recovery-"));
        const fs::path lock = dir / ((dash == std::string::npos ? stem : stem.substr(0, dash)) + ".lock");
        const bool renamed = dash != std::string::npos;
        if (!renamed && !lock_is_free(lock)) continue;  // its program is still running
        RecoveryInfo info;
        info.metadata = meta;
        info.project = dir / (stem + ".etoy");
        if (!fs::exists(info.project, ec)) continue;
        try {
            std::ifstream in(meta);
            std::stringstream text;
            text << in.rdbuf();
            const nlohmann::json j = nlohmann::json::parse(text.str());
            info.original_path = j.at("original_path").get<std::string>();
            info.written_at = j.at("written_at").get<std::int64_t>();
            info.objects = j.at("objects").get<std::size_t>();
        } catch (const std::exception&) {
            continue;  // half-written or foreign: not something to offer
        }
        found.push_back(std::move(info));
    }
    std::sort(found.begin(), found.end(),
              [](const RecoveryInfo& a, const RecoveryInfo& b) { return a.written_at > b.written_at; });
    return found;
}

void load_recovery(Document& doc, const RecoveryInfo& info) {
    load_project(doc, info.project);
    doc.mark_unsaved();
}

void discard_recovery(const RecoveryInfo& info) {
    std::error_code ec;
    fs::remove(info.metadata, ec);
    fs::remove(info.project, ec);
    // The lock file of an ended program is left over too; remove it unless someone holds it.
    const std::string stem = info.metadata.stem().string();
    const std::size_t dash = stem.find('-', std::strlen("recovery-"));
    const fs::path lock = info.metadata.parent_path() / ((dash == std::string::npos ? stem : stem.substr(0, dash)) + ".lock");
    if (lock_is_free(lock)) fs::remove(lock, ec);
}

}  // namespace easytoy
