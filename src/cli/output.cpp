#include "cli/output.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <iterator>

#include <fmt/format.h>

namespace quartic::cli {

void write_stdout(std::string_view text) {
    const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
    if (written != text.size() || std::fflush(stdout) != 0)
        throw OutputError("cannot write to standard output");
}

void require_finite(std::span<const double> row, std::string_view header) {
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (std::isfinite(row[i])) continue;
        std::string_view column = header;
        for (std::size_t c = 0; c < i; ++c) column.remove_prefix(column.find(',') + 1);
        column = column.substr(0, column.find(','));
        throw std::runtime_error(
            fmt::format("{} is {} at t = {}", column, row[i], row.empty() ? 0.0 : row[0]));
    }
}

void append_csv_row(std::string& out, std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += ',';
        fmt::format_to(std::back_inserter(out), "{:.17g}", values[i]);
    }
    out += '\n';
}

}  // namespace quartic::cli
