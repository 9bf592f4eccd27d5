// SPDX-License-Identifier: BSD-3-Clause
// Moments from geometry (core/body_family.hpp) against values worked by hand with the
// parallel-axis theorem, and the members of the three kinds of family.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/body_family.hpp"
#include "core/error.hpp"

using namespace quartic::core;

TEST_CASE("A point mass adds m d² to the two moments off its axis", "[body_family]") {
    // 0.2 at d = 1.5 on axis 3: 0.2 · 2.25 = 0.45 on I1 and I2.
    const Vec3 I = with_point_mass({3, 2, 1}, 3, 0.2, 1.5);
    CHECK(I[0] == Approx(3.45).epsilon(1e-15));
    CHECK(I[1] == Approx(2.45).epsilon(1e-15));
    CHECK(I[2] == 1);
    // The sign of d does not matter; axis 1 adds to I2 and I3.
    const Vec3 J = with_point_mass({3, 2, 1}, 1, 0.5, -2);
    CHECK(J[0] == 3);
    CHECK(J[1] == 4);
    CHECK(J[2] == 3);
}

TEST_CASE("A pair of rods adds 2 m (r0² + r0 L + L²/3)", "[body_family]") {
    // Rods of 0.5 each on axis 1, from r0 = 0.5 to 2.5: ∫_{0.5}^{2.5} (0.5/2) r² dr
    // = 0.25 (2.5³ - 0.5³)/3 = 0.25 · 15.5/3 = 1.291666..., twice: 2.583333...
    const Vec3 I = with_rod_pair({3, 2, 1}, 1, 0.5, 0.5, 2.0);
    CHECK(I[0] == 3);
    CHECK(I[1] == Approx(2 + 31.0 / 12).epsilon(1e-15));
    CHECK(I[2] == Approx(1 + 31.0 / 12).epsilon(1e-15));
    // From the hub (r0 = 0): m L²/3 each, the textbook rod about its end.
    const Vec3 J = with_rod_pair({1, 1, 1}, 2, 3.0, 0.0, 2.0);
    CHECK(J[0] == Approx(1 + 2 * 3.0 * 4 / 3).epsilon(1e-15));
    CHECK(J[1] == 1);
}

TEST_CASE("A pair of tip masses adds 2 m (r0 + L)²", "[body_family]") {
    const Vec3 I = with_tip_mass_pair({3, 2, 1}, 2, 0.1, 0.5, 1.5);  // 2 · 0.1 · 4 = 0.8
    CHECK(I[0] == Approx(3.8).epsilon(1e-15));
    CHECK(I[1] == 2);
    CHECK(I[2] == Approx(1.8).epsilon(1e-15));
}

TEST_CASE("The energy-ratio state has |L| and 2 E I2 / L² as asked", "[body_family]") {
    // I = (3, 2, 1), ratio 1, |L| = 1 by hand: ω1² = (1 - 1/2)/(3·2) = 1/12,
    // ω3² = (3/2 - 1)/(1·2) = 1/4; L² = 9/12 + 1/4 = 1, 2E = 3/12 + 1/4 = 1/2 = L²/I2.
    const Vec3 w = omega_for_energy_ratio({3, 2, 1}, 1.0, 1.0);
    CHECK(w[0] == Approx(std::sqrt(1.0 / 12)).epsilon(1e-15));
    CHECK(w[1] == 0);
    CHECK(w[2] == Approx(0.5).epsilon(1e-15));
    // Any order of the moments, any ratio inside (I2/I1, I2/I3), any |L|.
    const Vec3 I{1.5, 4.0, 2.5};
    const Vec3 v = omega_for_energy_ratio(I, 0.8, 2.0);
    CHECK(v[2] == 0);  // the median moment, 2.5, is axis 3
    double L2 = 0;
    for (int i = 0; i < 3; ++i) L2 += I[i] * I[i] * v[i] * v[i];
    CHECK(L2 == Approx(4).epsilon(1e-14));
    CHECK(energy_ratio(I, v) == Approx(0.8).epsilon(1e-14));
    CHECK_THROWS_AS(omega_for_energy_ratio({3, 2, 1}, 2.0 / 3, 1.0), DomainError);
    CHECK_THROWS_AS(omega_for_energy_ratio({3, 2, 1}, 2.0, 1.0), DomainError);
}

TEST_CASE("Family members: the geometry, and what is held fixed", "[body_family]") {
    const BodyFamily held_h =
        BodyFamily::moving_mass({3, 2, 1}, 3, 0.2, SpinHold::momentum, {1.0, 0.0, 0.5});
    const FamilyMember m = held_h.at(1.5);
    CHECK(m.parameter == 1.5);
    CHECK(m.inertia[0] == Approx(3.45).epsilon(1e-15));
    CHECK(m.omega0[0] == Approx(1 / 3.45).epsilon(1e-15));  // h = I ω held
    CHECK(m.omega0[2] == 0.5);
    CHECK(held_h.parameter_name() == "distance");

    const BodyFamily held_w = BodyFamily::appendage(Sweep::rod_pair, {3, 2, 1}, 1, 0.5, 0.5,
                                                    SpinHold::omega, {0.1, 1.0, 0.2});
    const FamilyMember r = held_w.at(2.0);
    CHECK(r.inertia[1] == Approx(2 + 31.0 / 12).epsilon(1e-15));
    CHECK(r.omega0[1] == 1.0);
    CHECK(held_w.parameter_name() == "length");
    CHECK_THROWS_AS(held_w.at(-1.0), DomainError);

    const BodyFamily e = BodyFamily::energy_sweep({3, 2, 1}, 1.0);
    CHECK(energy_ratio(e.at(1.1).inertia, e.at(1.1).omega0) == Approx(1.1).epsilon(1e-14));
    CHECK(e.parameter_name() == "energy ratio");
    CHECK_THROWS_AS(e.at(0.5), DomainError);
    CHECK_THROWS_AS(BodyFamily::moving_mass({3, 2, 1}, 4, 0.2, SpinHold::omega, {1, 0, 0}),
                    DomainError);
    CHECK_THROWS_AS(BodyFamily::moving_mass({3, 2, 1}, 1, 0.2, SpinHold::omega, {0, 0, 0}),
                    DomainError);
}
