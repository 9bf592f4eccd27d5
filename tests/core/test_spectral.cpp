// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "accuracy.hpp"
#include "core/error.hpp"
#include "core/spectral.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::bb;
using quartic::test::ReferenceTable;
using quartic::test::relative_error;
using quartic::test::WorstError;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
struct SpectralErrors {
    WorstError amplitudes, modulus, period, omega0, kappa, dc, coefficients;
};

void compare_row(const ReferenceTable& t, std::size_t i, SpectralErrors& e) {
    const std::string label = t.text(i, "label");
    const Quartic u{t.number(i, "c4"), t.number(i, "c2")};
    const SpectralParams p = spectral_params(u, t.number(i, "E"));
    INFO(label);
    REQUIRE(to_string(p.kind.regime) == t.text(i, "regime"));
    const bool harmonic = p.kind.regime == Regime::harmonic;
    e.amplitudes.update(relative_error(p.A1, t.number(i, "A1")), label);
    if (!harmonic) {
        e.amplitudes.update(relative_error(p.A2, t.number(i, "A2")), label);
        // 1 - k = k'²/(1 + k), which keeps 1 - k = 1e-15 to full relative accuracy.
        e.modulus.update(relative_error(p.kp2 / (1 + p.k), t.number(i, "one_minus_k")), label);
    }
    e.period.update(relative_error(p.T, t.number(i, "T")), label);
    e.omega0.update(relative_error(p.Omega0, t.number(i, "Omega0")), label);
    e.kappa.update(relative_error(p.kappa, t.number(i, "kappa")), label);
    if (p.kind.regime == Regime::even_dc)
        e.dc.update(relative_error(p.dc, t.number(i, "dc")), label);
    else
        CHECK(p.dc == 0);
    const int n1 = static_cast<int>(t.number(i, "n1"));
    for (int j = 1; j <= (harmonic ? 1 : 10); ++j) {
        const int n = n1 + 2 * (j - 1);
        const double want = t.number(i, "coef" + std::to_string(j));
        std::string where = label;  // (appending avoids g++ 12's false -Wrestrict on a + b)
        where.append(" n=").append(std::to_string(n));
        e.coefficients.update(relative_error(harmonic_coefficient(p, n), want), where);
    }
}

}  // namespace

TEST_CASE("spectral parameters and the first ten coefficients match mpmath", "[spectral]") {
    // spectral.csv: every bound archetype, 1 - k and k - 1 from 0.3 down to 1e-15 on both
    // sides of the (+1,-1) separatrix, (-1,+1) up to the double closest to 1/2
    // (1 - k = 1.05e-8), physical units. Coefficients in the nome form (DLMF 22.11).
    const ReferenceTable t("core/spectral.csv");
    SpectralErrors e;
    for (std::size_t i = 0; i < t.size(); ++i) compare_row(t, i, e);
    INFO("A1, A2: " << e.amplitudes.describe());
    INFO("1 - k: " << e.modulus.describe());
    INFO("T: " << e.period.describe());
    INFO("Omega0: " << e.omega0.describe());
    INFO("kappa: " << e.kappa.describe());
    INFO("dc: " << e.dc.describe());
    INFO("c_n, s_n: " << e.coefficients.describe());
    CHECK(e.amplitudes.value <= 1e-15);
    CHECK(e.modulus.value <= 1e-14);
    CHECK(e.period.value <= 1e-13);
    CHECK(e.omega0.value <= 1e-13);
    CHECK(e.kappa.value <= 1e-13);
    CHECK(e.dc.value <= 1e-13);
    CHECK(e.coefficients.value <= 1e-13);
}

TEST_CASE("decay is kappa Omega0 / Omega_L and the coefficients are its exponentials",
          "[spectral]") {
    const SpectralParams p = spectral_params(bb(1, -1), -0.25);
    REQUIRE(p.kind.regime == Regime::even_dc);
    CHECK(p.decay == Approx(p.kappa * p.Omega0 / p.Omega_L).epsilon(1e-15));
    CHECK(harmonic_coefficient(p, 3) == 0);  // even_dc: even harmonics only
    CHECK(harmonic_coefficient(p, 4) ==
          Approx(2 * p.Omega0 / (p.zeta * std::cosh(4 * p.decay))).epsilon(1e-15));
    CHECK(p.dc == Approx(p.Omega0 / p.zeta).epsilon(1e-16));
    const SpectralParams s = spectral_params(bb(-1, 1), 0.3);
    CHECK(harmonic_coefficient(s, 2) == 0);
    // The closed form carries the rounding of decay amplified by n decay coth(n decay)
    // (about 10 ulp here); the coefficient itself comes from the nome (DLMF 22.11).
    const double conditioning = 5 * s.decay / std::tanh(5 * s.decay) + 4;
    CHECK(harmonic_coefficient(s, 5) ==
          Approx(2 * s.Omega0 / (s.zeta * std::sinh(5 * s.decay)))
              .epsilon(conditioning * std::numeric_limits<double>::epsilon()));
    CHECK(harmonic_kind(s) == Kind::sin);
    CHECK(harmonic_kind(p) == Kind::cos);
    // Far down the comb cosh would overflow; the e^{-x} form underflows gracefully.
    CHECK(harmonic_coefficient(s, 1001) >= 0);
    CHECK(std::isfinite(harmonic_coefficient(s, 1001)));
    CHECK_THROWS_AS(harmonic_coefficient(s, 0), DomainError);
}

