#pragma once
// The arguments of the commands as their callers give them (docs/design.md §3, "The
// command layer"): each one the text of a flag, read strictly here with std::from_chars,
// and the errors the commands throw. The command line and the Python module both fill an
// Arg with the value's text (CLI11's string; Python's str() of the keyword argument,
// which round-trips a float exactly), so both refuse a value with the same message:
//
//   Arg sigma{"--sigma", "2"};
//   parse_sign(sigma);  // throws UsageError("--sigma: expected -1, 0 or 1, got '2'")
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace quartic::api {

// A malformed argument or value, or a value outside the physics: exit status 2 (the
// command), ValueError (Python). The message is one line that starts with the flag.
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

// One argument: the flag it is given as and its text, nullopt when not given.
struct Arg {
    Arg(std::string name, std::optional<std::string> text = std::nullopt)
        : name(std::move(name)), text(std::move(text)) {}
    std::string name;  // "--sigma"
    std::optional<std::string> text;
    bool given() const { return text.has_value(); }
};

// A finite double: an optional sign, digits, optional fraction and exponent.
double parse_finite(std::string_view flag, std::string_view text);
double parse_finite(const Arg& arg);

// A comma-separated list of finite doubles, at least one.
std::vector<double> parse_list(std::string_view flag, std::string_view text);

// A list given as numbers rather than text (the Python module's arrays), refused as
// parse_list refuses its text: at least one item, each finite.
void check_list(std::string_view flag, const std::vector<double>& values);

// A decimal integer (no fraction, no exponent).
long long parse_integer(std::string_view flag, std::string_view text);

// σ or γ of the backbone: -1, 0 or +1 (eq:quartic_backbone).
int parse_sign(const Arg& arg);

}  // namespace quartic::api
