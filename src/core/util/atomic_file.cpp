#include "core/util/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <ostream>
#include <random>
#include <streambuf>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "core/util/errors.h"

namespace easytoy {
namespace {

std::string reason(int err) {
    return std::strerror(err);
}

[[noreturn]] void fail(const std::filesystem::path& target, const std::string& what, int err) {
    throw IoError("cannot write " + target.string() + ": " + what + (what.empty() ? "" : ": ") + reason(err));
}

// A stream buffer on a file descriptor that remembers the first errno instead of losing it in
// the iostream's badbit.
class FdStreambuf : public std::streambuf {
public:
    explicit FdStreambuf(int fd) : fd_(fd), buffer_(std::size_t{64} * 1024) {
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }
    int error() const { return error_; }
    bool flush_all() { return drain(); }

protected:
    int_type overflow(int_type ch) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(ch, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(ch);
            pbump(1);
        }
        return traits_type::not_eof(ch);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        if (error_) return 0;
        if (n > epptr() - pptr()) {
            if (!drain()) return 0;
            if (n >= static_cast<std::streamsize>(buffer_.size()))
                return write_all(s, static_cast<std::size_t>(n)) ? n : 0;
        }
        std::memcpy(pptr(), s, static_cast<std::size_t>(n));
        pbump(static_cast<int>(n));
        return n;
    }
    int sync() override { return drain() ? 0 : -1; }

private:
    bool drain() {
        if (error_) return false;
        const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
        const bool ok = write_all(pbase(), n);
        setp(buffer_.data(), buffer_.data() + buffer_.size());
        return ok;
    }
    bool write_all(const char* s, std::size_t n) {
        while (n > 0) {
            const ssize_t w = ::write(fd_, s, n);
            if (w < 0) {
                if (errno == EINTR) continue;
                error_ = errno;
                return false;
            }
            s += w;
            n -= static_cast<std::size_t>(w);
        }
        return true;
    }

    int fd_;
    std::vector<char> buffer_;
    int error_ = 0;
};

// Removes the temporary file unless the rename happened.
struct TempGuard {
    std::string path;
    int fd = -1;
    bool armed = true;
    ~TempGuard() {
        if (fd >= 0) ::close(fd);
        if (armed && !path.empty()) ::unlink(path.c_str());
    }
};

mode_t default_mode() {
    // umask() can only be read by setting it; do it once, before any threads write files.
    static const mode_t mask = [] {
        const mode_t m = ::umask(022);
        ::umask(m);
        return m;
    }();
    return static_cast<mode_t>(0666 & ~mask);
}

std::string temp_name(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    static const unsigned seed = std::random_device{}();
    const std::filesystem::path dir = target.parent_path();
    // Appended piece by piece: g++ 12 warns falsely (-Wstringop-overflow) on "." + std::string.
    std::string name(1, '.');
    name.append(target.filename().string());
    name.append(".tmp-");
    name.append(std::to_string(::getpid()));
    name.push_back('-');
    name.append(std::to_string(seed));
    name.push_back('-');
    name.append(std::to_string(counter++));
    return (dir.empty() ? std::filesystem::path(name) : dir / name).string();
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& writer) {
    if (target.empty() || !target.has_filename())
        throw IoError("cannot write '" + target.string() + "': not a file name");

    mode_t mode = default_mode();
    struct stat old {};
    if (::stat(target.c_str(), &old) == 0) {
        if (S_ISDIR(old.st_mode)) fail(target, "", EISDIR);
        mode = old.st_mode & 07777;
    }

    TempGuard temp;
    for (int attempt = 0; attempt < 100; ++attempt) {
        temp.path = temp_name(target);
        temp.fd = ::open(temp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (temp.fd >= 0 || errno != EEXIST) break;
    }
    if (temp.fd < 0) {
        const int err = errno;
        temp.path.clear();  // nothing was created
        fail(target, "cannot create a temporary file in its folder", err);
    }

    {
        FdStreambuf buf(temp.fd);
        std::ostream out(&buf);
        writer(out);  // an exception here unwinds through TempGuard, which removes the file
        out.flush();
        if (buf.error()) fail(target, "", buf.error());
        if (!out) throw IoError("cannot write " + target.string() + ": the output stream failed");
    }
    if (::fchmod(temp.fd, mode) != 0) fail(target, "cannot set permissions", errno);
    if (::fsync(temp.fd) != 0) fail(target, "fsync", errno);
    const int fd = temp.fd;
    temp.fd = -1;
    if (::close(fd) != 0) fail(target, "close", errno);
    if (::rename(temp.path.c_str(), target.c_str()) != 0) fail(target, "rename", errno);
    temp.armed = false;

    // Make the rename itself durable. Some file systems cannot sync a folder (EINVAL); the data is
    // written and in place by now, so only a real I/O error is reported.
    const std::filesystem::path dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        const int rc = ::fsync(dfd);
        const int err = errno;
        ::close(dfd);
        if (rc != 0 && err == EIO) fail(target, "fsync of its folder", err);
    }
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
    write_file_atomically(
        target, [bytes](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace easytoy
