// SPDX-License-Identifier: BSD-3-Clause
// The plane pendulum (core/pendulum.hpp) against the mpmath table
// tests/data/pendulum/pendulum.csv (make_pendulum_table.py: mpmath's Jacobi functions at
// 50 digits), its series against trapezoidal quadrature of the exact motion, the
// continuum kernel against Ooura's Fourier quadrature of 2ω0 sech(ω0 t), and RK4.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <boost/math/quadrature/trapezoidal.hpp>
#include <boost/math/quadrature/ooura_fourier_integrals.hpp>

#include "accuracy.hpp"
#include "core/error.hpp"
#include "core/pendulum.hpp"
#include "reference_table.hpp"

using namespace quartic;
using core::PendulumMotion;
using core::PendulumParams;
using core::PendulumRegime;
using quartic::test::ReferenceTable;
using quartic::test::WorstError;

namespace {

constexpr double pi = std::numbers::pi;

// The motion of a table row: canonical at its energy, or from its state.
PendulumMotion row_motion(const ReferenceTable& tab, std::size_t r) {
    const double w = tab.number(r, "omega0");
    if (tab.text(r, "start") == "energy")
        return PendulumMotion::canonical(w, tab.number(r, "energy"));
    return PendulumMotion::from_state(w, tab.number(r, "theta0"), tab.number(r, "dtheta0"));
}

// The amplitudes the errors are measured in: θmax (π on and above the separatrix, or
// |θ| when a rotation has turned further) and max |θ'|.
double angle_scale(const PendulumParams& p, double theta) {
    return p.regime == PendulumRegime::libration ? p.theta_max : std::max(pi, std::abs(theta));
}
double rate_scale(const PendulumParams& p) {
    if (p.regime == PendulumRegime::libration) return 2 * p.k * p.omega0;
    if (p.regime == PendulumRegime::rotation) return 2 * p.omega0 / p.k;
    return 2 * p.omega0;
}

std::string where(const ReferenceTable& tab, std::size_t r) {
    return tab.text(r, "start") + " omega0=" + tab.text(r, "omega0") +
           " E=" + tab.text(r, "energy") + " " + tab.text(r, "regime") + " t=" + tab.text(r, "t");
}

// a_n = (2/T) ∫0^T f(t) cos(nΩ0 t) dt (or sin), by Boost's trapezoidal rule, which
// converges exponentially for a periodic analytic integrand (its tolerance is relative
// to the L1 norm of the integrand).
template <class F>
double fourier_coefficient(F f, double T, int n, bool sine) {
    const double w = 2 * pi / T;
    auto g = [&](double t) { return f(t) * (sine ? std::sin(n * w * t) : std::cos(n * w * t)); };
    return 2 / T * boost::math::quadrature::trapezoidal(g, 0.0, T, 1e-15, 16);
}

}  // namespace

TEST_CASE("pendulum: θ and θ' against mpmath within 1e-13 of their amplitude", "[pendulum]") {
    const ReferenceTable tab("pendulum/pendulum.csv");
    WorstError angle, rate;
    int near = 0;
    for (std::size_t r = 0; r < tab.size(); ++r) {
        const PendulumMotion m = row_motion(tab, r);
        const PendulumParams& p = m.params();
        REQUIRE(std::string(core::to_string(p.regime)) == tab.text(r, "regime"));
        if (tab.text(r, "T") != "inf") CHECK(std::abs(p.T - tab.number(r, "T")) <= 4e-16 * p.T);
        const double t = tab.number(r, "t"), theta = tab.number(r, "theta");
        angle.update(std::abs(m.theta(t) - theta) / angle_scale(p, theta), where(tab, r));
        rate.update(std::abs(m.dtheta(t) - tab.number(r, "dtheta")) / rate_scale(p), where(tab, r));
        if (p.regime != PendulumRegime::separatrix && std::abs(1 - p.k) < 2e-12) ++near;
    }
    INFO("θ " << angle.describe() << "; θ' " << rate.describe());
    CHECK(angle.value <= 1e-13);
    CHECK(rate.value <= 1e-13);
    CHECK(near == 4 * 9);  // 1 - k = 1e-12 on each side, at both ω0
}

