// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the spacecraft modules: the root of f on [a, b], given f(a) and f(b) of
// opposite signs, by Boost's TOMS 748 (Alefeld, Potra & Shi) to `bits` of relative
// precision; the midpoint of the final bracket.
#include <cstdint>

#include <boost/math/tools/roots.hpp>

namespace quartic::core::detail {

template <class F>
double bracketed_root(F f, double a, double b, double fa, double fb, int bits = 52) {
    std::uintmax_t iterations = 100;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(bits), iterations);
    return lo + (hi - lo) / 2;
}

}  // namespace quartic::core::detail
