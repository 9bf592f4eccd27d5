// SPDX-License-Identifier: BSD-3-Clause
#include "plot/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <utility>

#include "plot/error.hpp"

namespace quartic::plot {
namespace {

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

[[noreturn]] void bad_colour(std::string_view text) {
    throw Error(
        fmt::format("plot::parse_color: bad colour \"{}\" (want #rrggbb, "
                    "#rrggbbaa, #rgb or a basic name)",
                    text));
}

Color parse_hex(std::string_view text) {
    std::string_view digits = text.substr(1);
    std::array<int, 4> channel{0, 0, 0, 255};
    const bool short_form = digits.size() == 3;
    if (!short_form && digits.size() != 6 && digits.size() != 8) bad_colour(text);
    const std::size_t width = short_form ? 1 : 2;
    for (std::size_t i = 0; i * width < digits.size(); ++i) {
        int value = 0;
        for (std::size_t j = 0; j < width; ++j) {
            const int d = hex_digit(digits[i * width + j]);
            if (d < 0) bad_colour(text);
            value = value * 16 + d;
        }
        channel[i] = short_form ? value * 17 : value;
    }
    return {channel[0] / 255.0, channel[1] / 255.0, channel[2] / 255.0, channel[3] / 255.0};
}

}  // namespace

Color parse_color(std::string_view text) {
    if (!text.empty() && text.front() == '#') return parse_hex(text);
    static constexpr std::array<std::pair<std::string_view, Color>, 11> names{{
        {"black", rgb(0x000000)},
        {"white", rgb(0xffffff)},
        {"gray", rgb(0x808080)},
        {"grey", rgb(0x808080)},
        {"red", rgb(0xd1352b)},
        {"green", rgb(0x2a9d3b)},
        {"blue", rgb(0x0b5fa5)},
        {"orange", rgb(0xe08a00)},
        {"purple", rgb(0x7b4fb0)},
        {"none", rgb(0x000000, 0.0)},
        {"transparent", rgb(0x000000, 0.0)},
    }};
    for (const auto& [name, colour] : names)
        if (name == text) return colour;
    bad_colour(text);
}

std::string to_hex(Color c) {
    auto byte = [](double v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
    };
    if (byte(c.a) == 255)
        return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
    return fmt::format("#{:02x}{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b), byte(c.a));
}

}  // namespace quartic::plot
