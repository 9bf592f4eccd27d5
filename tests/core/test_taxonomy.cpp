// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "accuracy.hpp"
#include "core/error.hpp"
#include "core/taxonomy.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::bb;
using quartic::test::ReferenceTable;
using quartic::test::relative_error;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

Regime regime_of(Quartic u, double E) { return classify(u, E).regime; }
}  // namespace

TEST_CASE("archetype is (sign c4, sign c2) and the backbone has c4 = sigma/2, c2 = gamma",
          "[taxonomy]") {
    for (int s = -1; s <= 1; ++s)
        for (int g = -1; g <= 1; ++g) {
            const Quartic u = bb(s, g);
            CHECK(u.c4 == s / 2.0);
            CHECK(u.c2 == g);
            CHECK(archetype_of(u) == Archetype{s, g});
            CHECK(archetype_of({3.7 * s, -0.2 * g}) == Archetype{s, -g});
        }
    CHECK_THROWS_AS(backbone_quartic({2, 0}), DomainError);
    CHECK_THROWS_AS(archetype_of({std::nan(""), 1}), DomainError);
}

TEST_CASE("Appendix A scalings take U to the backbone and back", "[taxonomy]") {
    // q = ξx, τ = λt, ε = νE turn U into σq⁴/2 + γq²: c4/(ξ²λ²) = σ/2, c2/λ² = γ.
    for (const Quartic u :
         {Quartic{0.3, -2.1}, Quartic{-0.3, 2.1}, Quartic{0.7, 1.3}, Quartic{2.5, 0},
          Quartic{0, 1.7}, Quartic{0, -4}, Quartic{0, 0}, Quartic{-1e-3, -50}}) {
        const Archetype a = archetype_of(u);
        const Scaling s = scaling_of(u);
        INFO("c4 = " << u.c4 << ", c2 = " << u.c2);
        const double xl2 = s.xi * s.xi * s.lambda * s.lambda;
        if (u.c4 != 0)
            CHECK(u.c4 / xl2 == Approx(a.sigma / 2.0).epsilon(1e-15));
        else
            CHECK(s.xi == 1);
        if (u.c2 != 0)
            CHECK(u.c2 / (s.lambda * s.lambda) == Approx(a.gamma).epsilon(1e-15));
        else
            CHECK(s.lambda == 1);
        CHECK(s.nu == Approx(s.xi * s.xi / (s.lambda * s.lambda)).epsilon(1e-16));
        for (double E : {-3.0, 0.0, 1e-9, 2.5}) {
            CHECK(relative_error(physical_energy(u, backbone_energy(u, E)), E) <= 2.3e-16);
            CHECK(relative_error(backbone_energy(u, physical_energy(u, E)), E) <= 2.3e-16);
        }
    }
    // ζ = sqrt(2|c4|) = ξλ (Appendix B).
    const Scaling s = scaling_of({0.3, -2.1});
    CHECK(s.xi * s.lambda == Approx(std::sqrt(0.6)).epsilon(1e-15));
}

TEST_CASE("potential, force and an exactly rounded energy", "[taxonomy]") {
    const Quartic u{0.3, -2.1};
    CHECK(potential(u, 2.0) == Approx(0.3 * 16 - 2.1 * 4).epsilon(1e-15));
    CHECK(force(u, 2.0) == Approx(-(4 * 0.3 * 8 - 2 * 2.1 * 2)).epsilon(1e-15));
    CHECK(force(u, 0.0) == 0);
    // motion_state.csv holds the exact energies of its states (mpmath): energy() rounds
    // them once, even where v²/2 and U(x) cancel to 1e-11 of their size.
    const ReferenceTable t("core/motion_state.csv");
    quartic::test::WorstError err;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Quartic q{t.number(i, "c4"), t.number(i, "c2")};
        const double E = energy(q, t.number(i, "x0"), t.number(i, "v0"));
        err.update(relative_error(E, t.number(i, "E")), t.text(i, "label"));
    }
    INFO("energy: " << err.describe());
    CHECK(err.value <= 2.3e-16);
}

TEST_CASE("well bottoms and barrier tops are rounded once from the exact value", "[taxonomy]") {
    const ReferenceTable t("core/energies.csv");
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Quartic u{t.number(i, "c4"), t.number(i, "c2")};
        INFO("c4 = " << u.c4 << ", c2 = " << u.c2);
        CHECK(potential_minimum(u) == t.number(i, "potential_minimum"));
        CHECK(separatrix_energy(u) == t.number(i, "separatrix_energy"));
    }
    CHECK(potential_minimum(bb(1, 1)) == 0);
    CHECK(potential_minimum(bb(0, 1)) == 0);
    CHECK(potential_minimum(bb(0, 0)) == 0);
    CHECK(potential_minimum(bb(0, -1)) == -inf);
    CHECK(potential_minimum(bb(-1, 1)) == -inf);
    CHECK(std::isnan(separatrix_energy(bb(1, 1))));
    CHECK(std::isnan(separatrix_energy(bb(-1, -1))));
}

