// SPDX-License-Identifier: BSD-3-Clause
// The paper's normalized spacecraft (core/spacecraft_setup.hpp) against mpmath: the
// modulus k with 4K(k)/sqrt(C1) = T (tests/data/spacecraft/normalized.csv, made by
// make_spacecraft_tables.py), Boost's ellint_1 at the k found, and the body it builds.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/rigid_body.hpp"
#include "core/spacecraft_setup.hpp"
#include "reference_table.hpp"

using namespace quartic::core;

TEST_CASE("The root finder's k'2 and k match mpmath for T = 8, 16, 32", "[spacecraft_setup]") {
    const quartic::test::ReferenceTable tab("spacecraft/normalized.csv");
    REQUIRE(tab.size() == 6);
    for (std::size_t r = 0; r < tab.size(); ++r) {
        const double C1 = tab.number(r, "C1"), T = tab.number(r, "T");
        INFO("C1 = " << C1 << ", T = " << T);
        const double kp2 = dzhanibekov_gap(C1, T);
        CHECK(kp2 == Approx(tab.number(r, "kp2")).epsilon(4e-15));
        const NormalizedBody b = normalized_body(C1, T);
        // k is the double nearest mpmath's (to within rounding of the 25-digit table).
        const double k = tab.number(r, "k");
        CHECK(std::abs(b.k - k) <= 0.5 * (std::nextafter(k, 2.0) - k) * 1.01);
        CHECK(b.kp2 == kp2);
        CHECK(b.C1 == C1);
        CHECK(b.C3 == C1 * b.k * b.k);
        CHECK(b.T == T);
    }
}

TEST_CASE("4K(k)/sqrt(C1) = T at the k found, by Boost's ellint_1", "[spacecraft_setup]") {
    const quartic::test::ReferenceTable tab("spacecraft/normalized.csv");
    for (std::size_t r = 0; r < tab.size(); ++r) {
        const double C1 = tab.number(r, "C1"), T = tab.number(r, "T");
        const NormalizedBody b = normalized_body(C1, T);
        const double T_k = 4 * boost::math::ellint_1(b.k) / std::sqrt(C1);
        // A double k realizes T only to |dT/dk| times its rounding (half an ulp): 1e-15
        // relative at T = 8, 1e-13 at 16 and 4e-12 at 32 (the paper's T = 32 is that
        // close to the separatrix). That bound, and 1e-12 relative where it is smaller.
        const double half_ulp = 0.5 * (std::nextafter(b.k, 2.0) - b.k);
        const double representable = std::abs(tab.number(r, "dT_dk")) * half_ulp;
        INFO("C1 = " << C1 << ", T = " << T << ", 4K(k)/sqrt(C1) - T = " << T_k - T
                     << ", representable " << representable);
        CHECK(std::abs(T_k - T) <= std::max(1e-12 * T, 1.05 * representable + 4e-15 * T));
        if (representable < 1e-13 * T) CHECK(std::abs(T_k - T) <= 1e-12 * T);
        // From the gap itself, which a double holds to full relative precision, the
        // period is exact to round-off: K = R_F(0, k'², 1) (DLMF 19.25.1).
        CHECK(4 * boost::math::ellint_rf(0.0, b.kp2, 1.0) / std::sqrt(C1) ==
              Approx(T).epsilon(1e-14));
    }
}

TEST_CASE("The normalized body starts at y(0) = (1, 0, k) and keeps the clock",
          "[spacecraft_setup]") {
    for (const double T : {8.0, 16.0, 32.0}) {
        const NormalizedBody nb = normalized_body(1.0, T);
        INFO("T = " << T);
        // (8, 5, 3): y = (ω1, -ω2/2, ω3/2) exactly.
        CHECK(nb.inertia == normalized_moments);
        CHECK(nb.omega0[0] == 1);
        CHECK(nb.omega0[1] == 0);
        CHECK(!std::signbit(nb.omega0[1]));
        CHECK(nb.omega0[2] == 2 * nb.k);
        const TorqueFreeBody body(nb.inertia, nb.omega0);
        CHECK(body.C1() == 1);
        CHECK(body.C3() == Approx(nb.k * nb.k).epsilon(1e-16));
        CHECK(body.branch() == Branch::c1_greater);
        CHECK(body.T() == Approx(T).epsilon(4e-12));
    }
    const NormalizedBody p = normalized_body(1.0, 16.0, normalized_moments, StartPhase::plateau);
    CHECK(p.y0[0] == std::sqrt(p.kp2));
    CHECK(p.y0[1] == p.k);
    CHECK(p.y0[2] == 0);
    const TorqueFreeBody body(p.inertia, p.omega0);
    // On the plateau the gap C1 - C3 = y1² is held to full precision: T to round-off.
    CHECK(body.T() == Approx(16).epsilon(1e-14));
}

TEST_CASE("Other moments: ω(0) follows the scalings of eq:asym_euler", "[spacecraft_setup]") {
    const Vec3 I{3, 2, 1};
    const Vec3 s = scaled_rate_factors(I);
    CHECK(s[0] == Approx(1).epsilon(1e-16));                    // sqrt(2·1/(2·1))
    CHECK(s[1] == Approx(-std::sqrt(1.0 / 3)).epsilon(1e-15));  // -sqrt(1·1/(3·1))
    CHECK(s[2] == Approx(std::sqrt(1.0 / 3)).epsilon(1e-15));   // sqrt(1·2/(3·2))
    const NormalizedBody b = normalized_body(2.0, 10.0, I);
    const TorqueFreeBody body(b.inertia, b.omega0);
    CHECK(body.C1() == Approx(2).epsilon(1e-15));
    CHECK(body.T() == Approx(10).epsilon(1e-13));
}

TEST_CASE("Periods the family does not have are refused", "[spacecraft_setup]") {
    // The shortest clock is 2π/√C1 (C3 -> 0).
    CHECK_THROWS_AS(dzhanibekov_gap(1.0, 2 * std::numbers::pi), DomainError);
    CHECK_THROWS_AS(dzhanibekov_gap(4.0, 3.1), DomainError);
    CHECK_NOTHROW(dzhanibekov_gap(4.0, 3.2));
    CHECK_THROWS_AS(dzhanibekov_gap(0.0, 8.0), DomainError);
    CHECK_THROWS_AS(dzhanibekov_gap(1.0, INFINITY), DomainError);
    CHECK_THROWS_AS(normalized_body(1.0, 8.0, {3, 5, 8}), DomainError);
    CHECK_THROWS_AS(normalized_body(1.0, 8.0, {5, 5, 3}), DomainError);
    CHECK_THROWS_AS(normalized_body_at_gap(1.0, 0.0), DomainError);
    CHECK_THROWS_AS(normalized_body_at_gap(1.0, 1.0), DomainError);
    try {
        dzhanibekov_gap(1.0, 6.0);
        FAIL("no DomainError");
    } catch (const DomainError& e) {
        CHECK(std::string(e.what()).find("dzhanibekov_gap") != std::string::npos);
        CHECK(std::string(e.what()).find("T = 6") != std::string::npos);
    }
}
