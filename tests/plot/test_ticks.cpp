// SPDX-License-Identifier: BSD-3-Clause
// Tick placement and labels against values worked out by hand (each case's comment
// shows the arithmetic): the step is the smallest m × 10^k, m ∈ {1, 2, 2.5, 5}, with at
// most max_ticks multiples inside the range.
#include <catch2/catch.hpp>

#include "plot/error.hpp"
#include "plot/ticks.hpp"

using namespace quartic::plot;
using V = std::vector<double>;

TEST_CASE("linear ticks: nice steps for a dozen ranges", "[ticks]") {
    // [0,1], 7: 0.1 gives 11 > 7, 0.2 gives 6.
    CHECK(linear_ticks(0, 1, 7) == V{0, 0.2, 0.4, 0.6, 0.8, 1});
    // [0,1], 5: 0.2 gives 6 > 5, 0.25 gives 5.
    CHECK(linear_ticks(0, 1, 5) == V{0, 0.25, 0.5, 0.75, 1});
    // [-1.2,1.2], 7: 0.2 -> 13, 0.25 -> -4..4 = 9, 0.5 -> -2..2 = 5.
    CHECK(linear_ticks(-1.2, 1.2, 7) == V{-1, -0.5, 0, 0.5, 1});
    // [0,8], 7: 1 -> 9, 2 -> 5.
    CHECK(linear_ticks(0, 8, 7) == V{0, 2, 4, 6, 8});
    // [-4,4], 7: 1 -> 9, 2 -> 5.
    CHECK(linear_ticks(-4, 4, 7) == V{-4, -2, 0, 2, 4});
    // [0.001,0.0095], 6: 0.001 -> 1..9 = 9, 0.002 -> 1..4 = 4.
    CHECK(linear_ticks(0.001, 0.0095, 6) == V{0.002, 0.004, 0.006, 0.008});
    // [1e5,5e5], 8: 5e4 -> 2..10 = 9, 1e5 -> 1..5 = 5.
    CHECK(linear_ticks(1e5, 5e5, 8) == V{1e5, 2e5, 3e5, 4e5, 5e5});
    // [-0.07,0.33], 7: 0.05 -> -1..6 = 8, 0.1 -> 0..3 = 4.
    CHECK(linear_ticks(-0.07, 0.33, 7) == V{0, 0.1, 0.2, 0.3});
    // [-1e-3,1e-3], 5: 2.5e-4 -> 9, 5e-4 -> -2..2 = 5.
    CHECK(linear_ticks(-1e-3, 1e-3, 5) == V{-1e-3, -5e-4, 0, 5e-4, 1e-3});
    // [0,32], 7: 2.5 -> 13, 5 -> 0..6 = 7.
    CHECK(linear_ticks(0, 32, 7) == V{0, 5, 10, 15, 20, 25, 30});
    // [0,100], 5: 20 -> 6 > 5, 25 -> 5.
    CHECK(linear_ticks(0, 100, 5) == V{0, 25, 50, 75, 100});
    // [0.1,0.35], 7: 0.025 -> 4..14 = 11, 0.05 -> 2..7 = 6; 0.3 = 6 × 0.05 is the
    // double nearest 3/10, not 3 × 0.1 = 0.30000000000000004.
    CHECK(linear_ticks(0.1, 0.35, 7) == V{0.1, 0.15, 0.2, 0.25, 0.3, 0.35});
    // A single value.
    CHECK(linear_ticks(2, 2, 7) == V{2});
}

TEST_CASE("nice_step keeps an exact decimal step", "[ticks]") {
    CHECK(nice_step(0, 1, 5) == TickStep{25, -2});
    CHECK(nice_step(0, 1, 5).value() == 0.25);
    CHECK(nice_step(0, 32, 7) == TickStep{50, -1});
    CHECK_THROWS_AS(nice_step(1, 1, 5), Error);
    CHECK_THROWS_AS(nice_step(0, 1, 1), Error);
    CHECK_THROWS_AS(linear_ticks(0, std::numeric_limits<double>::infinity(), 5), Error);
}

TEST_CASE("linear minor ticks subdivide by 5, or by 4 for a step of 2", "[ticks]") {
    // step 1 (mantissa 10, exponent -1) on [0, 1] -> minors every 0.2, majors left out.
    CHECK(linear_minor_ticks(0, 1, TickStep{10, -1}) == V{0.2, 0.4, 0.6, 0.8});
    // step 2 -> minors every 0.5 on [0, 4]: 0.5 1 1.5 2.5 3 3.5.
    CHECK(linear_minor_ticks(0, 4, TickStep{20, -1}) == V{0.5, 1, 1.5, 2.5, 3, 3.5});
    // step 0.25 on [0, 0.5] -> minors every 0.05.
    CHECK(linear_minor_ticks(0, 0.5, TickStep{25, -2}) ==
          V{0.05, 0.1, 0.15, 0.2, 0.3, 0.35, 0.4, 0.45});
}

