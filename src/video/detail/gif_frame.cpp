// SPDX-License-Identifier: BSD-3-Clause
#include "video/detail/gif_frame.hpp"

#include <algorithm>
#include <cstring>

namespace quartic::video::detail {
namespace {

// c + bg · (255 − a) / 255 for one 8-bit channel of a premultiplied pixel.
std::uint32_t over(std::uint32_t c, std::uint32_t bg, std::uint32_t a) {
    return std::min<std::uint32_t>(255, c + (bg * (255 - a) + 127) / 255);
}

}  // namespace

void composite_opaque(const Frame& frame, std::uint32_t background,
                      std::vector<std::uint32_t>& out) {
    out.resize(std::size_t(frame.width) * frame.height);
    const std::uint32_t br = (background >> 16) & 0xff, bg = (background >> 8) & 0xff,
                        bb = background & 0xff;
    std::uint32_t* to = out.data();
    for (int y = 0; y < frame.height; ++y) {
        const auto* row = reinterpret_cast<const std::uint32_t*>(
            reinterpret_cast<const unsigned char*>(frame.argb) + y * frame.stride);
        for (int x = 0; x < frame.width; ++x, ++to) {
            const std::uint32_t p = row[x];
            const std::uint32_t a = p >> 24;
            *to = a == 255 ? p & 0xffffff
                           : over((p >> 16) & 0xff, br, a) << 16 |
                                 over((p >> 8) & 0xff, bg, a) << 8 | over(p & 0xff, bb, a);
        }
    }
}

namespace {

// Where rows a and b of n pixels first differ, or n; 16 pixels at a time while they agree.
int first_difference(const std::uint32_t* a, const std::uint32_t* b, int n) {
    int i = 0;
    while (i + 16 <= n && std::memcmp(a + i, b + i, 16 * sizeof *a) == 0) i += 16;
    while (i < n && a[i] == b[i]) ++i;
    return i;
}

// Where they last differ, given that they do somewhere.
int last_difference(const std::uint32_t* a, const std::uint32_t* b, int n) {
    int end = n;
    while (end >= 16 && std::memcmp(a + end - 16, b + end - 16, 16 * sizeof *a) == 0) end -= 16;
    while (a[end - 1] == b[end - 1]) --end;
    return end - 1;
}

}  // namespace

PixelRect changed_rect(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                       int width, int height) {
    int x0 = width, x1 = -1, y0 = height, y1 = -1;
    for (int y = 0; y < height; ++y) {
        const std::uint32_t* ra = a.data() + std::size_t(y) * width;
        const std::uint32_t* rb = b.data() + std::size_t(y) * width;
        const int first = first_difference(ra, rb, width);
        if (first == width) continue;
        const int last = last_difference(ra, rb, width);
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
        y0 = std::min(y0, y);
        y1 = y;
    }
    if (y1 < 0) return {};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace quartic::video::detail
