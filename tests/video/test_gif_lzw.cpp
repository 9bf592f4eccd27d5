// SPDX-License-Identifier: BSD-3-Clause
// The GIF writer's LZW coder (detail/gif_lzw.hpp) against giflib's own coding of the same
// pixels: EGifPutLine's image data, cut out of a GIF that giflib wrote.
#include <catch2/catch.hpp>

#include <gif_lib.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "video/detail/gif_lzw.hpp"

using quartic::video::detail::GifLzw;

using video_test::next_random;

namespace {

int append(GifFileType* gif, const GifByteType* data, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), length);
    return length;
}

// giflib's image data for pixels as one width x height image with a local colour map of
// 2^bits entries: what follows the minimum code size, up to the empty block.
std::string giflib_data(std::vector<std::uint8_t> pixels, int width, int height, int bits) {
    std::string out;
    int error = 0;
    GifFileType* gif = EGifOpen(&out, append, &error);
    REQUIRE(gif != nullptr);
    std::vector<GifColorType> colours(std::size_t(1) << bits, GifColorType{1, 2, 3});
    ColorMapObject* map = GifMakeMapObject(int(colours.size()), colours.data());
    REQUIRE(map != nullptr);
    REQUIRE(EGifPutScreenDesc(gif, width, height, 8, 0, nullptr) == GIF_OK);
    REQUIRE(EGifPutImageDesc(gif, 0, 0, width, height, false, map) == GIF_OK);
    REQUIRE(EGifPutLine(gif, pixels.data(), int(pixels.size())) == GIF_OK);
    REQUIRE(EGifCloseFile(gif, &error) == GIF_OK);
    GifFreeMapObject(map);
    // The header (6), the screen descriptor (7), the image descriptor (10), the colour
    // map, the minimum code size (1); the empty block and the trailer ';' at the end.
    const std::size_t start = 6 + 7 + 10 + 3 * colours.size() + 1;
    REQUIRE(out.size() > start + 2);
    CHECK(std::uint8_t(out[start - 1]) == std::max(2, bits));
    CHECK(out.substr(out.size() - 2) == std::string("\0;", 2));
    return out.substr(start, out.size() - start - 2);
}

std::string our_data(const std::vector<std::uint8_t>& pixels, int bits) {
    GifLzw lzw;
    std::string out;
    lzw.encode(pixels.data(), pixels.size(), std::max(2, bits), out);
    return out;
}

}  // namespace

TEST_CASE("GifLzw: giflib's codes for noise, which fills the table again and again",
          "[video][gif]") {
    for (const int bits : {1, 2, 3, 5, 8}) {
        CAPTURE(bits);
        std::uint32_t state = 7u + unsigned(bits);
        std::vector<std::uint8_t> pixels(200 * 150);
        for (auto& p : pixels) p = std::uint8_t(next_random(state) % (1u << bits));
        CHECK(our_data(pixels, bits) == giflib_data(pixels, 200, 150, bits));
    }
}

TEST_CASE("GifLzw: giflib's codes for flat runs, and for a run longer than the table holds",
          "[video][gif]") {
    // One colour of 3000 x 3000 pixels: its run codes grow by one pixel each, and the
    // 4094th code comes in the middle of the run.
    const std::vector<std::uint8_t> flat(std::size_t(3000) * 3000, 5);
    CHECK(our_data(flat, 8) == giflib_data(flat, 3000, 3000, 8));
    // Bands of runs, a plot's rows: lengths 1 to 700, values that repeat, a run that starts
    // inside a string that is not a run.
    std::vector<std::uint8_t> bands;
    std::uint32_t state = 99;
    while (bands.size() < 400 * 300) {
        const std::uint32_t value = next_random(state) % 6, length = 1 + next_random(state) % 700;
        bands.insert(bands.end(), length, std::uint8_t(value));
        bands.push_back(std::uint8_t(next_random(state) % 6));
    }
    bands.resize(400 * 300);
    CHECK(our_data(bands, 3) == giflib_data(bands, 400, 300, 3));
}

TEST_CASE("GifLzw: giflib's codes for one pixel, and for values beyond the colour map",
          "[video][gif]") {
    CHECK(our_data({3}, 2) == giflib_data({3}, 1, 1, 2));
    // giflib masks each value to the map's bits; the coder does the same.
    std::vector<std::uint8_t> wide(64 * 64);
    std::uint32_t state = 3;
    for (auto& p : wide) p = std::uint8_t(next_random(state) % 3 == 0 ? 0xff : 0x12);
    CHECK(our_data(wide, 2) == giflib_data(wide, 64, 64, 2));
}

TEST_CASE("GifLzw: no pixels, or a width outside 2..8 bits, is refused", "[video][gif]") {
    GifLzw lzw;
    std::string out;
    const std::uint8_t pixel = 0;
    CHECK_THROWS_AS(lzw.encode(&pixel, 0, 8, out), std::invalid_argument);
    CHECK_THROWS_AS(lzw.encode(&pixel, 1, 1, out), std::invalid_argument);
    CHECK_THROWS_AS(lzw.encode(&pixel, 1, 9, out), std::invalid_argument);
}
