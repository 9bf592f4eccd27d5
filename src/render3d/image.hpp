// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A rendered image exactly as glReadPixels returns it: RGBA8, 4 bytes a pixel, rows
// BOTTOM-UP (row 0 is the bottom of the picture), no padding, straight (not
// premultiplied) alpha.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace quartic::render3d {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4

    // The pixel in column x and row y counted from the TOP (the usual image convention).
    std::array<std::uint8_t, 4> pixel(int x, int y_from_top) const {
        std::size_t i = (std::size_t(height - 1 - y_from_top) * width + x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
};

// Premultiplied RGBA8 pixels to straight ones in place: c -> round(255 c / a), 0 where
// a = 0. Exact and deterministic (integer arithmetic).
void unpremultiply(std::uint8_t* rgba, std::size_t pixel_count);

// Premultiplied RGBA8 pixels, rows bottom-up, to premultiplied 0xAARRGGBB words, rows top
// to bottom, in place (words holds them as bytes): each colour clamped to min(c, a). For
// every c and a that is round(round(255 c / a) a / 255), unpremultiply's colour premultiplied
// again (tested for every pair).
void rgba_to_argb32_rows(std::uint32_t* words, int width, int height);

}  // namespace quartic::render3d