TEST_CASE("harmonics(p, tol): every term down to tol times the largest", "[spectral]") {
    for (const auto& [u, E] : {std::pair{bb(1, 1), 1.0}, std::pair{bb(1, -1), -1e-8},
                               std::pair{bb(-1, 1), 0.49}, std::pair{Quartic{0.3, -2.1}, 2.0}}) {
        const SpectralParams p = spectral_params(u, E);
        for (double tol : {1e-3, 1e-10, 1e-16}) {
            const auto h = harmonics(p, tol);
            INFO("E = " << E << ", tol = " << tol);
            REQUIRE(!h.empty());
            const double largest = std::max(std::abs(p.dc), std::abs(h.front().coefficient));
            const int step = 2, first = p.kind.regime == Regime::even_dc ? 2 : 1;
            for (std::size_t j = 0; j < h.size(); ++j) {
                CHECK(h[j].n == first + step * static_cast<int>(j));
                CHECK(h[j].kind == harmonic_kind(p));
                CHECK(h[j].coefficient == harmonic_coefficient(p, h[j].n));
                CHECK(std::abs(h[j].coefficient) >= tol * largest);
            }
            CHECK(std::abs(harmonic_coefficient(p, h.back().n + step)) < tol * largest);
        }
    }
    // The harmonic archetype: one term, the amplitude sqrt(E/c2) at Ω0 = sqrt(2 c2).
    const SpectralParams q = spectral_params({0, 1.7}, 0.9);
    const auto h = harmonics(q);
    REQUIRE(h.size() == 1);
    CHECK(h[0].n == 1);
    CHECK(h[0].coefficient == Approx(std::sqrt(0.9 / 1.7)).epsilon(1e-16));
    CHECK_THROWS_AS(harmonics(q, -1.0), DomainError);
    CHECK(harmonics(spectral_params(bb(1, -1), 0.0)).empty());
    CHECK(harmonics(spectral_params(bb(1, 1), 0.0)).empty());
}

TEST_CASE("tail_bound bounds what the harmonics from n on add up to", "[spectral]") {
    for (const auto& [u, E] : {std::pair{bb(1, -1), 4e-11}, std::pair{bb(1, -1), -4e-11},
                               std::pair{bb(-1, 1), 0.5 - 1e-12}, std::pair{bb(1, 1), 2.0}}) {
        const SpectralParams p = spectral_params(u, E);
        const int first = p.kind.regime == Regime::even_dc ? 2 : 1;
        for (int n0 : {first, first + 20, first + 200}) {
            if (tail_bound(p, n0) < 1e-280) continue;  // underflowed: nothing to compare
            double tail = 0;
            for (int n = n0; n < n0 + 20000; n += 2) tail += std::abs(harmonic_coefficient(p, n));
            INFO("E = " << E << ", n0 = " << n0);
            CHECK(tail <= tail_bound(p, n0));
            CHECK(tail >= 0.25 * tail_bound(p, n0));  // and it is not wildly loose
        }
    }
}

