// SPDX-License-Identifier: BSD-3-Clause
// Structural resonance (core/resonance.hpp) against references it does not produce: the
// steady state of a linear oscillator driven by one cosine (closed form), the product of
// two series against their direct multiplication on a grid and against Euler's
// equations (ω2 ω3 = I1/(I2 − I3) dω1/dt), the RMS against Gauss–Kronrod quadrature of
// η² summed cosine by cosine, the parity channels of the paper for the rate drive, and
// the RK4 reference from rest.
#include <catch2/catch.hpp>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/resonance.hpp"
#include "core/spacecraft_setup.hpp"

using namespace quartic::core;

namespace {

constexpr double pi = std::numbers::pi;

// The paper's Fig. 2 body of period 16 (figures/resonance.yaml).
const NormalizedBody& fig2_body() {
    static const NormalizedBody b =
        normalized_body(1.0, 16.0, normalized_moments, StartPhase::plateau);
    return b;
}

const BodySpectrum& fig2_series() {
    static const BodySpectrum s = body_series(fig2_body().inertia, fig2_body().omega0, 1e-16);
    return s;
}

// x(τ) summed term by term with std::cos and std::sin.
double sum_series(const FourierCoefficients& g, double tau) {
    const double w = 2 * pi / g.period;
    double v = g.dc;
    for (int n = 1; n <= g.n_max(); ++n)
        v += g.cos_part[std::size_t(n)] * std::cos(n * w * tau) +
             g.sin_part[std::size_t(n)] * std::sin(n * w * tau);
    return v;
}

// The closed form for g = F cos(Ωt + ψ): η = F/√((ω_s² − Ω²)² + (2ζω_sΩ)²) cos(Ωt + ψ − φ),
// tan φ = 2ζω_sΩ/(ω_s² − Ω²).
double one_cosine(double F, double Omega, double psi, double ws, double zeta, double t) {
    const double re = ws * ws - Omega * Omega, im = 2 * zeta * ws * Omega;
    return F / std::hypot(re, im) * std::cos(Omega * t + psi - std::atan2(im, re));
}

}  // namespace

TEST_CASE("resonance: one cosine gives the closed-form steady state of a damped oscillator",
          "[core][resonance]") {
    for (const double ratio : {0.3, 0.97, 1.0, 1.02, 3.0})
        for (const double zeta : {1e-4, 0.01, 0.5}) {
            INFO("Omega/omega_s = " << ratio << ", zeta = " << zeta);
            const double period = 7.0, Omega = 3 * 2 * pi / period, ws = Omega / ratio;
            FourierCoefficients g = FourierCoefficients::zeros(period, 4);
            g.cos_part[3] = 0.8;   // F cos ψ
            g.sin_part[3] = -0.6;  // −F sin ψ: F = 1, ψ = atan2(0.6, 0.8)
            const SteadyState eta = steady_state(g, {ws, zeta});
            const double psi = std::atan2(0.6, 0.8);
            double amplitude = 0;
            for (int j = 0; j < 40; ++j) {
                const double t = -period + j * 0.37;
                const double want = one_cosine(1.0, Omega, psi, ws, zeta, t);
                amplitude = std::max(amplitude, std::abs(want));
                CHECK(std::abs(eta.value(t) - want) <=
                      1e-13 * std::abs(one_cosine(1.0, Omega, 0, ws, zeta, 0)) +
                          1e-13 * std::abs(want));
            }
            const double peak = 1 / std::hypot(ws * ws - Omega * Omega, 2 * zeta * ws * Omega);
            CHECK(eta.rms() == Approx(peak / std::sqrt(2.0)).epsilon(1e-14));
            CHECK(steady_rms(g, {ws, zeta}) == Approx(peak / std::sqrt(2.0)).epsilon(1e-14));
            // A constant load: the static deflection.
            g.dc = 2.5;
            CHECK(steady_state(g, {ws, zeta}).value(0.1) - eta.value(0.1) ==
                  Approx(2.5 / (ws * ws)).epsilon(1e-12));
        }
}

