// SPDX-License-Identifier: BSD-3-Clause
#include "plot/raster.hpp"

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <fmt/format.h>

#include "plot/error.hpp"

namespace quartic::plot {
namespace {

// [p, p + bytes) made ready before its first touch: madvise(MADV_HUGEPAGE) on its
// 2 MiB-aligned part (transparent huge pages where the kernel offers them on request),
// then MADV_POPULATE_WRITE on its whole pages (Linux 5.14: every page mapped in one call
// rather than one fault each, which in a virtual machine costs more than the drawing).
// Hints only, ignored where they fail.
void prepare_pages(void* p, std::size_t bytes) {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t huge = std::uintptr_t{1} << 21;
    const std::uintptr_t begin = (at + huge - 1) & ~(huge - 1);
    const std::uintptr_t end = (at + bytes) & ~(huge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
#ifdef MADV_POPULATE_WRITE
    constexpr std::uintptr_t page = 4096;
    const std::uintptr_t first = (at + page - 1) & ~(page - 1);
    const std::uintptr_t last = (at + bytes) & ~(page - 1);
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#endif
    (void)at;
    (void)bytes;
}

// Storage for n pixels, reserved and its pages prepared, none written yet.
std::vector<std::uint32_t> fresh_storage(std::size_t n) {
    std::vector<std::uint32_t> v;
    v.reserve(n);
    prepare_pages(v.data(), n * sizeof(std::uint32_t));
    return v;
}

// round(c · a / 255) (a·c/255 is never halfway: 255 is odd).
std::uint32_t premultiply(std::uint32_t c, std::uint32_t a) { return (c * a + 127) / 255; }

}  // namespace

Raster::Raster(int w, int h, std::uint32_t fill) : Raster(w, h, {}, fill) {}

Raster::Raster(int w, int h, std::vector<std::uint32_t>&& storage, std::uint32_t fill)
    : width(w), height(h), pixels(std::move(storage)) {
    const std::size_t n = std::size_t(w) * std::size_t(h);
    if (pixels.capacity() < n) {
        pixels = {};  // freed before the new storage is taken
        pixels = fresh_storage(n);
    }
    pixels.assign(n, fill);
}

Raster raster_from_gl_rgba(std::span<const std::uint8_t> rgba, int width, int height) {
    if (width < 0 || height < 0 || rgba.size() != 4 * std::size_t(width) * std::size_t(height))
        throw Error(fmt::format("plot::raster_from_gl_rgba: {} bytes for {}x{} pixels", rgba.size(),
                                width, height));
    // Filled pixel by pixel in order, never zeroed first.
    Raster r;
    r.width = width;
    r.height = height;
    r.pixels = fresh_storage(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* src =
            rgba.data() + 4 * std::size_t(height - 1 - y) * std::size_t(width);
        for (int x = 0; x < width; ++x, src += 4) {
            const std::uint32_t a = src[3];
            const std::uint32_t rgb =
                a == 255 ? (std::uint32_t(src[0]) << 16) | (std::uint32_t(src[1]) << 8) | src[2]
                         : (premultiply(src[0], a) << 16) | (premultiply(src[1], a) << 8) |
                               premultiply(src[2], a);
            r.pixels.push_back((a << 24) | rgb);
        }
    }
    return r;
}

}  // namespace quartic::plot
