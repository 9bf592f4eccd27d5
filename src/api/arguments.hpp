// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The arguments of the commands as their callers give them (docs/design.md §3, "The
// command layer"): typed values, each with the name its messages start with, and the
// errors the commands throw. The command line reads its flags' text into these values
// (src/cli) and names them by the flag ("--sigma"); the Python module casts its keyword
// arguments and names them by the keyword ("sigma"). The api checks the values, so both
// refuse the same ones, each in its own names:
//
//   Param<double> sigma{"sigma", 2.0};
//   (void)sign(sigma);  // throws UsageError("sigma: expected -1, 0 or 1, got 2")
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quartic::api {

// A malformed argument or value, or a value outside the physics: exit status 2 (the
// command), ValueError (Python). The message is one line that starts with the name of
// the argument.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Diagnostics of experiment files, one per line, each naming FILE:LINE:COL: exit status 2.
class InputProblems : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An output that cannot be written (a directory that cannot be made, stdout closed):
// exit status 1.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One argument: the name messages give it ("--epsilon" or "epsilon"), its value,
// nullopt when not given, and, from the command line, the text it was read from, which
// messages quote as typed ('1e-3'); without it they show the value (0.001).
template <class T>
struct Param {
    std::string name;
    std::optional<T> value = std::nullopt;
    std::optional<std::string> text = std::nullopt;
    bool given() const { return value.has_value(); }
    const T& operator*() const { return *value; }
    const T* operator->() const { return &*value; }
};

// The value of a given argument as messages show it: its text in quotes, else the value
// ("0.5", "[1, 2, 3]", "['png', 'pdf']").
std::string shown(const Param<double>& p);
std::string shown(const Param<long long>& p);
std::string shown(const Param<std::vector<double>>& p);
std::string shown(const Param<std::vector<std::string>>& p);

// "--t-end T" on the command line, "t_end=T" in Python: how a message asks for an
// argument (command-line names start with '-', keywords never do), with the keyword's own
// placeholder when it differs ("[T1, T2, ...]" for "T1,T2,...").
std::string with_value(std::string_view name, std::string_view placeholder,
                       std::string_view keyword_placeholder = {});

// The value of a given double argument, refused unless finite.
double finite(const Param<double>& p);

// The relative size below which harmonics are dropped (params, pendulum): in (0, 1),
// 1e-16 when not given.
double read_tol(const Param<double>& tol);

// The values of a given list, refused unless there is at least one and each is finite.
const std::vector<double>& finite_list(const Param<std::vector<double>>& p);

// σ or γ of the backbone: -1, 0 or +1 (eq:quartic_backbone).
int sign(const Param<double>& p);

}  // namespace quartic::api
