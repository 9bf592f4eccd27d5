// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Every byte the command writes goes through here (docs/design.md §3, Streams): data to
// stdout only once a command has computed everything, so a failure leaves stdout empty;
// diagnostics and progress to stderr, one whole line per call. A write that fails never
// throws from a diagnostic and never aborts: it is remembered, and main() turns it into
// exit status 1.
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "api/arguments.hpp"

namespace quartic::cli {

// Writes and flushes; throws api::OutputError (exit status 1) when that fails, and
// remembers it.
void write_stdout(std::string_view text);

// One line on stderr ('\n' added), written whole under a lock so that lines of several
// threads never interleave. Never throws; a failure is remembered.
void print_line(std::string_view line) noexcept;

// Each line of `text` ('\n'-separated) as print_line.
void print_lines(std::string_view text) noexcept;

template <class... Args>
void say(fmt::format_string<Args...> format, Args&&... args) noexcept {
    try {
        print_line(fmt::format(format, std::forward<Args>(args)...));
    } catch (...) {  // formatting ran out of memory: the line is lost, and remembered
        print_line("");
    }
}

// The status line of a progress bar (progress.hpp): `text` drawn over the previous one
// on the last line of a terminal's stderr, without '\n'; print_line clears it first, so a
// line said meanwhile never runs into the bar. An empty text clears it.
void print_status(std::string_view text) noexcept;

// Some write to stdout or stderr failed (help text included, once flushed).
bool output_failed() noexcept;
void note_output_failure() noexcept;

// Standard descriptors that are closed at start (`2>&-`) are reopened read-only on
// /dev/null: no file the command opens can take their place, and writes to them fail
// (and are remembered) instead of landing in an output file. SIGPIPE is ignored, so a
// closed pipe is a failed write too. Call first in main().
void guard_standard_streams() noexcept;

// One CSV line: the values with 17 significant digits (as the JSON numbers), then '\n';
// a NaN is an empty cell (a reference column that has ended, docs/design.md §3): check
// every other cell with api::detail::require_finite first.
void append_csv_row(std::string& out, std::span<const double> values);

}  // namespace quartic::cli
