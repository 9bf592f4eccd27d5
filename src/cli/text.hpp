// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The flags' text read strictly into the values of the command layer (docs/design.md §3,
// "Flag rules"): std::from_chars, no blanks, junk, NaN, infinities or overflow. A text
// that does not read throws api::UsageError naming the flag and quoting the text:
//
//   read_finite("--epsilon", "abc");  // "--epsilon: expected a finite number, got 'abc'"
//   read_finite("--sigma", "x", "-1, 0 or 1");  // "--sigma: expected -1, 0 or 1, got 'x'"
#include <string>
#include <string_view>
#include <vector>

namespace quartic::cli {

// A finite double: an optional sign, digits, optional fraction and exponent. A text that
// does not read is refused as `expected` ("a finite number" when empty, then saying when
// the number is out of the range of a double).
double read_finite(std::string_view flag, std::string_view text, std::string_view expected = {});

// A comma-separated list of finite doubles, at least one.
std::vector<double> read_list(std::string_view flag, std::string_view text);

// A decimal integer (no fraction, no exponent), refused as `expected` ("an integer" when
// empty).
long long read_integer(std::string_view flag, std::string_view text,
                       std::string_view expected = {});

// The comma-separated items of a list of names, empty ones kept ("png,,pdf" has three).
std::vector<std::string> read_items(std::string_view flag, std::string_view text);

}  // namespace quartic::cli
