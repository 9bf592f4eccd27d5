// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the spacecraft, harmonic-map and flip-timing tests: reading the figures'
// JSON data, and the clock of a torque-free body from first principles.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <variant>

#include "report/json.hpp"

namespace quartic::report::test {

// The member `key` of an object (the test fails when it is missing).
inline const Json& member(const Json& j, std::string_view key) {
    const Json* m = j.find(key);
    INFO("JSON member " << key);
    REQUIRE(m != nullptr);
    return *m;
}

inline const Json::Array& items(const Json& j) {
    REQUIRE(std::holds_alternative<Json::Array>(j.variant()));
    return std::get<Json::Array>(j.variant());
}

// A number, written as an integer or a double.
inline double number(const Json& j) {
    if (const auto* i = std::get_if<std::int64_t>(&j.variant())) return double(*i);
    REQUIRE(std::holds_alternative<double>(j.variant()));
    return std::get<double>(j.variant());
}

inline double number(const Json& j, std::string_view key) { return number(member(j, key)); }

inline std::string text(const Json& j, std::string_view key) {
    const Json& m = member(j, key);
    REQUIRE(std::holds_alternative<std::string>(m.variant()));
    return std::get<std::string>(m.variant());
}

// The clock of a body from first principles: the scaled rates of eq:asym_euler for the
// sorted moments I1 > I2 > I3 (docs/design.md §2), C1 = y1² + y2², C3 = y2² + y3², and
// T = 4K(√(Cmin/Cmax))/√Cmax (eq:Dzhanibekov_period) with Boost's K.
struct Clock {
    double C1 = 0, C3 = 0, k = 0, T = 0, Omega0 = 0;
};

inline Clock clock_of(std::array<double, 3> I, std::array<double, 3> w) {
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return I[std::size_t(a)] > I[std::size_t(b)]; });
    const double I1 = I[std::size_t(order[0])], I2 = I[std::size_t(order[1])],
                 I3 = I[std::size_t(order[2])];
    const double y1 = std::sqrt((I1 - I3) * (I1 - I2) / (I2 * I3)) * w[std::size_t(order[0])];
    const double y2 = std::sqrt((I2 - I3) * (I1 - I2) / (I1 * I3)) * w[std::size_t(order[1])];
    const double y3 = std::sqrt((I2 - I3) * (I1 - I3) / (I1 * I2)) * w[std::size_t(order[2])];
    Clock c;
    c.C1 = y1 * y1 + y2 * y2;
    c.C3 = y2 * y2 + y3 * y3;
    const double lo = std::min(c.C1, c.C3), hi = std::max(c.C1, c.C3);
    c.k = std::sqrt(lo / hi);
    c.T = 4 * boost::math::ellint_1(c.k) / std::sqrt(hi);
    c.Omega0 = 2 * std::numbers::pi / c.T;
    return c;
}

// K(k) = R_F(0, k'², 1) (DLMF 19.25.1) with k'² = (1 - k)(1 + k): 1 - k is exact for k
// near 1, so this keeps the digits that 1 - k² would lose.
inline double K_of(double k) { return boost::math::ellint_rf(0.0, (1 - k) * (1 + k), 1.0); }

}  // namespace quartic::report::test
