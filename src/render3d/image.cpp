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

}  // namespace quartic::render3d
