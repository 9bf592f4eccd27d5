#include "cli/output.hpp"

#include <cstdio>
#include <iterator>

#include <fmt/format.h>

namespace quartic::cli {

void write_stdout(std::string_view text) {
    const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
    if (written != text.size() || std::fflush(stdout) != 0)
        throw OutputError("cannot write to standard output");
}

void append_csv_row(std::string& out, std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += ',';
        fmt::format_to(std::back_inserter(out), "{:.17g}", values[i]);
    }
    out += '\n';
}

}  // namespace quartic::cli
