// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <vector>

#include "plot/range.hpp"

using namespace quartic::plot;

namespace {
Extent extent_of(std::initializer_list<double> v, Scale s = Scale::linear) {
    Extent e;
    for (double x : v) e.include(x, s);
    return e;
}
}  // namespace

TEST_CASE("Extent skips values a scale cannot show", "[range]") {
    const Extent e = extent_of({3, -1, NAN, INFINITY, 2});
    CHECK(e.lo == -1);
    CHECK(e.hi == 3);
    const Extent l = extent_of({-1, 0, 1e-3, 10}, Scale::log);
    CHECK(l.lo == 1e-3);
    CHECK(l.hi == 10);
    CHECK(Extent{}.empty());
}

TEST_CASE("auto_range widens by the margin", "[range]") {
    // [0, 10], 5 %: 0.5 each side.
    CHECK(auto_range(extent_of({0, 10}), Scale::linear, 0.05) == Range{-0.5, 10.5});
    // Log: [1e-3, 10] spans 4 decades; 5 % is 0.2 decade each side.
    const Range l = auto_range(extent_of({1e-3, 10}, Scale::log), Scale::log, 0.05);
    CHECK(l.lo == Approx(std::pow(10.0, -3.2)));
    CHECK(l.hi == Approx(std::pow(10.0, 1.2)));
}

TEST_CASE("sticky values hold an end in place", "[range]") {
    const std::vector<double> zero{0};
    // Bars from 0 to 4: the bottom stays at 0, the top gets its 0.2.
    CHECK(auto_range(extent_of({0, 4}), Scale::linear, 0.05, zero) == Range{0, 4.2});
    // A sticky value inside the data does nothing.
    CHECK(auto_range(extent_of({-2, 2}), Scale::linear, 0.05, zero) == Range{-2.2, 2.2});
    // Image edges stick on both sides.
    const std::vector<double> both{-1, 1};
    CHECK(auto_range(extent_of({-1, 1}), Scale::linear, 0.05, both) == Range{-1, 1});
}

TEST_CASE("degenerate extents get a usable range", "[range]") {
    CHECK(auto_range(Extent{}, Scale::linear, 0.05) == Range{0, 1});
    CHECK(auto_range(Extent{}, Scale::log, 0.05) == Range{1, 10});
    CHECK(auto_range(extent_of({5}), Scale::linear, 0.05) == Range{4.5, 5.5});
    CHECK(auto_range(extent_of({0}), Scale::linear, 0.05) == Range{-1, 1});
    const Range l = auto_range(extent_of({100}, Scale::log), Scale::log, 0.05);
    CHECK(l.lo == Approx(100 / std::sqrt(10.0)));
    CHECK(l.hi == Approx(100 * std::sqrt(10.0)));
}
