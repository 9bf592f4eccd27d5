// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Frame preparation for the GIF encoder: compositing onto an opaque background and
// finding what changed since the previous frame.
#include <cstdint>
#include <vector>

#include "video/animation.hpp"

namespace quartic::video::detail {

struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width == 0 || height == 0; }
};

// Each pixel of frame as opaque 0x00RRGGBB: premultiplied colour plus the background's
// share (255 - alpha) / 255, rounded to nearest. out is resized to width × height.
void composite_opaque(const Frame& frame, std::uint32_t background,
                      std::vector<std::uint32_t>& out);

// The smallest rectangle holding every pixel where a and b (both width × height) differ;
// empty when they are equal.
PixelRect changed_rect(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                       int width, int height);

}  // namespace quartic::video::detail
