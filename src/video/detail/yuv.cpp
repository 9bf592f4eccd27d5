// SPDX-License-Identifier: BSD-3-Clause
#include "video/detail/yuv.hpp"

#include <algorithm>

namespace quartic::video::detail {
namespace {

// BT.709 (ITU-R BT.709-6 §3: Kr = 0.2126, Kb = 0.0722), scaled to limited range
// (219 / 255 for luma, 224 / 255 for chroma), in 16.16 fixed point.
constexpr double Kr = 0.2126, Kb = 0.0722, Kg = 1 - Kr - Kb;
constexpr int fixed(double c) { return int(c * 65536 + (c < 0 ? -0.5 : 0.5)); }
constexpr int YR = fixed(219 / 255. * Kr), YG = fixed(219 / 255. * Kg), YB = fixed(219 / 255. * Kb);
constexpr int UR = fixed(-224 / 255. * Kr / (2 * (1 - Kb))),
              UG = fixed(-224 / 255. * Kg / (2 * (1 - Kb))), UB = fixed(224 / 255. * 0.5);
constexpr int VR = fixed(224 / 255. * 0.5), VG = fixed(-224 / 255. * Kg / (2 * (1 - Kr))),
              VB = fixed(-224 / 255. * Kb / (2 * (1 - Kr)));
constexpr int half = 1 << 15;

struct Rgb {
    int r, g, b;
};

// The opaque colour of a premultiplied pixel over the background.
inline Rgb opaque(std::uint32_t p, const Rgb& bg) {
    const int a = int(p >> 24);
    const int r = int((p >> 16) & 0xff), g = int((p >> 8) & 0xff), b = int(p & 0xff);
    if (a == 255) return {r, g, b};
    auto over = [a](int c, int k) { return std::min(255, c + (k * (255 - a) + 127) / 255); };
    return {over(r, bg.r), over(g, bg.g), over(b, bg.b)};
}

inline std::uint8_t luma(const Rgb& c) {
    return std::uint8_t(16 + ((YR * c.r + YG * c.g + YB * c.b + half) >> 16));
}

}  // namespace

void argb_to_yuv420(const std::uint32_t* argb, std::ptrdiff_t stride, int width, int height,
                    std::uint32_t background, const YuvPlanes& out) {
    const Rgb bg{int(background >> 16) & 0xff, int(background >> 8) & 0xff, int(background) & 0xff};
    for (int y = 0; y < height; y += 2) {
        const auto* row0 = reinterpret_cast<const std::uint32_t*>(
            reinterpret_cast<const std::uint8_t*>(argb) + stride * y);
        const auto* row1 = reinterpret_cast<const std::uint32_t*>(
            reinterpret_cast<const std::uint8_t*>(row0) + stride);
        std::uint8_t* y0 = out.y + std::ptrdiff_t(out.y_stride) * y;
        std::uint8_t* y1 = y0 + out.y_stride;
        std::uint8_t* u = out.u + std::ptrdiff_t(out.u_stride) * (y / 2);
        std::uint8_t* v = out.v + std::ptrdiff_t(out.v_stride) * (y / 2);
        for (int x = 0; x < width; x += 2) {
            const Rgb a = opaque(row0[x], bg), b = opaque(row0[x + 1], bg), c = opaque(row1[x], bg),
                      d = opaque(row1[x + 1], bg);
            y0[x] = luma(a);
            y0[x + 1] = luma(b);
            y1[x] = luma(c);
            y1[x + 1] = luma(d);
            // Sums of four: the coefficients carry two more fractional bits.
            const int r = a.r + b.r + c.r + d.r, g = a.g + b.g + c.g + d.g,
                      bl = a.b + b.b + c.b + d.b;
            u[x / 2] = std::uint8_t(128 + ((UR * r + UG * g + UB * bl + (half << 2)) >> 18));
            v[x / 2] = std::uint8_t(128 + ((VR * r + VG * g + VB * bl + (half << 2)) >> 18));
        }
    }
}

}  // namespace quartic::video::detail
