// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A palette of at most 256 colours for one GIF frame.
#include <cstdint>
#include <vector>

#include "video/detail/gif_frame.hpp"

namespace quartic::video::detail {

struct IndexedImage {
    std::vector<std::uint8_t> indices;   // rect.width × rect.height, rows top to bottom
    std::vector<std::uint32_t> palette;  // 0x00RRGGBB, 1..256 entries
};

// The rectangle rect of rgb (opaque 0x00RRGGBB, rows of `width`) in at most 256 colours.
// Colours are binned at 5 bits a channel (32768 bins, with counts and exact sums). At most
// 256 occupied bins: one entry each, so a plot's flat colours come out exact. Otherwise a
// median cut over the bins (Heckbert 1982), splitting the box with the largest pixel count
// × longest side at its weighted median, then each bin goes to the entry nearest its mean
// (not merely its box's), and finally every entry becomes the exact mean of its pixels.
// Not giflib's GifQuantizeBuffer: on a 960x540 two-way gradient it took 117 ms a frame,
// with a mean error of 13 levels a channel (its boxes keep only 5-bit corners).
IndexedImage quantize(const std::vector<std::uint32_t>& rgb, int width, PixelRect rect);

}  // namespace quartic::video::detail
