// SPDX-License-Identifier: BSD-3-Clause
// The flip timing (core/flip_timing.hpp) against mpmath (tests/data/spacecraft/flip.csv,
// made by make_spacecraft_tables.py): the spectral half period and plateau fraction, and
// the RK4 measurement from the sign changes of ω2, whose error is estimated from RK4
// itself by halving the step.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/flip_timing.hpp"
#include "core/spacecraft_setup.hpp"
#include "reference_table.hpp"

using namespace quartic::core;

TEST_CASE("Spectral flip interval T/2 and plateau fraction match mpmath", "[flip_timing]") {
    const quartic::test::ReferenceTable tab("spacecraft/flip.csv");
    REQUIRE(tab.size() == 10);
    std::vector<double> delta;
    for (std::size_t r = 0; r < tab.size(); ++r) delta.push_back(tab.number(r, "delta"));
    const auto curve = flip_timing_curve(delta);
    double previous = 0;
    for (std::size_t r = 0; r < tab.size(); ++r) {
        const FlipTimingPoint& p = curve[r];
        INFO("delta = " << p.distance);
        CHECK(p.T == Approx(tab.number(r, "T")).epsilon(1e-14));
        CHECK(p.spectral.flip_interval == Approx(tab.number(r, "flip_interval")).epsilon(1e-14));
        CHECK(p.spectral.plateau_fraction ==
              Approx(tab.number(r, "plateau_fraction")).epsilon(1e-12));
        // Toward the separatrix (δ falling) the body lingers longer on the plateau.
        CHECK(p.spectral.plateau_fraction > previous);
        previous = p.spectral.plateau_fraction;
        CHECK(p.rk4.flip_interval == 0);  // not asked for
    }
    CHECK(curve.back().spectral.plateau_fraction > 0.86);
}

TEST_CASE("RK4's flip interval agrees with T/2 to RK4's own accuracy", "[flip_timing]") {
    for (const double delta : {0.5, 1e-2, 1e-4, 1e-6}) {
        const NormalizedBody b =
            normalized_body_at_gap(1.0, delta, normalized_moments, StartPhase::plateau);
        const FlipTiming s = spectral_flip_timing(b.inertia, b.omega0);
        const FlipTiming coarse = rk4_flip_timing(b.inertia, b.omega0, b.T / 4096, 1.4 * b.T);
        const FlipTiming fine = rk4_flip_timing(b.inertia, b.omega0, b.T / 8192, 1.4 * b.T);
        // RK4 is fourth order: the coarse run's error is about 16/15 of the change.
        const double estimate = 16.0 / 15 * std::abs(coarse.flip_interval - fine.flip_interval);
        const double floor = 1e-14 * s.flip_interval;  // round-off of the measurement
        INFO("delta = " << delta << ": coarse " << coarse.flip_interval - s.flip_interval
                        << ", fine " << fine.flip_interval - s.flip_interval << ", estimate "
                        << estimate);
        CHECK(coarse.zero_crossings == 3);
        CHECK(std::abs(coarse.flip_interval - s.flip_interval) <= 1.5 * estimate + floor);
        CHECK(std::abs(fine.flip_interval - s.flip_interval) <= 1.5 * estimate / 16 + floor);
        CHECK(fine.plateau_fraction == Approx(s.plateau_fraction).epsilon(1e-9));
        CHECK(coarse.energy_drift < 1e-10);
    }
}

TEST_CASE("A wrong clock would be caught: RK4 measures the period it integrates", "[flip_timing]") {
    // The same body started with C3 one part in 1e-6 off: its own T/2 differs from the
    // first body's by far more than RK4's error.
    const NormalizedBody a =
        normalized_body_at_gap(1.0, 1e-3, normalized_moments, StartPhase::plateau);
    const NormalizedBody b =
        normalized_body_at_gap(1.0, 1e-3 * (1 + 1e-6), normalized_moments, StartPhase::plateau);
    const FlipTiming ra = rk4_flip_timing(a.inertia, a.omega0, a.T / 8192, 1.4 * a.T);
    CHECK(std::abs(ra.flip_interval - a.T / 2) < 1e-11 * a.T);
    CHECK(std::abs(ra.flip_interval - b.T / 2) > 1e-8 * a.T);
}

TEST_CASE("Flip timing needs a flipping body and a level in (0, 1)", "[flip_timing]") {
    CHECK_THROWS_AS(spectral_flip_timing({2, 2, 1}, {0.3, -0.4, 1.5}), DomainError);
    CHECK_THROWS_AS(spectral_flip_timing({8, 5, 3}, {0.6, -1.6, 1.2}), DomainError);  // C1 = C3
    const NormalizedBody b = normalized_body(1.0, 16.0);
    CHECK_THROWS_AS(spectral_flip_timing(b.inertia, b.omega0, 1.0), DomainError);
    CHECK_THROWS_AS(rk4_flip_timing(b.inertia, b.omega0, 0.01, 10.0), DomainError);  // < 3 flips
    // From the paper's phase (ω2 = 0 at t = 0) the first sign change is at t = 0.
    const FlipTiming r = rk4_flip_timing(b.inertia, b.omega0, 16.0 / 8192, 1.1 * 16);
    CHECK(r.flip_interval == Approx(8).epsilon(1e-10));
}
