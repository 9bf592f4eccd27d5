// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include "plot/color.hpp"
#include "plot/error.hpp"

using namespace quartic::plot;

TEST_CASE("parse_color reads hex forms and names", "[color]") {
    CHECK(parse_color("#ff8000") == Color{1.0, 128 / 255.0, 0.0, 1.0});
    CHECK(parse_color("#FF8000") == parse_color("#ff8000"));
    CHECK(parse_color("#f80") == Color{1.0, 136 / 255.0, 0.0, 1.0});  // each digit doubled: 0x88
    CHECK(parse_color("#00000080") == Color{0, 0, 0, 128 / 255.0});
    CHECK(parse_color("white") == Color{1, 1, 1, 1});
    CHECK(parse_color("none").a == 0);
    CHECK(rgb(0x0b5fa5) == parse_color("#0b5fa5"));
}

TEST_CASE("parse_color rejects anything else, naming it", "[color]") {
    for (const char* bad : {"", "#12", "#12345", "#gg0000", "ff0000", "reddish", "#1234567"}) {
        INFO(bad);
        CHECK_THROWS_AS(parse_color(bad), Error);
    }
    CHECK_THROWS_WITH(parse_color("#12"), Catch::Contains("\"#12\""));
}

TEST_CASE("to_hex round-trips 8-bit colours", "[color]") {
    CHECK(to_hex(rgb(0x0b5fa5)) == "#0b5fa5");
    CHECK(to_hex(rgb(0xffffff, 224.0 / 255)) == "#ffffffe0");
    for (const char* s : {"#000000", "#123456", "#abcdef80"}) CHECK(to_hex(parse_color(s)) == s);
}
