// SPDX-License-Identifier: BSD-3-Clause
// raster_from_gl_rgba: OpenGL's bottom-up straight-alpha RGBA bytes to Cairo's top-down
// premultiplied ARGB32 words, pixel by pixel.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "plot/error.hpp"
#include "plot/raster.hpp"

using namespace quartic::plot;

TEST_CASE("raster_from_gl_rgba flips the rows and premultiplies", "[raster]") {
    // 2 × 3 pixels; OpenGL's first row is the bottom one.
    const std::vector<std::uint8_t> gl = {
        255, 0,   0,   255, 200, 100, 50, 0,    // bottom: opaque red, fully transparent
        255, 255, 255, 128, 100, 200, 50, 128,  // middle: half-transparent
        10,  20,  30,  255, 1,   2,   3,  128,  // top
    };
    const Raster r = raster_from_gl_rgba(gl, 2, 3);
    REQUIRE(r.width == 2);
    REQUIRE(r.height == 3);
    REQUIRE(r.pixels.size() == 6);
    CHECK(r.at(0, 0) == 0xff0a141eu);
    CHECK(r.at(1, 0) == 0x80010102u);  // 1·128/255 = 0.502 → 1, 2 → 1.004 → 1, 3 → 1.506 → 2
    CHECK(r.at(0, 1) == 0x80808080u);  // 255·128/255 = 128
    CHECK(r.at(1, 1) == 0x80326419u);  // 50.2 → 50, 100.4 → 100, 25.1 → 25
    CHECK(r.at(0, 2) == 0xffff0000u);
    CHECK(r.at(1, 2) == 0x00000000u);  // alpha 0: no colour left
}

TEST_CASE("raster_from_gl_rgba rounds every channel and alpha to nearest", "[raster]") {
    // One row of 256 × 256 pixels: channel value c = i % 256, alpha a = i / 256.
    std::vector<std::uint8_t> gl;
    for (int i = 0; i < 256 * 256; ++i) {
        const auto c = std::uint8_t(i % 256), a = std::uint8_t(i / 256);
        gl.insert(gl.end(), {c, std::uint8_t(255 - c), c, a});
    }
    const Raster r = raster_from_gl_rgba(gl, 256 * 256, 1);
    for (int i = 0; i < 256 * 256; ++i) {
        const int c = i % 256, a = i / 256;
        const auto pm = [&](int v) { return std::uint32_t(std::lround(v * a / 255.0)); };
        const std::uint32_t want =
            (std::uint32_t(a) << 24) | (pm(c) << 16) | (pm(255 - c) << 8) | pm(c);
        INFO("c = " << c << ", a = " << a);
        REQUIRE(r.at(i, 0) == want);
    }
}

TEST_CASE("raster_from_gl_rgba undoes an unpremultiply by round(255 c / a) exactly", "[raster]") {
    // A renderer that blends premultiplied and hands over straight alpha loses nothing:
    // every premultiplied value c <= a comes back.
    std::vector<std::uint8_t> gl;
    std::vector<std::uint32_t> want;
    for (int a = 1; a < 256; ++a)
        for (int c = 0; c <= a; ++c) {
            const auto straight = std::uint8_t(std::lround(255.0 * c / a));
            gl.insert(gl.end(), {straight, straight, straight, std::uint8_t(a)});
            want.push_back((std::uint32_t(a) << 24) | (std::uint32_t(c) * 0x010101u));
        }
    const int n = int(want.size());
    const Raster r = raster_from_gl_rgba(gl, n, 1);
    for (int i = 0; i < n; ++i) REQUIRE(r.at(i, 0) == want[std::size_t(i)]);
}

TEST_CASE("raster_from_gl_rgba refuses a buffer of the wrong length", "[raster]") {
    const std::vector<std::uint8_t> gl(4 * 2 * 3 - 1);
    CHECK_THROWS_AS(raster_from_gl_rgba(gl, 2, 3), Error);
    CHECK_THROWS_WITH(raster_from_gl_rgba(gl, 2, 3), Catch::Contains("raster_from_gl_rgba") &&
                                                         Catch::Contains("23 bytes for 2x3"));
    CHECK_THROWS_AS(raster_from_gl_rgba({}, -1, 0), Error);
    CHECK(raster_from_gl_rgba({}, 0, 0).pixels.empty());
}

TEST_CASE("a raster in given-up storage keeps it when it is large enough, zeroed", "[raster]") {
    Raster big(40, 30, argb32(1, 2, 3));
    const std::uint32_t* storage = big.pixels.data();
    const Raster reused(20, 10, std::move(big.pixels));
    CHECK(reused.pixels.data() == storage);
    REQUIRE(reused.pixels.size() == 200);
    for (std::uint32_t p : reused.pixels) REQUIRE(p == 0);
    const Raster grown(50, 50, std::vector<std::uint32_t>(7, 9));
    REQUIRE(grown.pixels.size() == 2500);
    for (std::uint32_t p : grown.pixels) REQUIRE(p == 0);
}
