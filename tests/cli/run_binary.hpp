// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs the built quartic-report (QUARTIC_REPORT_BIN) with posix_spawn and captures its
// stdout, stderr and exit status separately, and what it cost (wait4).
#include <string>
#include <vector>

namespace quartic::cli::test {

struct Result {
    int status = -1;  // exit status; -N when killed by signal N
    std::string out;
    std::string err;
    long peak_rss_kb = 0;    // the child's largest resident set (getrusage's ru_maxrss)
    double cpu_seconds = 0;  // its user and system time
};

// With `stdout_path`, stdout goes to that file instead (Result::out stays empty); stdin is
// `stdin_path` (default /dev/null).
Result run(const std::vector<std::string>& args, const std::string& stdout_path = "",
           const std::string& stdin_path = "/dev/null");

// Starts quartic-report with stdout and stderr on /dev/null and returns at once: its pid,
// for waitpid. Throws std::system_error when it cannot start.
int spawn_quiet(const std::vector<std::string>& args);

// The lines of a text ending in '\n' (an unterminated last line counts as one).
std::vector<std::string> lines(const std::string& text);

// stderr without the layout check's lines (`FILE: panel P: ...`, `FILE: figure: ...`),
// for tests about something else: a figure drawn at an extreme is still written when its
// layout has a fault (docs/design.md §3, "The layout check").
std::string without_layout_warnings(const std::string& err);

}  // namespace quartic::cli::test
