// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/grid.hpp"

using namespace quartic::core;

TEST_CASE("linear grids: both ends exact, one point is the start, none is empty", "[grid]") {
    CHECK(linear_grid(0, 1, 5) == std::vector<double>{0, 0.25, 0.5, 0.75, 1});
    CHECK(linear_grid(2, 3, 1) == std::vector<double>{2});
    CHECK(linear_grid(2, 3, 0).empty());
    CHECK(linear_grid(1, -1, 3) == std::vector<double>{1, 0, -1});  // decreasing is allowed
    const auto g = linear_grid(-4, 4, 400);
    CHECK(g.front() == -4);
    CHECK(g.back() == 4);  // not -4 + 8 · 399/399 by rounding
    CHECK(g[1] == -4 + 8.0 / 399);
    CHECK_THROWS_AS(linear_grid(0, 1, -1), DomainError);
    CHECK_THROWS_AS(linear_grid(0, INFINITY, 3), DomainError);
    CHECK_THROWS_AS(linear_grid(NAN, 1, 3), DomainError);
}

TEST_CASE("log grids: evenly spaced in log, ends exact", "[grid]") {
    const auto g = log_grid(1e-8, 1, 9);
    REQUIRE(g.size() == 9);
    CHECK(g.front() == 1e-8);
    for (int i = 1; i < 8; ++i) CHECK(g[i] == Approx(std::pow(10.0, i - 8)).epsilon(1e-14));
    CHECK(g.back() == 1);
    CHECK(log_grid(3, 5, 1) == std::vector<double>{3});
    CHECK(log_grid(3, 5, 0).empty());
    CHECK_THROWS_AS(log_grid(0, 1, 3), DomainError);
    CHECK_THROWS_AS(log_grid(1, -1, 3), DomainError);
}
