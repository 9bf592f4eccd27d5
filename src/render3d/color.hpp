// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Colours of the 3D layer: straight (not premultiplied) channels in [0, 1].
namespace quartic::render3d {

struct Rgb {
    double r = 1, g = 1, b = 1;
    bool operator==(const Rgb&) const = default;
};

struct Rgba {
    double r = 0, g = 0, b = 0, a = 1;
    bool operator==(const Rgba&) const = default;
};

// 0xrrggbb as a colour, opaque unless alpha is given.
constexpr Rgba rgba(unsigned hex, double alpha = 1.0) {
    return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, alpha};
}

inline constexpr Rgba transparent{0, 0, 0, 0};

}  // namespace quartic::render3d