TEST_CASE("resonance: the product of two series is their product on a grid", "[core][resonance]") {
    const BodySpectrum& body = fig2_series();
    for (const auto& [a, b] : {std::pair{2, 3}, {3, 3}, {1, 3}, {1, 2}, {2, 2}, {1, 1}}) {
        INFO("axes " << a << ", " << b);
        const FourierCoefficients& x = body.axes[std::size_t(a - 1)];
        const FourierCoefficients& y = body.axes[std::size_t(b - 1)];
        const FourierCoefficients p = product(x, y, 1e-16);
        double worst = 0, scale = 0;
        for (int j = 0; j < 997; ++j) {
            const double t = (j - 300) * body.period / 613.0;
            const double direct = sum_series(x, t) * sum_series(y, t);
            worst = std::max(worst, std::abs(sum_series(p, t) - direct));
            scale = std::max(scale, std::abs(direct));
        }
        CHECK(worst <= 1e-14 * scale);
    }
}

TEST_CASE("resonance: odd times odd gives even harmonics, and ω2 ω3 is Euler's I1/(I2 − I3) dω1/dt",
          "[core][resonance]") {
    const NormalizedBody& nb = fig2_body();
    const BodySpectrum& body = fig2_series();
    const FourierCoefficients p23 = product(body.axes[1], body.axes[2], 1e-16);
    const FourierCoefficients d1 = derivative(body.axes[0]);
    const double f = nb.inertia[0] / (nb.inertia[1] - nb.inertia[2]);
    const double largest = d1.largest() * f;
    REQUIRE(p23.n_max() >= 20);
    CHECK(std::abs(p23.dc) <= 1e-15 * largest);  // ω1' has no mean
    for (int n = 1; n <= std::min(p23.n_max(), d1.n_max()); ++n) {
        INFO("n = " << n);
        CHECK(std::abs(p23.cos_part[std::size_t(n)] - f * d1.cos_part[std::size_t(n)]) <=
              1e-14 * largest);
        CHECK(std::abs(p23.sin_part[std::size_t(n)] - f * d1.sin_part[std::size_t(n)]) <=
              1e-14 * largest);
        if (n % 2 == 1) {  // odd × odd: only the even harmonics n ± m
            CHECK(p23.cos_part[std::size_t(n)] == 0);
            CHECK(p23.sin_part[std::size_t(n)] == 0);
        }
    }
    // ω3² (odd cosine squared): even harmonics and the mean ½ Σ c_n².
    const FourierCoefficients p33 = product(body.axes[2], body.axes[2], 1e-16);
    double mean = 0;
    for (int n = 1; n <= body.axes[2].n_max(); ++n)
        mean += 0.5 * std::pow(body.axes[2].cos_part[std::size_t(n)], 2);
    CHECK(p33.dc == Approx(mean).epsilon(1e-15));
    CHECK(p33.dc > 0.1);
    for (int n = 1; n <= p33.n_max(); n += 2) CHECK(p33.cos_part[std::size_t(n)] == 0);
}

TEST_CASE("resonance: the RMS is the quadrature of the steady state over one period",
          "[core][resonance]") {
    const BodySpectrum& body = fig2_series();
    const double Omega0 = 2 * pi / body.period;
    for (const Load load : {Load{Drive::rate, {1, 1}}, Load{Drive::acceleration, {2, 2}},
                            Load{Drive::centrifugal, {3, 3}}})
        for (const double ratio : {0.5, 1.0, 2.0, 2.5, 7.0}) {
            INFO(to_string(load.drive) << " at omega_s = " << ratio << " Omega0");
            const FourierCoefficients g = drive_series(body, load, 1e-16);
            const Mode mode{ratio * Omega0, 0.01};
            // η summed cosine by cosine from the one-cosine closed form.
            auto eta = [&](double t) {
                double v = g.dc / (mode.omega_s * mode.omega_s);
                for (int n = 1; n <= g.n_max(); ++n) {
                    const double a = g.cos_part[std::size_t(n)], b = g.sin_part[std::size_t(n)];
                    v += one_cosine(std::hypot(a, b), n * Omega0, std::atan2(-b, a), mode.omega_s,
                                    mode.zeta, t);
                }
                return v * v;
            };
            double mean = 0;
            const int pieces = 64;
            for (int j = 0; j < pieces; ++j)
                mean += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
                    eta, j * body.period / pieces, (j + 1) * body.period / pieces, 0, 1e-15);
            const double rms = std::sqrt(mean / body.period);
            CHECK(steady_state(g, mode).rms() == Approx(rms).epsilon(1e-12));
            CHECK(steady_rms(g, mode) == Approx(rms).epsilon(1e-12));
        }
}