TEST_CASE("pendulum: parameters, clock and parity", "[pendulum]") {
    const double w = 1.5;
    SECTION("libration: T = 4K/ω0, odd lines in θ and θ'") {
        const PendulumParams p = core::pendulum_params(w, 2 * w * w * 0.25);  // k = 1/2
        CHECK(p.regime == PendulumRegime::libration);
        CHECK(p.k == Approx(0.5).epsilon(1e-15));
        // K(1/2) = 1.685750354812596042871203657799 (DLMF 19.3, mpmath ellipk(0.25))
        CHECK(p.T == Approx(4 * 1.685750354812596 / w).epsilon(1e-15));
        CHECK(p.period == p.T);
        CHECK(p.theta_max == Approx(2 * std::asin(0.5)).epsilon(1e-15));
        CHECK(core::pendulum_rate_line(p, 2) == 0);
        CHECK(core::pendulum_angle_line(p, 4) == 0);
        CHECK(core::pendulum_rate_line(p, 3) > 0);
        CHECK(p.rate_dc == 0);
    }
    SECTION("rotation: θ' repeats after 2Kk/ω0; the clock is twice that, lines even, dc 2Ω0") {
        const PendulumParams p = core::pendulum_params(w, 2 * w * w / 0.25);  // k = 1/2
        CHECK(p.regime == PendulumRegime::rotation);
        CHECK(p.period == Approx(2 * 1.685750354812596 * 0.5 / w).epsilon(1e-15));
        CHECK(p.T == 2 * p.period);
        CHECK(p.rate_dc == Approx(2 * p.Omega0).epsilon(1e-16));
        CHECK(core::pendulum_rate_line(p, 1) == 0);
        CHECK(core::pendulum_rate_line(p, 3) == 0);
        CHECK(core::pendulum_rate_line(p, 2) > 0);
        CHECK(core::pendulum_angle_line(p, 1) == 0);  // θ is not periodic
        CHECK_THROWS_AS(core::pendulum_angle_series(p), core::DomainError);
    }
    SECTION("separatrix and rest: no comb") {
        const PendulumParams s = core::pendulum_params(w, 2 * w * w);
        CHECK(s.regime == PendulumRegime::separatrix);
        CHECK(std::isinf(s.T));
        CHECK(s.Omega0 == 0);
        CHECK_THROWS_AS(core::pendulum_rate_series(s), core::DomainError);
        const PendulumParams r = core::pendulum_params(w, 0);
        CHECK(r.regime == PendulumRegime::rest);
        CHECK_THROWS_AS(core::pendulum_rate_series(r), core::DomainError);
        CHECK(PendulumMotion::from_state(w, 2 * pi, 0).theta(3.0) == 2 * pi);
    }
    SECTION("bad input") {
        CHECK_THROWS_AS(core::pendulum_params(0, 1), core::DomainError);
        CHECK_THROWS_AS(core::pendulum_params(-1, 1), core::DomainError);
        CHECK_THROWS_AS(core::pendulum_params(1e160, 1), core::DomainError);  // 2ω0² overflows
        CHECK_THROWS_AS(PendulumMotion::from_state(1e-160, 0, 1), core::DomainError);
        CHECK_THROWS_AS(core::pendulum_params(1, -1e-300), core::DomainError);
        CHECK_THROWS_AS(core::pendulum_params(1, std::nan("")), core::DomainError);
        CHECK_THROWS_AS(PendulumMotion::from_state(1, INFINITY, 0), core::DomainError);
        CHECK_THROWS_AS(core::pendulum_rate_series(core::pendulum_params(1, 1), -1),
                        core::DomainError);
    }
}

