// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

#include "accuracy.hpp"
#include "core/error.hpp"
#include "core/separatrix.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::label_and_time;
using quartic::test::ReferenceTable;
using quartic::test::WorstError;

namespace {

// The separatrix of each quartic in separatrix.csv: E = 0 for (+1,-1), the barrier
// energy for (-1,+1) (its roots are taken to meet exactly there).
SpectralParams separatrix_of(const Quartic& u) { return spectral_params(u, separatrix_energy(u)); }

}  // namespace

TEST_CASE("sech and tanh closed forms match mpmath", "[separatrix]") {
    const ReferenceTable t("core/separatrix.csv");
    WorstError x_err, v_err;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const SpectralParams p = separatrix_of({t.number(i, "c4"), t.number(i, "c2")});
        REQUIRE(p.kind.regime == Regime::separatrix);
        const double tt = t.number(i, "t"), a = t.number(i, "amplitude");
        x_err.update(std::abs(separatrix_closed_form(p, tt) - t.number(i, "x")) / a,
                     label_and_time(t, i));
        v_err.update(
            std::abs(separatrix_closed_form_derivative(p, tt) - t.number(i, "v")) / (a * p.Omega_L),
            label_and_time(t, i));
    }
    INFO("x: " << x_err.describe() << "; v: " << v_err.describe());
    CHECK(x_err.value <= 1e-15);
    CHECK(v_err.value <= 1e-15);
}

TEST_CASE("the continuum integrals equal sech and tanh for |Omega_L t| <= 10", "[separatrix]") {
    // eq:spectral_sep: ∫0^∞ cos(Ωt)/(ζ cosh(κΩ/Ω_L)) dΩ and the sine one with sinh,
    // κ = π/2, by Ooura's quadrature (and ∫C dΩ by exp-sinh at t = 0).
    const ReferenceTable t("core/separatrix.csv");
    std::map<std::string, ContinuumIntegral> integrals;
    WorstError err, beyond;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string label = t.text(i, "label");
        const SpectralParams p = separatrix_of({t.number(i, "c4"), t.number(i, "c2")});
        auto it = integrals.find(label);
        if (it == integrals.end()) it = integrals.emplace(label, ContinuumIntegral(p)).first;
        const double tt = t.number(i, "t");
        const double e = std::abs(it->second.value(tt) - t.number(i, "x"));
        const bool inside = std::abs(p.Omega_L * tt) <= 10 * (1 + 1e-15);
        (inside ? err : beyond).update(e, label_and_time(t, i));
    }
    INFO("absolute error |Omega_L t| <= 10: " << err.describe()
                                              << "; at 25: " << beyond.describe());
    CHECK(err.value <= 1e-14);
}

TEST_CASE("continuum integrals: parity, t = 0, moves and refusals", "[separatrix]") {
    ContinuumIntegral sech(separatrix_of({0.5, -1.0}));
    CHECK(sech.value(-1.3) == sech.value(1.3));
    CHECK(sech.value(0.0) == Approx(std::sqrt(2.0)).epsilon(1e-15));
    ContinuumIntegral tanh(separatrix_of({-0.5, 1.0}));
    CHECK(tanh.value(0.0) == 0);
    CHECK(tanh.value(-0.8) == -tanh.value(0.8));
    ContinuumIntegral moved(std::move(tanh));
    CHECK(moved.value(0.8) == Approx(std::tanh(0.8)).margin(1e-14));
    CHECK_THROWS_AS(ContinuumIntegral(spectral_params({0.5, -1.0}, 0.1)), DomainError);
    CHECK_THROWS_AS(separatrix_closed_form(spectral_params({0.5, -1.0}, -0.1), 0.0), DomainError);
}

TEST_CASE("continuum_density is 1/(ζ cosh(πΩ/(2Ω_L))) or 1/(ζ sinh(πΩ/(2Ω_L)))", "[separatrix]") {
    // eq:spectral_sep at κ = π/2, for the backbones and for physical quartics (ζ = sqrt(2c4)
    // or sqrt(2|c4|), Ω_L = sqrt(-2c2) or sqrt(c2): the closed forms' rates).
    for (const Quartic u : {Quartic{0.5, -1}, Quartic{-0.5, 1}, Quartic{2, -0.3}, Quartic{-3, 5}}) {
        const SpectralParams p = separatrix_of(u);
        const bool cosh_kernel = u.c4 > 0;
        const double zeta = std::sqrt(2 * std::abs(u.c4));
        const double rate = cosh_kernel ? std::sqrt(-2 * u.c2) : std::sqrt(u.c2);
        for (const double w : {0.01, 0.3, 1.0, 2.5, 7.0, 40.0}) {
            const double x = M_PI * w / (2 * rate);
            const double want = 1 / (zeta * (cosh_kernel ? std::cosh(x) : std::sinh(x)));
            INFO("c4 = " << u.c4 << ", c2 = " << u.c2 << ", Ω = " << w);
            CHECK(continuum_density(p, w) == Approx(want).epsilon(1e-14));
        }
        CHECK(continuum_density(p, 1e4) >= 0);  // no overflow far out
    }
    CHECK(std::isinf(continuum_density(separatrix_of({-0.5, 1}), 0)));
    CHECK(continuum_density(separatrix_of({0.5, -1}), 0) == Approx(1 / std::sqrt(1.0)));
    CHECK_THROWS_AS(continuum_density(spectral_params({0.5, -1}, 0.2), 1), DomainError);
    CHECK_THROWS_AS(continuum_density(separatrix_of({0.5, -1}), -1), DomainError);
}