TEST_CASE("resonance: a rate drive shows no peak in a forbidden parity channel",
          "[core][resonance]") {
    // The paper's channels for C1 > C3 (eq:proof_space_class): axis 1 even cosine + DC,
    // axis 2 odd sine, axis 3 odd cosine. Away from its own lines the RMS is smooth in
    // ω_s: at a forbidden n Ω0 it is the cubic through its logarithm at n Ω0 (1 ± 3ζ) and
    // n Ω0 (1 ± 6ζ), a few half-widths ζ n Ω0 off (measured within 6.9e-4; a line of 1% of
    // the largest coefficient put there gave bumps of 0.02 to 0.09); at an allowed one it stands
    // well above it.
    const BodySpectrum& body = fig2_series();
    const double Omega0 = 2 * pi / body.period, zeta = 0.01;
    for (int axis = 1; axis <= 3; ++axis) {
        const FourierCoefficients g = drive_series(body, {Drive::rate, {axis, axis}}, 1e-16);
        auto log_rms = [&](double n, double u) {
            return std::log(steady_rms(g, {n * Omega0 * (1 + u * zeta), zeta}));
        };
        for (int n = 1; n <= 8; ++n) {
            INFO("axis " << axis << ", n = " << n);
            const bool allowed = (n % 2 == 0) == (axis == 1);
            // Lagrange's cubic through u = -6, -3, 3, 6, at u = 0: (-f(-6) + 4f(-3) + 4f(3) - f(6))/6.
            const double smooth =
                (-log_rms(n, -6) + 4 * log_rms(n, -3) + 4 * log_rms(n, 3) - log_rms(n, 6)) / 6;
            const double bump = log_rms(n, 0) - smooth;
            if (allowed)
                CHECK(bump > 0.05);
            else
                CHECK(std::abs(bump) < 1e-3);
        }
    }
}

TEST_CASE("resonance: RK4 from rest settles on the exact steady state", "[core][resonance]") {
    const NormalizedBody& nb = fig2_body();
    const BodySpectrum& body = fig2_series();
    const double Omega0 = 2 * pi / body.period, tol = 1e-6;
    for (const auto& [load, ratio] : {std::pair{Load{Drive::rate, {2, 2}}, 3.0},
                                      {Load{Drive::acceleration, {1, 1}}, 2.0},
                                      {Load{Drive::centrifugal, {3, 3}}, 4.0},
                                      {Load{Drive::rate, {3, 3}}, 2.0}}) {
        INFO(to_string(load.drive) << " axis " << load.axes[0] << " at " << ratio << " Omega0");
        const Mode mode{ratio * Omega0, 0.01};
        const SteadyState eta = steady_state(drive_series(body, load, 1e-16), mode);
        const ReferencePlan plan =
            reference_plan(nb.inertia, nb.omega0, body.epoch, eta, mode, tol);
        CHECK(plan.periods * body.period * mode.zeta * mode.omega_s > 5);  // several 1/(ζω_s)
        const ResonanceRK4 r = rk4_resonance(nb.inertia, nb.omega0, load, mode, plan);
        CHECK(std::abs(r.rms - eta.rms()) <= tol * eta.rms());
        double worst = 0;
        for (std::size_t j = 0; j < r.t.size(); j += 7)
            worst = std::max(worst, std::abs(r.eta[j] - eta.value(r.t[j] - body.epoch)));
        CHECK(worst <= 10 * tol * eta.rms());
        CHECK(r.energy_drift < tol / 10);  // the step is relaxed to tol / 10
    }
}

TEST_CASE("resonance: bad series and axes are refused", "[core][resonance]") {
    const FourierCoefficients a = FourierCoefficients::zeros(1.0, 3),
                              b = FourierCoefficients::zeros(2.0, 3);
    CHECK_THROWS_AS(product(a, b, 1e-16), DomainError);
    CHECK_THROWS_AS(drive_series(fig2_series(), {Drive::rate, {4, 4}}, 1e-16), DomainError);
}
