// SPDX-License-Identifier: BSD-3-Clause
#include "cli/text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "api/arguments.hpp"

namespace quartic::cli {

namespace {

// std::from_chars takes no leading '+'; accept one in front of a digit or a point.
std::string_view drop_plus(std::string_view text) {
    if (text.size() > 1 && text[0] == '+' &&
        (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.'))
        text.remove_prefix(1);
    return text;
}

[[noreturn]] void refuse(std::string_view flag, std::string_view expected, std::string_view text,
                         std::string_view why = "") {
    throw api::UsageError(fmt::format("{}: expected {}, got '{}'{}", flag, expected, text, why));
}

}  // namespace

double read_finite(std::string_view flag, std::string_view text, std::string_view expected) {
    const bool plain = expected.empty();
    if (plain) expected = "a finite number";
    const std::string_view digits = drop_plus(text);
    double x = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
    if (ec == std::errc::result_out_of_range && plain)
        refuse(flag, expected, text, " (out of the range of a double)");
    if (ec != std::errc() || end != digits.data() + digits.size()) refuse(flag, expected, text);
    if (!std::isfinite(x)) refuse(flag, expected, text);
    return x;
}

std::vector<double> read_list(std::string_view flag, std::string_view text) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string_view item = text.substr(start, comma - start);
        if (item.empty())
            refuse(flag, "comma-separated finite numbers", text,
                   fmt::format(" (item {} is empty)", values.size() + 1));
        values.push_back(read_finite(flag, item));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return values;
}

long long read_integer(std::string_view flag, std::string_view text, std::string_view expected) {
    const std::string_view digits = drop_plus(text);
    long long n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc() || end != digits.data() + digits.size())
        refuse(flag, expected.empty() ? "an integer" : expected, text);
    return n;
}

std::vector<std::string> read_items(std::string_view, std::string_view text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        items.emplace_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return items;
}

}  // namespace quartic::cli
