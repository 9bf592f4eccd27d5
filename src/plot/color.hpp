// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Colours: straight (not premultiplied) RGBA in [0, 1].
#include <cstdint>
#include <string>
#include <string_view>

namespace quartic::plot {

struct Color {
    double r = 0, g = 0, b = 0, a = 1;
    bool operator==(const Color&) const = default;
};

// rgb(0x1f77b4) is #1f77b4, opaque unless alpha is given.
constexpr Color rgb(std::uint32_t hex, double alpha = 1.0) {
    return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, alpha};
}

constexpr Color with_alpha(Color c, double alpha) {
    c.a = alpha;
    return c;
}

// Parses "#rgb", "#rrggbb", "#rrggbbaa" or one of the names black, white, gray/grey,
// red, green, blue, orange, purple, none (transparent). Throws Error otherwise.
Color parse_color(std::string_view text);

// "#rrggbb" when opaque, else "#rrggbbaa"; parse_color(to_hex(c)) == c for colours
// whose channels are multiples of 1/255.
std::string to_hex(Color c);

}  // namespace quartic::plot
