// SPDX-License-Identifier: BSD-3-Clause
// The spectrum of a torque-free body (core/body_spectrum.hpp): the analytic coefficients
// against the Fourier series of the Jacobi functions (DLMF 22.11.1-3) for the paper's
// Fig. 2 bodies, and against the Fourier projection of an RK4 trajectory, which must agree
// within 1e-9 of the largest coefficient for every harmonic and within 1e-6 relative for
// every harmonic above 1e-6 of the largest, for all three columns of Fig. 2.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_rf.hpp>

#include <cmath>
#include <numbers>

#include "core/body_spectrum.hpp"
#include "core/error.hpp"
#include "core/spacecraft_setup.hpp"

using namespace quartic::core;

namespace {

// DLMF 22.11: with the nome q = exp(-πK'/K) and v = πu/(2K),
//   sn = (2π/(kK)) Σ_{n odd} q^{n/2}/(1 - q^n) sin(nv),
//   cn = (2π/(kK)) Σ_{n odd} q^{n/2}/(1 + q^n) cos(nv),
//   dn = π/(2K) + (2π/K) Σ_{n even} q^{n/2}/(1 + q^n) cos(nv).
// For y(0) = (1, 0, k) (C1 = 1): y1 = dn(t), y2 = k sn(t), y3 = k cn(t), and with the
// moments (8, 5, 3): ω = (y1, -2 y2, 2 y3). Evaluated in long double from k'² exact.
struct JacobiSeries {
    long double K, q;
    explicit JacobiSeries(double k) {
        const long double kl = k, kp2 = (1 - kl) * (1 + kl);
        K = boost::math::ellint_rf(0.0L, kp2, 1.0L);
        const long double Kp = boost::math::ellint_rf(0.0L, kl * kl, 1.0L);
        q = std::exp(-std::numbers::pi_v<long double> * Kp / K);
    }
    // The coefficient of harmonic n of ω_axis (axis 0, 1, 2), in units of ω.
    long double omega(int axis, int n) const {
        const long double pi = std::numbers::pi_v<long double>;
        const long double qn2 = std::pow(q, n / 2.0L), qn = std::pow(q, (long double)n);
        switch (axis) {
        case 0: return n == 0 ? pi / (2 * K) : n % 2 ? 0 : 2 * pi / K * qn2 / (1 + qn);
        case 1: return n % 2 ? -2 * (2 * pi / K) * qn2 / (1 - qn) : 0;
        default: return n % 2 ? 2 * (2 * pi / K) * qn2 / (1 + qn) : 0;
        }
    }
};

}  // namespace

TEST_CASE("Fig. 2: the analytic coefficients are the Jacobi functions' Fourier series",
          "[body_spectrum]") {
    for (const double T : {8.0, 16.0, 32.0}) {
        const NormalizedBody nb = normalized_body(1.0, T);
        const BodySpectrum s = analytic_spectrum(nb.inertia, nb.omega0, 200);
        const JacobiSeries ref(nb.k);
        INFO("T = " << T);
        CHECK(s.epoch == 0);
        CHECK(s.period == Approx(T).epsilon(4e-12));
        for (int axis = 0; axis < 3; ++axis) {
            const FourierCoefficients& c = s.axes[axis];
            const double largest = c.largest();
            double worst = std::abs(c.dc - (axis == 0 ? double(ref.omega(0, 0)) : 0.0));
            for (int n = 1; n <= 200; ++n) {
                const double want = double(ref.omega(axis, n));
                const double got = axis == 1 ? c.sin_part[n] : c.cos_part[n];
                const double other = axis == 1 ? c.cos_part[n] : c.sin_part[n];
                worst = std::max({worst, std::abs(got - want), std::abs(other)});
            }
            INFO("axis " << axis + 1
                         << ": worst |analytic - DLMF| / largest = " << worst / largest);
            // Principal axes 1 and 3 come from TorqueFreeBody's state-based motions, whose k'²
            // near the separatrix carries ~6e-11 relative (T = 32): 3e-12 of the largest.
            CHECK(worst <= 1e-11 * largest);
        }
    }
}

TEST_CASE("Fig. 2: RK4's Fourier coefficients agree with the analytic ones", "[body_spectrum]") {
    // 2^15 RK4 steps per period (H2's compensated RK4 with the exact moments (8, 5, 3)),
    // 512 samples per period (aliasing below 1e-30 at T = 32), every harmonic n <= 255.
    const RK4SpectrumOptions options{512, 32768};
    for (const double T : {8.0, 16.0, 32.0}) {
        const NormalizedBody nb = normalized_body(1.0, T);
        const SpectrumCheck c = check_body_spectrum(nb.inertia, nb.omega0, options);
        INFO("T = " << T << ": max |analytic - RK4| / largest = " << c.max_error()
                    << ", max relative (significant terms) = " << c.max_relative()
                    << ", energy drift " << c.numerical.energy_drift);
        CHECK(c.numerical.dt == Approx(c.analytic.period / 32768).epsilon(1e-15));
        CHECK(c.max_error() <= 1e-9);
        CHECK(c.max_relative() <= 1e-6);
        for (const SpectrumAgreement& a : c.agreement) CHECK(a.significant_terms >= 5);
    }
}

