// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Diagnostics for bad input files: every message reads
//   FILE:LINE:COL: error: <what was expected>, got <what was found>
// (without :LINE:COL when no position exists). A file's diagnostics are collected up to
// a cap and thrown together as one InputError, which the command line maps to exit 2.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace quartic::report {

// A place in a text file, 1-based; line 0 means "no position" (the whole file).
struct Position {
    int line = 0;
    int column = 0;
    bool known() const { return line > 0; }
    friend bool operator==(Position, Position) = default;
};

struct Diagnostic {
    std::string file;
    Position position;
    std::string message;  // "expected ..., got ..."
    // "FILE:LINE:COL: error: MESSAGE", or "FILE: error: MESSAGE" without a position.
    std::string to_string() const;
};

// The diagnostics of one file, in the order found, at most `cap` of them; one more
// entry then says that the rest were not reported.
class Diagnostics {
public:
    explicit Diagnostics(std::string file, std::size_t cap = 20);

    void error(Position at, std::string message);
    void error(std::string message) { error(Position{}, std::move(message)); }

    const std::string& file() const { return file_; }
    const std::vector<Diagnostic>& list() const { return list_; }
    bool empty() const { return list_.empty(); }
    // The cap was reached: further errors are dropped.
    bool full() const { return full_; }

    // Orders the diagnostics by position (those without one first), keeping the
    // note about dropped errors last.
    void sort_by_position();

    // Throws InputError carrying every diagnostic, if there is any.
    void throw_if_any() const;

private:
    std::string file_;
    std::size_t cap_;
    bool full_ = false;
    std::vector<Diagnostic> list_;
};

// Bad input: what() is every diagnostic, one per line.
class InputError : public std::runtime_error {
public:
    explicit InputError(std::vector<Diagnostic> diagnostics);
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

}  // namespace quartic::report
