// SPDX-License-Identifier: BSD-3-Clause
#include "render3d/image.hpp"

#include <algorithm>
#include <memory>

namespace quartic::render3d {
namespace {

// straight[a][c] = min(255, round(255 c / a)), 0 for a = 0: one look-up per channel
// instead of a division (64 KiB, built on first use).
struct UnpremultiplyTable {
    std::uint8_t straight[256][256];
    UnpremultiplyTable() {
        for (unsigned a = 0; a < 256; ++a)
            for (unsigned c = 0; c < 256; ++c)
                straight[a][c] = a == 0 ? 0 : std::uint8_t(std::min(255u, (c * 255u + a / 2) / a));
    }
};

}  // namespace

void unpremultiply(std::uint8_t* p, std::size_t pixel_count) {
    static const auto table = std::make_unique<const UnpremultiplyTable>();
    for (std::size_t i = 0; i < pixel_count; ++i, p += 4) {
        unsigned a = p[3];
        // Opaque pixels and the background's transparent black (most of a view) stay.
        if (a == 255 || (a == 0 && (p[0] | p[1] | p[2]) == 0)) continue;
        const std::uint8_t* row = table->straight[a];
        p[0] = row[p[0]];
        p[1] = row[p[1]];
        p[2] = row[p[2]];
    }
}

namespace {

// A premultiplied RGBA8 pixel as 0xAARRGGBB, its colours kept within its alpha.
inline std::uint32_t argb32_word(const std::uint8_t* p) {
    const std::uint8_t a = p[3];
    return std::uint32_t(a) << 24 | std::uint32_t(std::min(p[0], a)) << 16 |
           std::uint32_t(std::min(p[1], a)) << 8 | std::min(p[2], a);
}

}  // namespace

void rgba_to_argb32_rows(std::uint32_t* words, int width, int height) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(words);
    const std::size_t w = std::size_t(width);
    // Rows top and bottom swap: each pixel of both is read before either is written.
    for (std::ptrdiff_t top = 0, bottom = height - 1; top <= bottom; ++top, --bottom) {
        std::uint32_t* up = words + std::size_t(top) * w;
        std::uint32_t* down = words + std::size_t(bottom) * w;
        const std::uint8_t* up_bytes = bytes + 4 * std::size_t(top) * w;
        const std::uint8_t* down_bytes = bytes + 4 * std::size_t(bottom) * w;
        for (std::size_t x = 0; x < w; ++x) {
            const std::uint32_t from_down = argb32_word(down_bytes + 4 * x);
            const std::uint32_t from_up = argb32_word(up_bytes + 4 * x);
            up[x] = from_down;
            down[x] = from_up;
        }
    }
}

}  // namespace quartic::render3d
