// SPDX-License-Identifier: BSD-3-Clause
// The GIF writer's frame preparation (detail/gif_frame.hpp) against its definitions,
// computed here pixel by pixel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "helpers.hpp"
#include "video/detail/gif_frame.hpp"

using video_test::next_random;

TEST_CASE("composite_opaque: premultiplied colour plus the background's share, row by row",
          "[video][gif]") {
    // Rows of opaque pixels, and rows with translucent ones in every place: each pixel
    // must be c + round(bg (255 - a) / 255), at most 255.
    constexpr int width = 37, height = 40;
    constexpr std::uint32_t background = 0x204060;
    std::vector<std::uint32_t> argb(std::size_t(width) * height);
    std::uint32_t state = 5;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint32_t a = y % 2 == 0 || x != y % width ? 255 : next_random(state) % 255;
            const std::uint32_t c = next_random(state) % (a + 1);
            argb[std::size_t(y) * width + x] = a << 24 | c << 16 | (a - c) << 8 | c / 2;
        }
    std::vector<std::uint32_t> out;
    quartic::video::detail::composite_opaque({argb.data(), width, height, 4 * width}, background,
                                             out);
    REQUIRE(out.size() == argb.size());
    int wrong = 0;
    for (std::size_t i = 0; i < argb.size(); ++i) {
        const std::uint32_t p = argb[i], a = p >> 24;
        std::uint32_t want = 0;
        for (const int shift : {16, 8, 0}) {
            const std::uint32_t c = p >> shift & 0xff, bg = background >> shift & 0xff;
            want |= std::min<std::uint32_t>(255, c + (bg * (255 - a) + 127) / 255) << shift;
        }
        wrong += out[i] != want;
    }
    REQUIRE(wrong == 0);
}

TEST_CASE("changed_rect: the bounds of the pixels that differ, against a scan of every pixel",
          "[video][gif]") {
    using quartic::video::detail::changed_rect;
    using quartic::video::detail::PixelRect;
    std::uint32_t state = 11;
    for (const int width : {1, 15, 16, 17, 33, 200}) {
        const int height = 9;
        for (int trial = 0; trial < 40; ++trial) {
            std::vector<std::uint32_t> a(std::size_t(width) * height), b;
            for (auto& p : a) p = next_random(state) % 3;
            b = a;
            const int changes = int(next_random(state) % 4);  // none to three pixels
            int x0 = width, x1 = -1, y0 = height, y1 = -1;
            for (int k = 0; k < changes; ++k) {
                const int x = int(next_random(state) % unsigned(width)),
                          y = int(next_random(state) % unsigned(height));
                b[std::size_t(y) * width + x] = a[std::size_t(y) * width + x] + 0x10000u;
                x0 = std::min(x0, x), x1 = std::max(x1, x);
                y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
            const PixelRect r = changed_rect(a, b, width, height);
            CAPTURE(width, trial, changes);
            if (changes == 0) {
                CHECK(r.empty());
                continue;
            }
            CHECK(r.x == x0);
            CHECK(r.y == y0);
            CHECK(r.width == x1 - x0 + 1);
            CHECK(r.height == y1 - y0 + 1);
        }
    }
}
