// SPDX-License-Identifier: BSD-3-Clause
// tests for src/api/solve.cpp: the series over many times, in chunks on several threads,
// gives each time the bits it gives alone, and the closed form of class 1.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "api/commands.hpp"
#include "api/equation.hpp"
#include "core/motion.hpp"

namespace {

namespace api = quartic::api;

api::SolveArgs series_only(std::vector<double> t) {
    api::SolveArgs a{};
    a.equation.sigma = {"sigma", 1.0};
    a.equation.gamma = {"gamma", 1.0};
    a.equation.epsilon = {"epsilon", 0.5};
    a.equation.with_state = true;
    a.times.t = {"t", std::move(t)};
    a.rk4 = false;
    return a;
}

}  // namespace

TEST_CASE("solve: 10^5 times in chunks give each time's bits alone, and sqrt(A1) cn", "[api]") {
    // Three chunks and a part of one (the chunks are 2^16 times).
    constexpr std::size_t n = 3 * 65536 + 1234;
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = 100.0 * double(i) / double(n - 1);
    const api::Solution all = api::solve(series_only(t));
    REQUIRE(all.q_spectral.size() == n);

    // Class 1 from its canonical start x(0) = sqrt(A1): x = sqrt(A1) cn(Ω_L t, k)
    // (paper eq:spectral_osc; DLMF §22.2), Boost.Math's Jacobi function.
    const api::Equation eq = api::read_equation(series_only({}).equation);
    const auto p = quartic::core::Motion::canonical(eq.u, *eq.energy).params();
    const double amplitude = std::sqrt(p.A1);
    for (std::size_t i = 0; i < n; i += 4099) {
        const api::Solution one = api::solve(series_only({t[i]}));
        INFO("t = " << t[i]);
        CHECK(std::memcmp(&one.q_spectral[0], &all.q_spectral[i], sizeof(double)) == 0);
        const double cn = boost::math::jacobi_cn(p.k, p.Omega_L * t[i]);
        CHECK(std::abs(all.q_spectral[i] - amplitude * cn) <= 1e-13 * amplitude);
    }
}
