// SPDX-License-Identifier: BSD-3-Clause
// The trapezoid projection of core/spectrum_fit.hpp against closed forms: a trigonometric
// polynomial is recovered to round-off, a term above the Nyquist limit aliases as the
// discrete Fourier transform says, and the agreement metric counts what it claims.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/spectrum_fit.hpp"

using quartic::core::compare_spectra;
using quartic::core::DomainError;
using quartic::core::fourier_fit;
using quartic::core::FourierCoefficients;
using quartic::core::periodic_grid;

namespace {

// dc + Σ a_n cos(nΩ0 τ) + b_n sin(nΩ0 τ) at the grid point τ = j·T/N, summed in long
// double with the angle 2π (nj mod N)/N reduced exactly (a rounded τ would move the
// sample by τ·eps, far more than the projection's own error for a steep polynomial).
double trig_poly(const FourierCoefficients& c, int j, int N) {
    long double s = c.dc;
    for (int n = 1; n <= c.n_max(); ++n) {
        const long double x = 2 * std::numbers::pi_v<long double> * ((n * j) % N) / N;
        s += c.cos_part[n] * std::cos(x) + c.sin_part[n] * std::sin(x);
    }
    return static_cast<double>(s);
}

FourierCoefficients random_poly(double period, int n_max, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    FourierCoefficients c = FourierCoefficients::zeros(period, n_max);
    c.dc = u(gen);
    for (int n = 1; n <= n_max; ++n) {
        c.cos_part[n] = u(gen);
        c.sin_part[n] = u(gen);
    }
    return c;
}

}  // namespace

TEST_CASE("periodic_grid is uniform over one period, the end excluded", "[spectrum_fit]") {
    const auto t = periodic_grid(8, 4, 1.5);
    REQUIRE(t.size() == 4);
    CHECK(t[0] == 1.5);
    CHECK(t[1] == 3.5);
    CHECK(t[3] == 7.5);
}

TEST_CASE("A trigonometric polynomial is recovered to round-off", "[spectrum_fit]") {
    for (const int N : {16, 64, 257}) {
        const int degree = (N - 1) / 2;
        const double period = 7.25;
        const FourierCoefficients want = random_poly(period, degree, 17u + N);
        std::vector<double> f;
        for (int j = 0; j < N; ++j) f.push_back(trig_poly(want, j, N));
        const FourierCoefficients got = fourier_fit(f, period, degree);
        INFO("N = " << N);
        CHECK(got.period == period);
        REQUIRE(got.n_max() == degree);
        CHECK(got.dc == Approx(want.dc).margin(4e-16 * degree));
        double worst = 0;
        for (int n = 1; n <= degree; ++n)
            worst = std::max({worst, std::abs(got.cos_part[n] - want.cos_part[n]),
                              std::abs(got.sin_part[n] - want.sin_part[n])});
        // Each sample is the polynomial rounded once to a double (|f| <= fmax), so the
        // projection carries at most 2·fmax·eps/2 per coefficient, and a random-walk
        // share of it in practice; the sums themselves are compensated.
        double fmax = 0;
        for (double x : f) fmax = std::max(fmax, std::abs(x));
        INFO("worst " << worst << ", fmax " << fmax);
        CHECK(worst <= fmax * 1.2e-16);
        CHECK(compare_spectra(want, got).max_error <= fmax * 1.2e-16 / want.largest());
    }
}

TEST_CASE("The projection is taken from the first sample's time", "[spectrum_fit]") {
    // x(t) = cos(Ω0 t): sampled from t0 = T/4 it reads cos(Ω0 τ + π/2) = -sin(Ω0 τ).
    const double T = 3;
    std::vector<double> f;
    for (double t : periodic_grid(T, 32, T / 4))
        f.push_back(std::cos(2 * std::numbers::pi * t / T));
    const auto c = fourier_fit(f, T, 5);
    CHECK(c.cos_part[1] == Approx(0).margin(1e-15));
    CHECK(c.sin_part[1] == Approx(-1).epsilon(1e-15));
    CHECK(c.amplitude(1) == Approx(1).epsilon(1e-15));
}

TEST_CASE("A term above N/2 aliases onto N - n (the discrete Fourier transform)",
          "[spectrum_fit]") {
    // cos((N - 3) 2πj/N) = cos(3·2πj/N) and sin((N - 3)·) = -sin(3·) on the grid.
    const int N = 24;
    std::vector<double> f;
    for (int j = 0; j < N; ++j) {
        const double x = 2 * std::numbers::pi * (N - 3) * j / N;
        f.push_back(0.5 * std::cos(x) + 0.25 * std::sin(x));
    }
    const auto c = fourier_fit(f, 1.0, 11);
    CHECK(c.cos_part[3] == Approx(0.5).epsilon(1e-14));
    CHECK(c.sin_part[3] == Approx(-0.25).epsilon(1e-14));
}

TEST_CASE("compare_spectra: absolute error over the largest, relative over significant terms",
          "[spectrum_fit]") {
    FourierCoefficients ref = FourierCoefficients::zeros(1, 4), got = ref;
    ref.dc = 2;  // the largest
    ref.cos_part[1] = 1e-3;
    ref.sin_part[2] = 1e-7;  // below 1e-6 of the largest: not significant
    got = ref;
    got.cos_part[1] += 1e-9;   // relative 1e-6, absolute 5e-10
    got.sin_part[2] += 1e-10;  // relative 1e-3, but not counted
    got.cos_part[4] = 4e-9;    // a forbidden term: absolute 2e-9
    const auto a = compare_spectra(ref, got);
    CHECK(a.largest == 2);
    CHECK(a.max_error == Approx(2e-9).epsilon(1e-12));
    CHECK(a.worst_error_n == 4);
    CHECK(a.significant_terms == 2);  // dc and a_1
    CHECK(a.max_relative == Approx(1e-6).epsilon(1e-6));
    CHECK(a.worst_relative_n == 1);
}

TEST_CASE("fourier_fit refuses what it cannot project", "[spectrum_fit]") {
    const std::vector<double> f(8, 1.0);
    CHECK_THROWS_AS(fourier_fit(f, 1.0, 4), DomainError);  // n_max = N/2: the Nyquist term
    CHECK_THROWS_AS(fourier_fit(f, 0.0, 1), DomainError);
    CHECK_THROWS_AS(fourier_fit(std::vector<double>(2, 1.0), 1.0, 0), DomainError);
    CHECK(fourier_fit(f, 2.0, 3).dc == 1);
}
