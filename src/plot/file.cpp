#include "plot/file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "plot/error.hpp"

namespace quartic::plot {
namespace {

[[noreturn]] void fail(const std::string& path, const char* what, int err) {
    throw Error(fmt::format("plot::write_file_atomic: {}: {}: {}", path, what, std::strerror(err)));
}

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

// The temporaries being written, where a signal handler can find them: fixed slots, each
// a path buffer and an atomic state, so that the handler touches only lock-free atomics,
// unlink() and _exit() (async-signal-safe).
// The states lie side by side and the paths apart: a process that writes a few files
// touches one page of states and a path page per temporary, not the whole megabyte
// (interleaved, the 256 states dirtied a page each: 1 MB more resident at start).
constexpr std::size_t slot_count = 256;
constexpr std::size_t path_capacity = 4096;
std::atomic<int> slot_used[slot_count];
char slot_path[slot_count][path_capacity];
static_assert(std::atomic<int>::is_always_lock_free);

// 0 idle, 1 a set is being renamed, 2 the process is ending on a signal.
std::atomic<int> phase{0};
std::atomic<int> pending_signal{0};

[[noreturn]] void remove_temporaries_and_exit(int sig) {
    for (std::size_t i = 0; i < slot_count; ++i)
        if (slot_used[i].load() == 1) ::unlink(slot_path[i]);
    ::_exit(128 + sig);
}

extern "C" void on_interrupt(int sig) {
    pending_signal.store(sig);
    int idle = 0;
    if (phase.compare_exchange_strong(idle, 2)) remove_temporaries_and_exit(sig);
    // A set is being renamed: it ends the process after its last rename.
}

// A registered temporary: created from its template in its slot, so that a signal at any
// moment finds it; unregistered (and removed unless committed) on destruction.
class Temporary {
public:
    explicit Temporary(const std::string& target) : target_(target) {
        const std::filesystem::path t(target);
        const std::filesystem::path dir = t.has_parent_path() ? t.parent_path() : ".";
        const std::string name =
            (dir / fmt::format(".{}.tmp-XXXXXX", t.filename().string())).string();
        for (std::size_t i = 0; i < slot_count; ++i) {
            int free = 0;
            if (name.size() < path_capacity && slot_used[i].compare_exchange_strong(free, 3)) {
                std::memcpy(slot_path[i], name.c_str(), name.size() + 1);
                slot_used[i].store(1);  // from here a handler removes whatever it names
                slot_ = i;
                break;
            }
        }
        if (slot_ != no_slot) {
            fd_ = ::mkstemp(slot_path[slot_]);
            path_ = slot_path[slot_];
        } else {  // more temporaries than slots at once: written unregistered
            path_ = name;
            fd_ = ::mkstemp(path_.data());
        }
        if (fd_ < 0) {
            const int err = errno;
            release();
            fail(target, "cannot create a temporary file", err);
        }
    }
    ~Temporary() {
        if (fd_ >= 0) ::close(fd_);
        if (!committed_) ::unlink(path_.c_str());
        release();
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;

    void write(std::string_view bytes) {
        const bool written = write_all(fd_, bytes) && ::fsync(fd_) == 0;
        const int write_errno = errno;
        // mkstemp makes the file 0600; output files are rw-r--r-- (reading the umask
        // would mean changing it, which races with other threads).
        ::fchmod(fd_, 0644);
        const int closed = ::close(fd_);
        fd_ = -1;
        if (closed != 0 || !written) fail(target_, "cannot write", written ? errno : write_errno);
    }
    // Renames into place; false (with errno) when that fails.
    bool commit() {
        if (std::rename(path_.c_str(), target_.c_str()) != 0) return false;
        committed_ = true;
        return true;
    }
    const std::string& target() const { return target_; }

private:
    void release() {
        if (slot_ != no_slot) slot_used[slot_].store(0);
        slot_ = no_slot;
    }
    std::string target_, path_;
    static constexpr std::size_t no_slot = slot_count;
    std::size_t slot_ = no_slot;
    int fd_ = -1;
    bool committed_ = false;
};

// Signals wait while a set is renamed; one that came meanwhile ends the process after.
class RenamePhase {
public:
    RenamePhase() {
        int idle = 0;
        while (!phase.compare_exchange_strong(idle, 1)) {
            idle = 0;
            ::pause();  // a handler is ending the process
        }
    }
    ~RenamePhase() {
        phase.store(0);
        if (const int sig = pending_signal.load(); sig != 0) {
            int idle = 0;
            if (phase.compare_exchange_strong(idle, 2)) remove_temporaries_and_exit(sig);
            for (;;) ::pause();
        }
    }
    RenamePhase(const RenamePhase&) = delete;
    RenamePhase& operator=(const RenamePhase&) = delete;
};

bool is_stale_temporary(std::string_view name) {
    constexpr std::string_view marker = ".tmp-";
    if (name.size() < 1 + 1 + marker.size() + 6 || name[0] != '.') return false;
    const std::string_view tail = name.substr(name.size() - 6 - marker.size());
    if (tail.substr(0, marker.size()) != marker) return false;
    for (const char c : tail.substr(marker.size()))
        if (!std::isalnum(static_cast<unsigned char>(c))) return false;
    return true;
}

}  // namespace

void write_files_atomic(const std::vector<FileBytes>& files) {
    std::vector<std::unique_ptr<Temporary>> temps;
    for (const FileBytes& f : files) {
        temps.push_back(std::make_unique<Temporary>(f.path));
        temps.back()->write(f.bytes);
    }
    const RenamePhase renaming;
    for (auto& t : temps)
        if (!t->commit()) fail(t->target(), "cannot rename the temporary file into place", errno);
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
    write_files_atomic({{path, bytes}});
}

void install_interrupt_cleanup() {
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        // A signal ignored by the parent (nohup, a background job's SIGINT) stays ignored.
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &sa, nullptr);
    }
}

std::size_t remove_stale_temporaries(const std::string& dir) {
    std::size_t removed = 0;
    DIR* d = ::opendir(dir.c_str());
    if (d == nullptr) return 0;
    while (const dirent* e = ::readdir(d)) {
        if (!is_stale_temporary(e->d_name)) continue;
        struct stat st {};
        if (::fstatat(::dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
            S_ISREG(st.st_mode) && ::unlinkat(::dirfd(d), e->d_name, 0) == 0)
            ++removed;
    }
    ::closedir(d);
    return removed;
}

DirectoryLock::DirectoryLock(const std::string& dir) {
    fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) fail(dir, "cannot open the directory to lock it", errno);
    while (::flock(fd_, LOCK_EX) != 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        fail(dir, "cannot lock the directory", err);
    }
}

DirectoryLock::~DirectoryLock() {
    if (fd_ >= 0) ::close(fd_);
}

DirectoryLock::DirectoryLock(DirectoryLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

}  // namespace quartic::plot