TEST_CASE("pendulum: the series' lines are the quadrature of the exact motion", "[pendulum]") {
    for (const double e : {0.25, 0.81, 1 - 2e-6, 1 / (1 - 2e-6), 1 / 0.81, 4.0}) {
        const double w = 1.3;
        const PendulumMotion m = PendulumMotion::canonical(w, 2 * w * w * e);
        const PendulumParams& p = m.params();
        const bool libration = p.regime == PendulumRegime::libration;
        INFO("e = " << e << " " << core::to_string(p.regime));
        auto rate = [&](double t) { return m.dtheta(t); };
        auto angle = [&](double t) { return m.theta(t); };
        const double scale = rate_scale(p);
        // dc: (1/T) ∫ θ' dt, half the cosine coefficient n = 0
        CHECK(std::abs(fourier_coefficient(rate, p.T, 0, false) / 2 - p.rate_dc) <= 1e-13 * scale);
        for (int n = 1; n <= 9; ++n) {
            INFO("n = " << n);
            CHECK(std::abs(fourier_coefficient(rate, p.T, n, false) -
                           core::pendulum_rate_line(p, n)) <= 1e-13 * scale);
            if (libration)
                CHECK(std::abs(fourier_coefficient(angle, p.T, n, true) -
                               core::pendulum_angle_line(p, n)) <= 1e-13 * p.theta_max);
        }
    }
}

TEST_CASE("pendulum: the truncated series equal the exact motion down to 1 - k = 1e-12",
          "[pendulum]") {
    for (const double k : {0.01, 0.5, 0.99, 1 - 1e-6, 1 - 1e-12}) {
        for (const bool rotation : {false, true}) {
            const double w = 0.7, e = rotation ? 1 / (k * k) : k * k;
            const PendulumMotion m = PendulumMotion::canonical(w, 2 * w * w * e);
            const PendulumParams& p = m.params();
            INFO("k = " << k << " " << core::to_string(p.regime));
            const core::SpectralSeries rate = core::pendulum_rate_series(p);
            WorstError a, b;
            for (int i = 0; i <= 200; ++i) {
                const double t = p.T * (i / 100.0 - 0.37);
                b.update(std::abs(rate.value(t) - m.dtheta(t)) / rate_scale(p), std::to_string(t));
                if (!rotation) {
                    const core::SpectralSeries angle = core::pendulum_angle_series(p);
                    a.update(std::abs(angle.value(t) - m.theta(t)) / p.theta_max,
                             std::to_string(t));
                    // the angle series' derivative is the rate series
                    b.update(std::abs(angle.derivative(t) - m.dtheta(t)) / rate_scale(p),
                             std::to_string(t));
                }
            }
            INFO("θ " << a.describe() << "; θ' " << b.describe());
            CHECK(a.value <= 1e-13);
            CHECK(b.value <= 1e-13);
        }
    }
}

TEST_CASE("pendulum: the continuum kernel is the Fourier transform of 2ω0 sech(ω0 t)",
          "[pendulum]") {
    for (const double w : {0.5, 1.0, 3.0}) {
        boost::math::quadrature::ooura_fourier_cos<double> cosine;
        auto rate = [w](double t) { return 2 * w / std::cosh(w * t); };
        for (const double f : {0.0, 0.1, 0.5, 1.0, 2.0, 4.0}) {
            const double omega = f * w;
            // ∫_{-∞}^{∞} θ'(t) e^{-iωt} dt = 2 ∫0^∞ θ'(t) cos(ωt) dt (θ' even)
            const double quad =
                omega == 0 ? 2 * pi : 2 * cosine.integrate(rate, omega).first;  // ∫ 2ω0 sech = 2π
            INFO("ω0 = " << w << " ω = " << omega);
            CHECK(std::abs(core::pendulum_continuum_kernel(w, omega) - quad) <= 1e-13 * 2 * pi);
        }
        // Beside the separatrix the comb reads the kernel: line n = (2Ω0/π) kernel(nΩ0).
        for (const double e : {1 - 2e-12, 1 / (1 - 2e-12)}) {
            const PendulumParams p = core::pendulum_params(w, 2 * w * w * e);
            for (int n = 1; n <= 200; ++n) {
                const double line = core::pendulum_rate_line(p, n);
                if (line == 0) continue;
                const double comb =
                    2 * p.Omega0 / pi * core::pendulum_continuum_kernel(w, n * p.Omega0);
                CHECK(std::abs(line - comb) <= 1e-9 * comb);
            }
        }
    }
}

