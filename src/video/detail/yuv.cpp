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

// The luma of an opaque pixel, as luma(opaque(p, bg)).
inline std::uint8_t opaque_luma(std::uint32_t p) {
    return std::uint8_t(
        16 +
        ((YR * int(p >> 16 & 0xff) + YG * int(p >> 8 & 0xff) + YB * int(p & 0xff) + half) >> 16));
}

// Cb and Cr of four colours' sums (the coefficients carry two more fractional bits).
inline void chroma(int r, int g, int b, std::uint8_t& u, std::uint8_t& v) {
    u = std::uint8_t(128 + ((UR * r + UG * g + UB * b + (half << 2)) >> 18));
    v = std::uint8_t(128 + ((VR * r + VG * g + VB * b + (half << 2)) >> 18));
}

bool all_opaque(const std::uint32_t* row0, const std::uint32_t* row1, int width) {
    std::uint32_t alpha = 0xff000000u;
    for (int x = 0; x < width; ++x) alpha &= row0[x] & row1[x];
    return alpha == 0xff000000u;
}

// On x86-64 also compiled for AVX2, chosen when the processor has it (8 lanes of 32-bit
// products instead of 4): integer arithmetic, so both give the same bytes
// (docs/design.md §4). Other processors build the one version: multiversioning is x86's.
#if defined(__x86_64__)
#define QUARTIC_AVX2_CLONE [[gnu::target_clones("avx2", "default")]]
#else
#define QUARTIC_AVX2_CLONE
#endif

// Rows row0 and row1 when every pixel is opaque (most rows of a plot): the arithmetic of
// the general case without compositing, in loops the compiler vectorizes.
QUARTIC_AVX2_CLONE void opaque_rows(const std::uint32_t* __restrict row0,
                                    const std::uint32_t* __restrict row1, int width,
                                    std::uint8_t* __restrict y0, std::uint8_t* __restrict y1,
                                    std::uint8_t* __restrict u, std::uint8_t* __restrict v) {
    for (int x = 0; x < width; ++x) y0[x] = opaque_luma(row0[x]);
    for (int x = 0; x < width; ++x) y1[x] = opaque_luma(row1[x]);
    auto sum = [&](int x, int shift) {
        return int(row0[x] >> shift & 0xff) + int(row0[x + 1] >> shift & 0xff) +
               int(row1[x] >> shift & 0xff) + int(row1[x + 1] >> shift & 0xff);
    };
    for (int x = 0; x < width; x += 2) chroma(sum(x, 16), sum(x, 8), sum(x, 0), u[x / 2], v[x / 2]);
}

void mixed_rows(const std::uint32_t* row0, const std::uint32_t* row1, int width, const Rgb& bg,
                std::uint8_t* y0, std::uint8_t* y1, std::uint8_t* u, std::uint8_t* v) {
    for (int x = 0; x < width; x += 2) {
        const Rgb a = opaque(row0[x], bg), b = opaque(row0[x + 1], bg), c = opaque(row1[x], bg),
                  d = opaque(row1[x + 1], bg);
        y0[x] = luma(a);
        y0[x + 1] = luma(b);
        y1[x] = luma(c);
        y1[x + 1] = luma(d);
        chroma(a.r + b.r + c.r + d.r, a.g + b.g + c.g + d.g, a.b + b.b + c.b + d.b, u[x / 2],
               v[x / 2]);
    }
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
        if (all_opaque(row0, row1, width))
            opaque_rows(row0, row1, width, y0, y1, u, v);
        else
            mixed_rows(row0, row1, width, bg, y0, y1, u, v);
    }
}

}  // namespace quartic::video::detail
