#pragma once
// Atomic file output: a reader never sees a half-written figure or report, a set of files
// appears together, and an interrupted run leaves no temporary behind (docs/design.md §3).
#include <string>
#include <string_view>
#include <vector>

namespace quartic::plot {

// Writes `bytes` to a temporary file in the directory of `path`, flushes it, and renames
// it over `path`. Throws Error (with the path and the system's reason) on failure, and
// leaves no temporary file behind.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Several files written as a set: every one goes to its temporary first (named
// ".NAME.ext.tmp-XXXXXX" beside its target), then all are renamed into place with
// SIGINT/SIGTERM/SIGHUP held off until the last rename. Throws Error on failure, having
// removed every temporary (targets already renamed stay: a rename fails only when the
// directory itself goes wrong).
struct FileBytes {
    std::string path;
    std::string_view bytes;
};
void write_files_atomic(const std::vector<FileBytes>& files);

// SIGINT, SIGTERM and SIGHUP remove the temporaries being written and end the process
// with 128 + the signal's number (130, 143, 129); a signal that arrives while a set is
// being renamed takes effect after its last rename. Call once, before any thread starts.
void install_interrupt_cleanup();

// Removes the leftovers of a killed run in `dir`: regular files named
// ".NAME.tmp-XXXXXX" (the temporaries of write_file_atomic). Call it holding the
// directory's lock; returns how many were removed.
std::size_t remove_stale_temporaries(const std::string& dir);

// An exclusive flock on a directory (created beforehand), held for the object's life:
// two runs writing into one directory take turns, so their sets never mix.
class DirectoryLock {
public:
    explicit DirectoryLock(const std::string& dir);  // blocks; throws Error when it cannot
    ~DirectoryLock();
    DirectoryLock(DirectoryLock&& other) noexcept;
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;
    DirectoryLock& operator=(DirectoryLock&&) = delete;

private:
    int fd_ = -1;
};

}  // namespace quartic::plot