TEST_CASE("classify: every archetype and energy class of the taxonomy", "[taxonomy]") {
    // (+1,+1) and (+1,0): odd above the equilibrium at E = 0.
    for (int g : {1, 0}) {
        CHECK(regime_of(bb(1, g), 0.0) == Regime::equilibrium);
        CHECK(regime_of(bb(1, g), 1e-300) == Regime::odd);
        CHECK(regime_of(bb(1, g), 7.0) == Regime::odd);
        CHECK(classify(bb(1, g), 1.0).spectral_class == 1);
    }
    // (+1,-1): well bottom, trapped (k > 1), separatrix, crossing (k < 1).
    const Quartic pm = bb(1, -1);
    CHECK(regime_of(pm, -0.5) == Regime::equilibrium);
    CHECK(regime_of(pm, std::nextafter(-0.5, 0.0)) == Regime::even_dc);
    CHECK(regime_of(pm, -1e-300) == Regime::even_dc);
    CHECK(regime_of(pm, 0.0) == Regime::separatrix);
    CHECK(regime_of(pm, 1e-300) == Regime::odd);
    // (-1,+1): centre, inside (class 2), barrier top, above it and below 0 unbound.
    const Quartic mp = bb(-1, 1);
    CHECK(regime_of(mp, 0.0) == Regime::equilibrium);
    CHECK(regime_of(mp, 0.25) == Regime::odd);
    CHECK(classify(mp, 0.25).spectral_class == 2);
    CHECK(regime_of(mp, std::nextafter(0.5, 0.0)) == Regime::odd);
    CHECK(regime_of(mp, 0.5) == Regime::separatrix);
    CHECK(regime_of(mp, std::nextafter(0.5, 1.0)) == Regime::unbound);
    CHECK(regime_of(mp, -0.1) == Regime::unbound);
    // The four lower-right archetypes run away at every energy, (0,0) rests at E = 0.
    for (double E : {-1.0, 0.0, 2.0}) {
        CHECK(regime_of(bb(-1, 0), E) == Regime::unbound);
        CHECK(regime_of(bb(-1, -1), E) == Regime::unbound);
        CHECK(regime_of(bb(0, -1), E) == Regime::unbound);
    }
    CHECK(regime_of(bb(0, 0), 0.0) == Regime::equilibrium);
    CHECK(regime_of(bb(0, 0), 1.0) == Regime::unbound);
    CHECK(classify(bb(-1, -1), 1.0).spectral_class == 2);
    // (0,+1): the harmonic oscillator, class 0.
    CHECK(regime_of(bb(0, 1), 0.0) == Regime::equilibrium);
    CHECK(regime_of(bb(0, 1), 3.0) == Regime::harmonic);
    CHECK(classify(bb(0, 1), 3.0).spectral_class == 0);
}

TEST_CASE("classify in physical units uses the rounded barrier energy", "[taxonomy]") {
    const Quartic u{-0.3, 2.1};  // E_sep = 2.1²/1.2 = 3.675 (not a double)
    const double top = separatrix_energy(u);
    CHECK(regime_of(u, top) == Regime::separatrix);
    CHECK(regime_of(u, std::nextafter(top, 0.0)) == Regime::odd);
    CHECK(regime_of(u, std::nextafter(top, 10.0)) == Regime::unbound);
    const Quartic w{0.3, -2.1};
    const double bottom = potential_minimum(w);
    CHECK(regime_of(w, bottom) == Regime::equilibrium);
    CHECK(regime_of(w, std::nextafter(bottom, 0.0)) == Regime::even_dc);
    CHECK_THROWS_AS(classify(w, std::nextafter(bottom, -10.0)), DomainError);
    CHECK(classify(w, -1.0).archetype == Archetype{1, -1});
}

TEST_CASE("classify refuses energies below the minimum and non-finite input", "[taxonomy]") {
    CHECK_THROWS_AS(classify(bb(1, 1), -1e-300), DomainError);
    CHECK_THROWS_WITH(classify(bb(1, -1), -0.75),
                      Catch::Contains("quartic::core::classify") && Catch::Contains("-0.75") &&
                          Catch::Contains("below the potential minimum"));
    CHECK_THROWS_AS(classify(bb(0, 1), -2.0), DomainError);
    CHECK_THROWS_AS(classify(bb(0, 0), -2.0), DomainError);
    CHECK_THROWS_AS(classify(bb(1, 1), std::nan("")), DomainError);
    CHECK_THROWS_AS(classify(bb(1, 1), inf), DomainError);
    CHECK_THROWS_AS(classify({inf, 1}, 1.0), DomainError);
    CHECK_NOTHROW(classify(bb(-1, 1), -1e300));  // unbound, not refused
}

TEST_CASE("regime names", "[taxonomy]") {
    CHECK(to_string(Regime::odd) == "odd");
    CHECK(to_string(Regime::even_dc) == "even_dc");
    CHECK(to_string(Regime::separatrix) == "separatrix");
    CHECK(to_string(Regime::harmonic) == "harmonic");
    CHECK(to_string(Regime::equilibrium) == "equilibrium");
    CHECK(to_string(Regime::unbound) == "unbound");
}
