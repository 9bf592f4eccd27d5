#include "plot/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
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

}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
    const std::filesystem::path target(path);
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
    std::string tmp = (dir / fmt::format(".{}.tmp-XXXXXX", target.filename().string())).string();
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) fail(path, "cannot create a temporary file", errno);
    const bool written = write_all(fd, bytes) && ::fsync(fd) == 0;
    const int write_errno = errno;
    // mkstemp makes the file 0600; output files are rw-r--r-- (reading the umask would
    // mean changing it, which races with other threads).
    ::fchmod(fd, 0644);
    if (::close(fd) != 0 || !written) {
        ::unlink(tmp.c_str());
        fail(path, "cannot write", written ? errno : write_errno);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        fail(path, "cannot rename the temporary file into place", err);
    }
}

}  // namespace quartic::plot
