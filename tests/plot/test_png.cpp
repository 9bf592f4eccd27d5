// SPDX-License-Identifier: BSD-3-Clause
// Our PNG encoder (libdeflate), read back by Cairo's PNG reader.
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "plot/error.hpp"
#include "plot/png.hpp"

using namespace quartic::plot;
using namespace plot_test;

namespace {

Raster test_pattern(bool translucent) {
    Raster r(37, 11);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            r.at(x, y) = argb32(7 * x % 256, 23 * y % 256, (x * y) % 256,
                                translucent && x % 3 == 0 ? 128 : 255);
    return r;
}

}  // namespace

TEST_CASE("encode_png: an opaque raster round-trips exactly as RGB", "[png]") {
    ScratchDir dir;
    const Raster r = test_pattern(false);
    const std::string png = encode_png(r, 150);
    CHECK(png.substr(1, 3) == "PNG");
    CHECK(png_size(png) == std::pair<std::uint32_t, std::uint32_t>{37, 11});
    CHECK(png[25] == 2);  // IHDR colour type 2: RGB, no alpha channel
    CHECK(png.find("pHYs") != std::string::npos);
    CHECK(png.find("tIME") == std::string::npos);  // nothing that changes between runs
    write_bytes(dir.file("a.png"), png);
    const Decoded d(dir.file("a.png"));
    REQUIRE(d.ok());
    REQUIRE(d.width() == 37);
    REQUIRE(d.height() == 11);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) REQUIRE(d.at(x, y) == r.at(x, y));
}

TEST_CASE("encode_png: translucent pixels are unpremultiplied into RGBA", "[png]") {
    ScratchDir dir;
    Raster r(2, 1);
    r.at(0, 0) = argb32(200, 100, 50, 128);  // premultiplied: (100, 50, 25)
    r.at(1, 0) = argb32(0, 0, 0, 0);
    const std::string png = encode_png(r);
    CHECK(png[25] == 6);  // RGBA
    write_bytes(dir.file("t.png"), png);
    const Decoded d(dir.file("t.png"));
    REQUIRE(d.ok());
    // Cairo premultiplies again on reading: straight (200,100,50)@128 -> (100,50,25).
    const std::uint32_t p = d.at(0, 0);
    CHECK((p >> 24) == 128);
    CHECK(std::abs(red(p) - 100) <= 1);
    CHECK(std::abs(green(p) - 50) <= 1);
    CHECK(std::abs(blue(p) - 25) <= 1);
    CHECK(d.at(1, 0) == 0);
}

TEST_CASE("encode_png: every compression setting decodes to the same pixels", "[png]") {
    ScratchDir dir;
    const Raster r = test_pattern(true);
    for (int level : {0, 1, 3, 9, 12}) {
        PngOptions o;
        o.compression = level;
        write_bytes(dir.file("c.png"), encode_png(r, 0, o));
        const Decoded d(dir.file("c.png"));
        REQUIRE(d.ok());
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const std::uint32_t a = r.at(x, y), b = d.at(x, y);
                REQUIRE((a >> 24) == (b >> 24));
                REQUIRE(std::abs(red(a) - red(b)) <= 1);
            }
    }
    PngOptions bad;
    bad.compression = 13;
    CHECK_THROWS_AS(encode_png(r, 0, bad), Error);
    bad.compression = -1;
    CHECK_THROWS_AS(encode_png(r, 0, bad), Error);
    bad.compression = 1;
    bad.text = {{"", "no keyword"}};
    CHECK_THROWS_AS(encode_png(r, 0, bad), Error);
    bad.text = {{std::string(80, 'k'), "a keyword of 80 bytes"}};
    CHECK_THROWS_AS(encode_png(r, 0, bad), Error);
    CHECK_THROWS_AS(encode_png(Raster{}), Error);
}

TEST_CASE("encode_png of a raster given up writes the bytes of its copy", "[png]") {
    for (bool translucent : {false, true})
        for (int level : {1, 3, 9}) {
            const Raster r = test_pattern(translucent);
            PngOptions o;
            o.compression = level;
            Raster given = r;
            CHECK(encode_png(std::move(given), 150, o) == encode_png(r, 150, o));
        }
}

TEST_CASE("PNG text chunks: written in order, read back whole, bad files refused", "[png]") {
    Raster r(7, 5);
    for (auto& p : r.pixels) p = argb32(10, 200, 30);
    PngOptions options;
    options.text = {{"Software", "quartic-report 0.0"},
                    {"long text", std::string(5000, 'x') + "\nkind: wick\n\u2212"}};
    const std::string png = encode_png(r, 150, options);
    CHECK(read_png_text(png) == options.text);
    CHECK(read_png_text(encode_png(r)).empty());
    CHECK_THROWS_AS(read_png_text(png.substr(0, png.size() - 20)), Error);
    CHECK_THROWS_AS(read_png_text("GIF89a"), Error);
    std::string damaged = png;
    damaged[damaged.size() / 2] ^= 0x55;  // a CRC no longer matches
    CHECK_THROWS_AS(read_png_text(damaged), Error);
}
