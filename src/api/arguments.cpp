#include "api/arguments.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

namespace quartic::api {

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
    throw UsageError(fmt::format("{}: expected {}, got '{}'{}", flag, expected, text, why));
}

}  // namespace

double parse_finite(std::string_view flag, std::string_view text) {
    constexpr std::string_view expected = "a finite number";
    const std::string_view digits = drop_plus(text);
    double x = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
    if (ec == std::errc::result_out_of_range)
        refuse(flag, expected, text, " (out of the range of a double)");
    if (ec != std::errc() || end != digits.data() + digits.size()) refuse(flag, expected, text);
    if (!std::isfinite(x)) refuse(flag, expected, text);
    return x;
}

std::vector<double> parse_list(std::string_view flag, std::string_view text) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string_view item = text.substr(start, comma - start);
        if (item.empty())
            refuse(flag, "comma-separated finite numbers", text,
                   fmt::format(" (item {} is empty)", values.size() + 1));
        values.push_back(parse_finite(flag, item));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return values;
}

double parse_finite(const Arg& arg) { return parse_finite(arg.name, arg.text.value_or("")); }

void check_list(std::string_view flag, const std::vector<double>& values) {
    if (values.empty()) (void)parse_list(flag, "");  // refused as the empty text is
    for (const double x : values)
        if (!std::isfinite(x)) refuse(flag, "a finite number", fmt::format("{}", x));
}

long long parse_integer(std::string_view flag, std::string_view text) {
    const std::string_view digits = drop_plus(text);
    long long n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc() || end != digits.data() + digits.size()) refuse(flag, "an integer", text);
    return n;
}

int parse_sign(const Arg& arg) {
    constexpr std::string_view expected = "-1, 0 or 1";
    const std::string text = arg.text.value_or("");  // a copy: value_or returns one
    double x = 0;
    try {
        x = parse_finite(arg.name, text);
    } catch (const UsageError&) {
        refuse(arg.name, expected, text);
    }
    if (x != -1 && x != 0 && x != 1) refuse(arg.name, expected, text);
    return static_cast<int>(x);
}

}  // namespace quartic::api
