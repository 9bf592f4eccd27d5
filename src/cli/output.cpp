// SPDX-License-Identifier: BSD-3-Clause
#include "cli/output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "io/descriptor.hpp"

namespace quartic::cli {

namespace {

std::atomic<bool> failed{false};
std::mutex stderr_mutex;
bool status_shown = false;  // under stderr_mutex

}  // namespace

void note_output_failure() noexcept { failed.store(true); }
bool output_failed() noexcept { return failed.load(); }

void write_stdout(std::string_view text) {
    const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
    if (written != text.size() || std::fflush(stdout) != 0) {
        note_output_failure();
        throw api::OutputError("cannot write to standard output");
    }
}

void print_line(std::string_view line) noexcept {
    try {
        std::string text(line);
        text += '\n';
        const std::lock_guard lock(stderr_mutex);
        if (status_shown) text.insert(0, "\r\033[K");  // clear the bar, then the line
        status_shown = false;
        // write(2) itself, not stdio's buffer: a failure is seen at once, nothing is left
        // to flush at exit.
        if (!io::write_all(STDERR_FILENO, text)) note_output_failure();
    } catch (...) {
        note_output_failure();
    }
}

void print_lines(std::string_view text) noexcept {
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        print_line(text.substr(0, end));
        text.remove_prefix(std::min(end + 1, text.size()));
    }
}

void print_status(std::string_view line) noexcept {
    try {
        // Carriage return, the text, erase to the end of the line (ECMA-48 EL).
        std::string text = "\r";
        text += line;
        text += "\033[K";
        const std::lock_guard lock(stderr_mutex);
        status_shown = !line.empty();
        if (!io::write_all(STDERR_FILENO, text)) note_output_failure();
    } catch (...) {
        note_output_failure();
    }
}

void guard_standard_streams() noexcept {
    for (int fd = 0; fd <= 2; ++fd) {
        if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
        const int null = ::open("/dev/null", O_RDONLY);
        if (null >= 0 && null != fd) {
            ::dup2(null, fd);
            ::close(null);
        }
    }
    // A closed pipe is reported as EPIPE by the write itself (exit 1), not by a signal.
    (void)::signal(SIGPIPE, SIG_IGN);
}

void append_csv_row(std::string& out, std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += ',';
        if (std::isnan(values[i])) continue;  // an empty cell
        fmt::format_to(std::back_inserter(out), "{:.17g}", values[i]);
    }
    out += '\n';
}

}  // namespace quartic::cli
