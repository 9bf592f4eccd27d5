#pragma once
// Strict reading of flag values. CLI11 hands every value over as text; these turn it
// into numbers with std::from_chars and refuse anything else (leading blanks, trailing
// junk, empty list items, NaN, infinities, values out of the range of a double), with
// a message that names the flag: "--epsilon: expected a finite number, got 'abc'".
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quartic::cli {

// A malformed flag or value, or a value outside the physics: exit status 2. The
// message is one line that starts with the flag it is about.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A finite double: an optional sign, digits, optional fraction and exponent.
double parse_finite(std::string_view flag, std::string_view text);

// A comma-separated list of finite doubles, at least one.
std::vector<double> parse_list(std::string_view flag, std::string_view text);

// A decimal integer (no fraction, no exponent).
long long parse_integer(std::string_view flag, std::string_view text);

// σ or γ of the backbone: -1, 0 or +1 (eq:quartic_backbone).
int parse_sign(std::string_view flag, std::string_view text);

}  // namespace quartic::cli