TEST_CASE("fields that do not apply are NaN or infinite", "[spectral]") {
    // (+1,-1) separatrix: x = sqrt(2) sech(sqrt(2) τ), κ = π/2, T infinite.
    const SpectralParams s = spectral_params(bb(1, -1), 0.0);
    CHECK(s.kind.regime == Regime::separatrix);
    CHECK(s.A1 == Approx(2.0).epsilon(1e-16));
    CHECK(s.A2 == 0);
    CHECK(s.Omega_L == Approx(std::sqrt(2.0)).epsilon(1e-16));
    CHECK(s.k == 1);
    CHECK(s.T == inf);
    CHECK(s.Omega0 == 0);
    CHECK(s.kappa == Approx(std::numbers::pi / 2).epsilon(1e-16));
    CHECK(s.dc == 0);
    // (-1,+1) separatrix: x = tanh τ; the roots meet at A1 = A2 = 1.
    const SpectralParams m = spectral_params(bb(-1, 1), 0.5);
    CHECK(m.A1 == 1);
    CHECK(m.A2 == 1);
    CHECK(m.Omega_L == 1);
    CHECK(m.T == inf);
    // Unbound: everything past the amplitudes is NaN.
    const SpectralParams r = spectral_params(bb(-1, 1), 0.7);
    CHECK(r.kind.regime == Regime::unbound);
    for (double v : {r.A1, r.A2, r.Omega_L, r.k, r.T, r.Omega0, r.kappa, r.dc})
        CHECK(std::isnan(v));
    CHECK(r.A0 == 1);
    // Equilibria: constant motion at dc; periods and moduli NaN.
    const SpectralParams w = spectral_params({0.3, -2.1}, potential_minimum({0.3, -2.1}));
    CHECK(w.kind.regime == Regime::equilibrium);
    CHECK(w.dc == Approx(std::sqrt(2.1 / 0.6)).epsilon(1e-15));
    CHECK(w.A1 == w.A2);
    CHECK(std::isnan(w.T));
    CHECK(std::isnan(w.k));
    const SpectralParams z = spectral_params(bb(1, 1), 0.0);
    CHECK(z.dc == 0);
    CHECK(z.A1 == 0);
    CHECK(z.A2 == -2);
    // The harmonic archetype: k = 0, κ = K'(0) infinite, ζ = 0.
    const SpectralParams h = spectral_params({0, 1.7}, 0.9);
    CHECK(h.kind.spectral_class == 0);
    CHECK(h.Omega0 == Approx(std::sqrt(3.4)).epsilon(1e-16));
    CHECK(h.T == Approx(2 * std::numbers::pi / std::sqrt(3.4)).epsilon(1e-15));
    CHECK(h.k == 0);
    CHECK(h.kappa == inf);
    CHECK(h.zeta == 0);
}

TEST_CASE("amplitudes keep their digits near the separatrix", "[spectral]") {
    // E = 1e-20 in (+1,-1): A2 = -E/(c4 A1) ~ -5e-21 survives; the textbook
    // (-c2 - sqrt D)/(2 c4) would give exactly 0.
    const Amplitudes a = amplitudes(bb(1, -1), 1e-20);
    CHECK(a.A2 == Approx(-1e-20).epsilon(1e-15));  // A1 A2 = -E/c4 = -2e-20, A1 = 2
    CHECK(a.A1 - a.A2 == Approx(a.A1_minus_A2).epsilon(1e-15));
    CHECK(a.A1_minus_A2 == Approx(2.0).epsilon(1e-15));
    CHECK(a.A0 == -1);
    CHECK_THROWS_AS(amplitudes({0, 1}, 1.0), DomainError);
    CHECK_THROWS_AS(amplitudes(bb(-1, 1), 0.75), DomainError);
}

TEST_CASE("period is T/2 on even_dc and T elsewhere", "[spectral]") {
    // eq:jacobi_sols: sqrt(A1) dn(k Ω_L t, 1/k) repeats after 2 Re K/Ω_L = T/2.
    const SpectralParams e = spectral_params(bb(1, -1), -0.3);
    CHECK(e.kind.regime == Regime::even_dc);
    CHECK(e.period == e.T / 2);
    for (const SpectralParams& p :
         {spectral_params(bb(1, 1), 0.3), spectral_params(bb(-1, 1), 0.3),
          spectral_params(bb(1, -1), 0.3), spectral_params({0, 1.7}, 0.9)})
        CHECK(p.period == p.T);
    CHECK(spectral_params(bb(1, -1), 0.0).period == inf);
    CHECK(std::isnan(spectral_params(bb(-1, 1), 0.7).period));
    CHECK(std::isnan(spectral_params(bb(1, -1), -0.5).period));
}

TEST_CASE("overflowing_fields names the values a bound motion cannot hold", "[spectral]") {
    for (const SpectralParams& p :
         {spectral_params(bb(1, 1), 0.3), spectral_params(bb(1, -1), -0.3),
          spectral_params(bb(1, -1), 0.0), spectral_params(bb(1, -1), -0.5),
          spectral_params(bb(1, 0), 0.0), spectral_params({0, 1.7}, 0.9),
          spectral_params(bb(-1, 1), 0.7)})
        CHECK(overflowing_fields(p).empty());
    // c4 = 1e308: A0 = -2 c4 and ζ = sqrt(2|c4|) overflow (eq:spectral_scale).
    CHECK(overflowing_fields(spectral_params({1e308, -1e308}, 1e308)) ==
          std::vector<std::string_view>{"A0", "zeta"});
    // A2 = -c2/c4 - A1 beyond the doubles for c2/|c4| = 1e600.
    CHECK(overflowing_fields(spectral_params({-1e-300, 1e300}, 1e300)) ==
          std::vector<std::string_view>{"A2"});
}