TEST_CASE("log ticks: decades, strides, and the 1-2-5 fallback", "[ticks]") {
    CHECK(log_ticks(1e-3, 10, 8) == V{1e-3, 1e-2, 0.1, 1, 10});
    // ceil(log10 3e-4) = -3, floor(log10 2) = 0.
    CHECK(log_ticks(3e-4, 2, 8) == V{1e-3, 1e-2, 0.1, 1});
    // 13 decades, at most 7: stride 2 keeps the even exponents -12..0 (7 ticks).
    CHECK(decade_stride(1e-12, 1, 7) == 2);
    CHECK(log_ticks(1e-12, 1, 7) == V{1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1});
    // 16 decades, at most 5: stride 4 keeps -16, -12, ..., 0 (5 ticks).
    CHECK(log_ticks(1e-16, 1, 5) == V{1e-16, 1e-12, 1e-8, 1e-4, 1});
    // Within [2, 50] only 10 is a decade: 2, 5, 10, 20, 50 instead.
    CHECK(log_ticks(2, 50, 8) == V{2, 5, 10, 20, 50});
    CHECK_THROWS_AS(log_ticks(0, 1, 8), Error);
}

TEST_CASE("log minor ticks: 2..9 per decade, or the skipped decades", "[ticks]") {
    CHECK(log_minor_ticks(1e-3, 1e-1, {1e-3, 1e-2, 1e-1}) == V{2e-3, 3e-3, 4e-3, 5e-3, 6e-3, 7e-3,
                                                               8e-3, 9e-3, 2e-2, 3e-2, 4e-2, 5e-2,
                                                               6e-2, 7e-2, 8e-2, 9e-2});
    CHECK(log_minor_ticks(1e-4, 1, {1e-4, 1e-2, 1}) == V{1e-3, 1e-1});
    // [0.5, 3]: majors 0.5, 1, 2 (the 1-2-5 fallback); minors {2..9} × 10^-1 and
    // {2..9} × 1 inside the range, majors left out: 0.6 0.7 0.8 0.9 and 3.
    CHECK(log_ticks(0.5, 3, 8) == V{0.5, 1, 2});
    CHECK(log_minor_ticks(0.5, 3, {0.5, 1, 2}) == V{0.6, 0.7, 0.8, 0.9, 3});
}

TEST_CASE("tick decimals follow the step", "[ticks]") {
    CHECK(tick_decimals(1) == 0);
    CHECK(tick_decimals(50) == 0);
    CHECK(tick_decimals(0.5) == 1);
    CHECK(tick_decimals(2.5) == 1);
    CHECK(tick_decimals(0.25) == 2);
    CHECK(tick_decimals(0.002) == 3);
}

TEST_CASE("linear tick labels: shortest decimal and U+2212", "[ticks]") {
    const std::string m = "\u2212";
    CHECK(format_linear_tick(0, 0.5) == "0");
    CHECK(format_linear_tick(-0.0, 0.5) == "0");
    CHECK(format_linear_tick(1e-17, 0.1) == "0");  // round-off next to zero
    CHECK(format_linear_tick(0.5, 0.5) == "0.5");
    CHECK(format_linear_tick(1, 0.5) == "1");
    CHECK(format_linear_tick(-0.5, 0.5) == m + "0.5");
    CHECK(format_linear_tick(0.75, 0.25) == "0.75");
    CHECK(format_linear_tick(-4, 2) == m + "4");
    CHECK(format_linear_tick(0.3, 0.05) == "0.3");
    CHECK(format_linear_tick(300000, 100000) == "300000");
    // Beyond the plain range: m×10^k with a superscript exponent span (rise 0.4 em).
    CHECK(format_linear_tick(2e6, 1e6, 10) ==
          "2\u00d710<span rise='4.00pt' size='smaller'>6</span>");
    CHECK(format_linear_tick(-5e-5, 5e-5, 10) ==
          m + "5\u00d710<span rise='4.00pt' size='smaller'>" + m + "5</span>");
    CHECK(format_linear_tick(1e-5, 1e-5, 10) ==
          "10<span rise='4.00pt' size='smaller'>" + m + "5</span>");
}

TEST_CASE("an axis of small or large ticks shares one exponent", "[ticks]") {
    const std::string m = "\u2212";
    const std::string e5 = "\u00d710<span rise='3.60pt' size='smaller'>" + m + "5</span>";
    // Ticks -1e-5 .. 1e-5 by 5e-6: the largest is 1e-5, so k = -5 for all; step/1e-5 = 0.5
    // needs one decimal.
    CHECK(format_linear_ticks({-1e-5, -5e-6, 0, 5e-6, 1e-5}, 5e-6, 9) ==
          std::vector<std::string>{m + "1" + e5, m + "0.5" + e5, "0", "0.5" + e5, "1" + e5});
    // 2e6 .. 6e6 by 2e6: k = 6.
    const std::string e6 = "\u00d710<span rise='4.00pt' size='smaller'>6</span>";
    CHECK(format_linear_ticks({0, 2e6, 4e6, 6e6}, 2e6, 10) ==
          std::vector<std::string>{"0", "2" + e6, "4" + e6, "6" + e6});
    // Plain ticks stay plain, with the step's decimals.
    CHECK(format_linear_ticks({0, 0.25, 0.5}, 0.25) ==
          std::vector<std::string>{"0", "0.25", "0.5"});
}

TEST_CASE("log tick labels: powers of ten as 10 with a raised exponent", "[ticks]") {
    const std::string m = "\u2212";
    CHECK(format_log_tick(1e-3, 9) == "10<span rise='3.60pt' size='smaller'>" + m + "3</span>");
    CHECK(format_log_tick(1, 9) == "10<span rise='3.60pt' size='smaller'>0</span>");
    CHECK(format_log_tick(10, 9) == "10<span rise='3.60pt' size='smaller'>1</span>");
    CHECK(format_log_tick(20, 9) == "20");
    CHECK(format_log_tick(0.5, 9) == "0.5");
}
