#pragma once
// Data goes to stdout only once a command has computed everything, so a failure leaves
// stdout empty; diagnostics go to stderr.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace quartic::cli {

// stdout could not be written: exit status 1.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writes and flushes; throws OutputError when that fails.
void write_stdout(std::string_view text);

// A computed row must be finite: a NaN or infinity there is an internal failure
// (std::runtime_error naming the column of `header` and the time), never data.
void require_finite(std::span<const double> row, std::string_view header);

// One CSV line: the values with 17 significant digits (as the JSON numbers), then '\n'.
void append_csv_row(std::string& out, std::span<const double> values);

}  // namespace quartic::cli
