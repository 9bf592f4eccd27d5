#pragma once
// Runs the built quartic-report (QUARTIC_REPORT_BIN) with posix_spawn and captures its
// stdout, stderr and exit status separately.
#include <string>
#include <vector>

namespace quartic::cli::test {

struct Result {
    int status = -1;  // exit status; -N when killed by signal N
    std::string out;
    std::string err;
};

Result run(const std::vector<std::string>& args);

// The lines of a text ending in '\n' (an unterminated last line counts as one).
std::vector<std::string> lines(const std::string& text);

}  // namespace quartic::cli::test
