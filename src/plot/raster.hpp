// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A pixel image in Cairo's ARGB32 layout: one native-endian 32-bit word per pixel,
// alpha in the top byte, colour premultiplied by alpha, rows top to bottom with no
// padding (stride = 4 × width). The renderer draws into it; RasterImage artists carry
// one (e.g. an off-screen 3D view, raster_from_gl_rgba below); encode_png writes one.
#include <cstdint>
#include <span>
#include <vector>

namespace quartic::plot {

struct Raster {
    int width = 0;
    int height = 0;
    std::vector<std::uint32_t> pixels;  // width × height

    Raster() = default;
    // The storage is asked for huge pages and mapped whole before its first touch (a
    // figure at 150 dpi is a few MB: a fault per 4 KiB page costs more than drawing it).
    Raster(int w, int h, std::uint32_t fill = 0);
    // The same in `storage` (a raster's pixels given back), reused where it holds w × h.
    Raster(int w, int h, std::vector<std::uint32_t>&& storage, std::uint32_t fill = 0);

    std::uint32_t at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
    std::uint32_t& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    int stride() const { return 4 * width; }
};

// A Raster from pixels as OpenGL reads them back (glReadPixels with GL_RGBA and
// GL_UNSIGNED_BYTE, an OSMesa buffer in OSMESA_RGBA): 4 bytes a pixel R, G, B, A with
// straight alpha, rows bottom to top, tightly packed (rgba.size() = 4 × width × height).
// Colours are premultiplied rounding to nearest, as Cairo's PNG reader does. Throws Error
// for a negative size or a buffer of another length.
Raster raster_from_gl_rgba(std::span<const std::uint8_t> rgba, int width, int height);

// 0xAARRGGBB from 8-bit straight (unpremultiplied) channels.
constexpr std::uint32_t argb32(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
    return (std::uint32_t(a) << 24) | (std::uint32_t(r * a / 255) << 16) |
           (std::uint32_t(g * a / 255) << 8) | std::uint32_t(b * a / 255);
}

}  // namespace quartic::plot
