// SPDX-License-Identifier: BSD-3-Clause
#include "io/output_directory.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "io/descriptor.hpp"
#include "io/detail/cleanup.hpp"
#include "io/error.hpp"

namespace quartic::io {
namespace {

namespace fs = std::filesystem;
using detail::Registered;

[[noreturn]] void fail(std::string_view what, const std::string& path, int err) {
    throw Error(fmt::format("{} '{}': {}", what, path, std::generic_category().message(err)));
}

// A file written whole and fsynced; false (with errno) when that fails.
bool write_file(int fd, std::string_view bytes) {
    const bool written = write_all(fd, bytes) && ::fsync(fd) == 0;
    const int err = errno;
    const bool closed = ::close(fd) == 0;
    if (written && !closed) return false;
    errno = err;
    return written;
}

constexpr std::string_view marker_name = "owner";
constexpr std::size_t random_letters = 12;

// What the marker of the directory with this status says.
std::string marker_text(const struct stat& st) {
    return fmt::format("quartic-report staging directory, device {} inode {}\n",
                       static_cast<unsigned long long>(st.st_dev),
                       static_cast<unsigned long long>(st.st_ino));
}

bool is_staging_name(std::string_view name) {
    if (!name.starts_with(staging_prefix) || name.size() != staging_prefix.size() + random_letters)
        return false;
    for (const char c : name.substr(staging_prefix.size()))
        if (!(std::isalnum(static_cast<unsigned char>(c)))) return false;
    return true;
}

std::string random_name() {
    constexpr std::string_view letters =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    unsigned char bytes[random_letters] = {};
    if (::getrandom(bytes, sizeof bytes, 0) != ssize_t(sizeof bytes)) {  // never on Linux ≥ 3.17
        const auto t = std::chrono::steady_clock::now().time_since_epoch().count();
        for (std::size_t i = 0; i < sizeof bytes; ++i)
            bytes[i] = static_cast<unsigned char>((t >> (5 * i)) ^ (::getpid() >> i));
    }
    std::string name(staging_prefix);
    for (const unsigned char b : bytes) name += letters[b % letters.size()];
    return name;
}

// The marker says which directory it lies in: the staging directory `fd` is, if it is one.
bool has_own_marker(int fd) {
    struct stat dir {};
    if (::fstat(fd, &dir) != 0 || dir.st_uid != ::geteuid()) return false;
    const int m = ::openat(fd, marker_name.data(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (m < 0) return false;
    char text[256] = {};
    struct stat st {};
    const bool regular = ::fstat(m, &st) == 0 && S_ISREG(st.st_mode);
    const ssize_t n = regular ? ::read(m, text, sizeof text) : -1;
    ::close(m);
    return n > 0 && std::string_view(text, std::size_t(n)) == marker_text(dir);
}

// Removes a stale staging directory (`name` in the directory `parent`); false when it is
// not one or holds anything but regular files (then nothing is removed).
bool remove_if_staging(int parent, const char* name) {
    const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return false;
    DIR* d = has_own_marker(fd) ? ::fdopendir(fd) : nullptr;
    if (d == nullptr) {
        ::close(fd);
        return false;
    }
    std::vector<std::string> files;
    bool only_files = true;
    // readdir is safe on a stream no other thread uses (glibc).
    while (const dirent* e = ::readdir(d)) {  // NOLINT(concurrency-mt-unsafe)
        const std::string_view n = e->d_name;
        if (n == "." || n == ".." || n == marker_name) continue;
        struct stat st {};
        only_files = only_files && ::fstatat(fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
                     S_ISREG(st.st_mode);
        files.emplace_back(n);
    }
    if (only_files) {
        for (const auto& f : files) ::unlinkat(fd, f.c_str(), 0);
        ::unlinkat(fd, marker_name.data(), 0);
    }
    ::closedir(d);
    return only_files && ::unlinkat(parent, name, AT_REMOVEDIR) == 0;
}

}  // namespace

bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(std::size_t(n));
    }
    return true;
}

std::size_t remove_stale_staging(const fs::path& dir) {
    std::size_t removed = 0;
    DIR* d = ::opendir(dir.c_str());
    if (d == nullptr) return 0;
    std::vector<std::string> candidates;
    while (const dirent* e = ::readdir(d))  // NOLINT(concurrency-mt-unsafe): this stream only
        if (is_staging_name(e->d_name)) candidates.emplace_back(e->d_name);
    for (const auto& name : candidates)
        if (remove_if_staging(::dirfd(d), name.c_str())) ++removed;
    ::closedir(d);
    return removed;
}

namespace {

// The run's own staging directory in `dir`, with its marker; removed on destruction.
class Staging {
public:
    explicit Staging(const fs::path& dir) {
        for (int attempt = 0;; ++attempt) {
            path_ = (dir / random_name()).string();
            self_.emplace(path_, Registered::Kind::directory);
            if (::mkdir(path_.c_str(), 0700) == 0) break;
            const int err = errno;
            self_.reset();
            if (err != EEXIST || attempt == 100)
                fail("cannot create a staging directory in", dir.string(), err);
        }
        mark();
    }
    ~Staging() { remove(); }
    Staging(const Staging&) = delete;
    Staging& operator=(const Staging&) = delete;
    const std::string& path() const { return path_; }

private:
    // 0700 whatever the umask, then the marker (docs/design.md §3, `run`).
    void mark() {
        const int fd = ::open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        struct stat st {};
        const bool ok = fd >= 0 && ::fchmod(fd, 0700) == 0 && ::fstat(fd, &st) == 0;
        int err = errno;
        if (fd >= 0) ::close(fd);
        marker_ = path_ + "/" + std::string(marker_name);
        if (ok) {
            marker_entry_.emplace(marker_, Registered::Kind::file);
            const int m = ::open(marker_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
            marked_ = m >= 0;
            if (marked_ && write_file(m, marker_text(st))) return;
            err = errno;
        }
        remove();
        fail("cannot write", marker_, err);
    }
    void remove() {
        if (marked_) ::unlink(marker_.c_str());
        marked_ = false;
        ::rmdir(path_.c_str());
    }
    std::string path_, marker_;
    std::optional<Registered> self_, marker_entry_;
    bool marked_ = false;
};

// A file of a set in the staging directory, removed unless renamed into place.
class Temporary {
public:
    Temporary(const std::string& path, std::string target)
        : entry_(path, Registered::Kind::file), path_(path), target_(std::move(target)) {}
    ~Temporary() {
        if (created_ && !committed_) ::unlink(path_.c_str());
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;

    void write(std::string_view bytes) {
        // 0666 less the umask, applied by the kernel: what any program's new file gets.
        const int fd =
            ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        created_ = fd >= 0;
        if (!created_ || !write_file(fd, bytes)) fail("cannot write", target_, errno);
    }
    void commit() {
        if (std::rename(path_.c_str(), target_.c_str()) != 0)
            fail(fmt::format("cannot rename '{}' to", path_), target_, errno);
        committed_ = true;
    }

private:
    Registered entry_;
    std::string path_, target_;
    bool created_ = false, committed_ = false;
};

}  // namespace

struct OutputDirectory::State {
    fs::path dir;
    int fd = -1;  // the lock
    std::optional<Staging> staging;
    ~State() {
        staging.reset();
        if (fd >= 0) ::close(fd);
    }
};

namespace {

// An exclusive flock on dir's descriptor `fd`; blocking, or polled every 10 ms.
void lock(int fd, const fs::path& dir, const std::function<void()>& waiting) {
    const int how = waiting ? LOCK_EX | LOCK_NB : LOCK_EX;
    while (::flock(fd, how) != 0) {
        if (errno == EWOULDBLOCK && waiting) {
            waiting();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        } else if (errno != EINTR) {
            fail("cannot lock the directory", dir.string(), errno);
        }
    }
}

}  // namespace

OutputDirectory::OutputDirectory(fs::path dir, const std::function<void()>& waiting)
    : s_(std::make_unique<State>()) {
    s_->dir = std::move(dir);
    s_->fd = ::open(s_->dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (s_->fd < 0) fail("cannot open the directory", s_->dir.string(), errno);
    lock(s_->fd, s_->dir, waiting);
    remove_stale_staging(s_->dir);
}

OutputDirectory::~OutputDirectory() = default;
OutputDirectory::OutputDirectory(OutputDirectory&&) noexcept = default;
OutputDirectory& OutputDirectory::operator=(OutputDirectory&&) noexcept = default;

const fs::path& OutputDirectory::path() const { return s_->dir; }

void OutputDirectory::write(const std::vector<FileBytes>& files) {
    if (!s_->staging) s_->staging.emplace(s_->dir);
    std::vector<std::unique_ptr<Temporary>> temps;
    for (const FileBytes& f : files) {
        if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "." ||
            f.name == "..")
            throw Error(fmt::format("cannot write '{}': not a file name", f.name));
        temps.push_back(std::make_unique<Temporary>(s_->staging->path() + "/" + f.name,
                                                    (s_->dir / f.name).string()));
        temps.back()->write(f.bytes);
    }
    const detail::RenamePhase renaming;
    for (auto& t : temps) t->commit();
}

}  // namespace quartic::io
