#include "plot/detail/gif_frame.hpp"

#include <algorithm>

namespace quartic::plot::detail {
namespace {

// c + bg · (255 − a) / 255 for one 8-bit channel of a premultiplied pixel.
std::uint32_t over(std::uint32_t c, std::uint32_t bg, std::uint32_t a) {
    return std::min<std::uint32_t>(255, c + (bg * (255 - a) + 127) / 255);
}

}  // namespace

void composite_opaque(const Raster& frame, std::uint32_t background,
                      std::vector<std::uint32_t>& out) {
    const std::size_t n = frame.pixels.size();
    out.resize(n);
    const std::uint32_t br = (background >> 16) & 0xff, bg = (background >> 8) & 0xff,
                        bb = background & 0xff;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t p = frame.pixels[i];
        const std::uint32_t a = p >> 24;
        if (a == 255) {
            out[i] = p & 0xffffff;
            continue;
        }
        out[i] = over((p >> 16) & 0xff, br, a) << 16 | over((p >> 8) & 0xff, bg, a) << 8 |
                 over(p & 0xff, bb, a);
    }
}

PixelRect changed_rect(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                       int width, int height) {
    int x0 = width, x1 = -1, y0 = height, y1 = -1;
    for (int y = 0; y < height; ++y) {
        const std::uint32_t* ra = a.data() + std::size_t(y) * width;
        const std::uint32_t* rb = b.data() + std::size_t(y) * width;
        int first = 0;
        while (first < width && ra[first] == rb[first]) ++first;
        if (first == width) continue;
        int last = width - 1;
        while (ra[last] == rb[last]) --last;
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
        y0 = std::min(y0, y);
        y1 = y;
    }
    if (y1 < 0) return {};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace quartic::plot::detail