TEST_CASE("A coarse RK4 fails the same bar (the check can fail)", "[body_spectrum]") {
    const NormalizedBody nb = normalized_body(1.0, 32.0);
    const SpectrumCheck c = check_body_spectrum(nb.inertia, nb.omega0, {512, 2048});
    INFO("2048 steps: " << c.max_error() << ", " << c.max_relative());
    CHECK(c.max_relative() > 1e-6);
}

TEST_CASE("Any state: the epoch puts every axis at its canonical phase", "[body_spectrum]") {
    struct Body {
        Vec3 I, w;
    };
    // Moments in any order, ω(0) with a component on the intermediate axis, and both
    // branches C1 > C3 and C3 > C1.
    for (const Body& b :
         {Body{{1.0, 5.0, 2.5}, {0.3, -1.2, 0.8}}, Body{{3, 2, 1}, {1.0, 0.5, -0.7}},
          Body{{2, 3, 1}, {-0.4, 0.9, 1.1}}, Body{{1.3, 1.001, 1.0}, {0.7, 0.2, -0.5}}}) {
        const TorqueFreeBody body(b.I, b.w);
        const double epoch = spectral_epoch(b.I, b.w);
        INFO("I = (" << b.I[0] << "," << b.I[1] << "," << b.I[2] << "), epoch " << epoch << ", T "
                     << body.T());
        CHECK(epoch > 0);
        CHECK(epoch <= body.T() / 2);
        int mid = 0;
        for (const BodyAxis& a : body.axes())
            if (a.principal == 2) mid = a.axis - 1;
        CHECK(std::abs(body.omega(epoch)[mid]) < 1e-13 * std::abs(b.w[mid]) + 1e-15);
        const SpectrumCheck c = check_body_spectrum(b.I, b.w, {256, 16384});
        INFO("max error " << c.max_error() << ", relative " << c.max_relative());
        CHECK(c.max_error() <= 1e-11);
        CHECK(c.max_relative() <= 1e-8);
    }
}

TEST_CASE("Symmetric tops: the rotating pair in closed form", "[body_spectrum]") {
    // I = (2, 2, 1), ω = (0.3, -0.4, 1.5): Ω = (I - I3) ω3 / I = 0.75 about axis 3, so
    // ω1 = 0.3 cos Ωt - 0.4 sin Ωt, ω2 = -0.4 cos Ωt - 0.3 sin Ωt.
    const BodySpectrum s = analytic_spectrum({2, 2, 1}, {0.3, -0.4, 1.5}, 4);
    CHECK(s.period == Approx(2 * std::numbers::pi / 0.75).epsilon(1e-15));
    CHECK(s.axes[0].cos_part[1] == 0.3);
    CHECK(s.axes[0].sin_part[1] == -0.4);
    CHECK(s.axes[1].cos_part[1] == -0.4);
    CHECK(s.axes[1].sin_part[1] == -0.3);
    CHECK(s.axes[2].dc == 1.5);
    CHECK(s.axes[2].largest() == 1.5);
    const SpectrumCheck c = check_body_spectrum({1, 3, 3}, {2.0, 0.5, -0.2}, {128, 8192});
    CHECK(c.max_error() <= 1e-13);
}

TEST_CASE("line_envelope passes through the lines and follows 1/sinh, 1/cosh", "[body_spectrum]") {
    const NormalizedBody nb = normalized_body(1.0, 32.0);
    const TorqueFreeBody body(nb.inertia, nb.omega0);
    const JacobiSeries ref(nb.k);
    const double W = body.Omega0();
    for (int axis = 0; axis < 3; ++axis) {
        const BodyAxis& a = body.axes()[axis];
        for (int n = 1; n <= 40; ++n) {
            const double want = std::abs(double(ref.omega(axis, n)));
            if (want == 0) continue;
            INFO("axis " << axis + 1 << ", n = " << n);
            CHECK(line_envelope(a, n * W) == Approx(want).epsilon(1e-10));
        }
    }
    // Between the lines: the kernel of eq:spectral_sep at Ω, times the spacing 2Ω0, in
    // units of ω (here |ω2| = 2|y2|): 2·2Ω0/sinh(κΩ/Ω_L), κ/Ω_L = K'/sqrt(C1) = K'.
    const long double Kp = boost::math::ellint_rf(0.0L, (long double)nb.k * nb.k, 1.0L);
    const double Omega = 1.2345;
    CHECK(line_envelope(body.axes()[1], Omega) ==
          Approx(double(2 * 2 * W / std::sinh(Kp * Omega))).epsilon(1e-10));
    CHECK(std::isinf(line_envelope(body.axes()[1], 0)));
    CHECK(line_envelope(body.axes()[2], 0) == Approx(2 * 2 * W).epsilon(1e-10));
    const TorqueFreeBody top({2, 2, 1}, {0.3, -0.4, 1.5});
    CHECK(line_envelope(top.axes()[0], 1.0) == 0);
}

TEST_CASE("A motion without a period has no spectrum", "[body_spectrum]") {
    // The separatrix of (8, 5, 3): y = (0.6, 0.8, 0.6) exactly, ω = (0.6, -1.6, 1.2).
    CHECK_THROWS_AS(analytic_spectrum({8, 5, 3}, {0.6, -1.6, 1.2}, 8), DomainError);
    CHECK_THROWS_AS(spectral_epoch({2, 2, 2}, {0.1, 0.2, 0.3}), DomainError);
    CHECK_THROWS_AS(rk4_spectrum({3, 2, 1}, {1, 0, 0.5}, 5.0, 0, 8, {64, 0}), DomainError);
}
