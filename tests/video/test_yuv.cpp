// SPDX-License-Identifier: BSD-3-Clause
// The conversion to yuv420p (detail/yuv.hpp) that the MP4 writer's prepare runs: rows whose
// pixels are all opaque take a path of their own, which must give the general one's bytes.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "video/detail/yuv.hpp"

using quartic::video::detail::argb_to_yuv420;

namespace {

struct Planes {
    std::vector<std::uint8_t> y, u, v;
    Planes(int w, int h)
        : y(std::size_t(w) * h), u(std::size_t(w / 2) * (h / 2)), v(std::size_t(w / 2) * (h / 2)) {}
};

Planes convert(const std::vector<std::uint32_t>& argb, int w, int h) {
    Planes p(w, h);
    argb_to_yuv420(argb.data(), 4 * w, w, h, 0xffffff,
                   {p.y.data(), p.u.data(), p.v.data(), w, w / 2, w / 2});
    return p;
}

}  // namespace

TEST_CASE("yuv420: opaque rows convert as rows with a translucent pixel do", "[video][yuv]") {
    // Rows 0-1 and 2-3 hold the same opaque colours, but for one translucent pixel at the
    // end of row 1: rows 0-1 take the general path, rows 2-3 the opaque one.
    constexpr int w = 64, h = 4;
    std::vector<std::uint32_t> argb(std::size_t(w) * h);
    std::uint32_t state = 12345;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < w; ++x) {
            state = state * 1664525u + 1013904223u;
            argb[std::size_t(y) * w + x] = argb[std::size_t(y + 2) * w + x] =
                0xff000000u | (state >> 8);
        }
    argb[std::size_t(w) + w - 1] = 0x80402010u;
    const Planes p = convert(argb, w, h);
    for (int x = 0; x < w - 2; ++x) {  // the last 2x2 block holds the translucent pixel
        INFO("x = " << x);
        CHECK(p.y[std::size_t(x)] == p.y[std::size_t(2 * w + x)]);
        CHECK(p.y[std::size_t(w + x)] == p.y[std::size_t(3 * w + x)]);
        if (x % 2 == 0) {
            CHECK(p.u[std::size_t(x / 2)] == p.u[std::size_t(w / 2 + x / 2)]);
            CHECK(p.v[std::size_t(x / 2)] == p.v[std::size_t(w / 2 + x / 2)]);
        }
    }
    // BT.709 limited range: white 235 (128, 128), black 16.
    const Planes white = convert(std::vector<std::uint32_t>(16, 0xffffffffu), 4, 4);
    CHECK(white.y[0] == 235);
    CHECK(white.u[0] == 128);
    CHECK(white.v[0] == 128);
    const Planes black = convert(std::vector<std::uint32_t>(16, 0xff000000u), 4, 4);
    CHECK(black.y[0] == 16);
}