TEST_CASE("pendulum: the line envelope 4Ω0 sech(decay ω/Ω0) passes through every line",
          "[pendulum]") {
    for (const double e : {0.3, 0.999, 1.001, 5.0}) {
        const PendulumParams p = core::pendulum_params(1.7, 2 * 1.7 * 1.7 * e);
        INFO("e = " << e);
        for (int n = 1; n <= 30; ++n) {
            const double line = core::pendulum_rate_line(p, n);
            if (line == 0) continue;
            CHECK(core::pendulum_line_envelope(p, n * p.Omega0) == Approx(line).epsilon(1e-13));
        }
        // At ω = 0, 4Ω0: twice the rotation's DC 2Ω0, as the quartic's c0 = 2 dc.
        CHECK(core::pendulum_line_envelope(p, 0) == Approx(4 * p.Omega0).epsilon(1e-15));
        CHECK(core::pendulum_line_envelope(p, 1e6) == 0);  // underflows, never NaN
    }
    CHECK(core::pendulum_line_envelope(core::pendulum_params(1, 2), 1) == 0);  // separatrix
    CHECK_THROWS_AS(core::pendulum_line_envelope(core::pendulum_params(1, 1), -1),
                    core::DomainError);
}

TEST_CASE("pendulum: RK4 follows the exact motion and reports its energy drift", "[pendulum]") {
    struct Case {
        double w, theta0, dtheta0;
    };
    for (const Case c :
         {Case{1.0, 0.4, 0.3}, Case{2.0, -1.0, 5.0}, Case{1.0, 0.2, -2.2}, Case{1.0, 3.0, 0.01}}) {
        const PendulumMotion m = PendulumMotion::from_state(c.w, c.theta0, c.dtheta0);
        const PendulumParams& p = m.params();
        std::vector<double> times;
        for (int i = -20; i <= 100; ++i) times.push_back(i * p.period / 10);
        const double dt = core::default_pendulum_step(c.w, c.theta0, c.dtheta0);
        const core::Trajectory1D ref = core::rk4_pendulum(c.w, c.theta0, c.dtheta0, times, dt);
        WorstError a, b;
        for (std::size_t i = 0; i < times.size(); ++i) {
            a.update(std::abs(ref.x[i] - m.theta(times[i])) / angle_scale(p, ref.x[i]), "");
            b.update(std::abs(ref.v[i] - m.dtheta(times[i])) / rate_scale(p), "");
        }
        INFO(core::to_string(p.regime)
             << " θ " << a.describe() << " θ' " << b.describe() << " drift " << ref.energy_drift);
        CHECK(a.value <= 1e-9);
        CHECK(b.value <= 1e-9);
        CHECK(ref.energy_drift > 0);
        CHECK(ref.energy_drift <= 1e-10 * p.energy);
        // halving the step divides the error by about 16 (order 4)
        const core::Trajectory1D half = core::rk4_pendulum(c.w, c.theta0, c.dtheta0, times, 4 * dt);
        WorstError h;
        for (std::size_t i = 0; i < times.size(); ++i)
            h.update(std::abs(half.v[i] - m.dtheta(times[i])) / rate_scale(p), "");
        CHECK(h.value > 50 * b.value);
    }
}

TEST_CASE("SpectralSeries::from_lines refuses a comb it cannot sum", "[pendulum][series]") {
    using core::Harmonic;
    using core::Kind;
    CHECK_THROWS_AS(core::SpectralSeries::from_lines(1, 0, {{2, Kind::sin, 1.0}}),
                    core::DomainError);
    CHECK_THROWS_AS(
        core::SpectralSeries::from_lines(1, 0, {{1, Kind::cos, 1.0}, {5, Kind::cos, 1.0}}),
        core::DomainError);
    CHECK_THROWS_AS(core::SpectralSeries::from_lines(1, 0.5, {{1, Kind::cos, 1.0}}),
                    core::DomainError);
    CHECK_THROWS_AS(core::SpectralSeries::from_lines(0, 0, {}), core::DomainError);
    const core::SpectralSeries s =
        core::SpectralSeries::from_lines(2, 0.25, {{2, Kind::cos, 0.5}, {4, Kind::cos, 0.125}});
    CHECK(s.value(0.3) ==
          Approx(0.25 + 0.5 * std::cos(4 * 0.3) + 0.125 * std::cos(8 * 0.3)).epsilon(1e-15));
    CHECK(s.derivative(0.3) ==
          Approx(-0.5 * 4 * std::sin(4 * 0.3) - 0.125 * 8 * std::sin(8 * 0.3)).epsilon(1e-15));
}
