// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "accuracy.hpp"
#include "core/error.hpp"
#include "core/motion.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::bb;
using quartic::test::ReferenceTable;
using quartic::test::Trajectory;

namespace {

Trajectory trajectory(const Motion& m) {
    return {[m](double t) { return m.position(t); }, [m](double t) { return m.velocity(t); },
            m.params().T};
}

}  // namespace

TEST_CASE("canonical motions match the Jacobi solutions to 1e-13", "[motion]") {
    // The series itself is checked on this table in test_series; here through Motion.
    const ReferenceTable t("core/motion_canonical.csv");
    const auto e = compare_trajectories(t, [](const ReferenceTable& t, std::size_t i) {
        return trajectory(
            Motion::canonical({t.number(i, "c4"), t.number(i, "c2")}, t.number(i, "E")));
    });
    check_trajectory_errors(e, 1e-13);
}

TEST_CASE("motions from arbitrary (x0, v0) match mpmath to 1e-13", "[motion]") {
    // motion_state.csv: every bound archetype and regime, left and right wells, turning
    // points, physical units, states exactly on both separatrices, near-separatrix states
    // with 1 - k ~ 1e-12 (crossing), k - 1 ~ 1e-12 (trapped) and, for (-1,+1), a state
    // whose exact energy lies 1e-22 below the barrier (1 - k ~ 1e-11). References: Jacobi
    // functions at a shift computed by mpmath from the state (checked against odefun).
    const ReferenceTable t("core/motion_state.csv");
    const auto e = compare_trajectories(t, [](const ReferenceTable& t, std::size_t i) {
        return trajectory(Motion::from_state({t.number(i, "c4"), t.number(i, "c2")},
                                             t.number(i, "x0"), t.number(i, "v0")));
    });
    check_trajectory_errors(e, 1e-13);
}

TEST_CASE("motions of amplitude 2^-600 to 2^300: the table rescaled (Appendix A)", "[motion]") {
    // X = λ x, T = τ t with λ, τ powers of two: c4' = c4/(λ²τ²), c2' = c2/τ²,
    // (X0, V0) = (λ x0, λ v0/τ), and X(T) = λ x(T/τ), exactly. Amplitudes, rates and
    // energies from 2^-1800 (below the doubles' normal range) to 2^1000.
    const ReferenceTable t("core/motion_state.csv");
    for (const auto& [ls, ts] : {std::pair{-500, 0}, std::pair{-600, 300}, std::pair{300, -200},
                                 std::pair{0, 400}, std::pair{0, -400}}) {
        INFO("lambda = 2^" << ls << ", tau = 2^" << ts);
        const auto e = compare_trajectories(t, [ls, ts](const ReferenceTable& t, std::size_t i) {
            const Quartic u{std::ldexp(t.number(i, "c4"), -2 * ls - 2 * ts),
                            std::ldexp(t.number(i, "c2"), -2 * ts)};
            const Motion m = Motion::from_state(u, std::ldexp(t.number(i, "x0"), ls),
                                                std::ldexp(t.number(i, "v0"), ls - ts));
            return Trajectory{
                [m, ls, ts](double tt) { return std::ldexp(m.position(std::ldexp(tt, ts)), -ls); },
                [m, ls, ts](double tt) {
                    return std::ldexp(m.velocity(std::ldexp(tt, ts)), ts - ls);
                },
                std::ldexp(m.params().T, -ts)};
        });
        check_trajectory_errors(e, 1e-13);
    }
}

TEST_CASE("from_state is the canonical motion shifted and signed", "[motion]") {
    for (const auto& [u, x0, v0] :
         {std::tuple{bb(1, 1), 0.3, -0.7}, std::tuple{bb(1, -1), -1.2, 0.3},
          std::tuple{bb(1, -1), 0.4, -0.9}, std::tuple{bb(-1, 1), -0.2, -0.5},
          std::tuple{Quartic{0, 1.7}, 0.3, -0.8}}) {
        const Motion m = Motion::from_state(u, x0, v0);
        const Motion c = Motion::canonical(u, energy(u, x0, v0));
        INFO("x0 = " << x0 << ", v0 = " << v0);
        CHECK(m.position(0) == Approx(x0).margin(1e-15));
        CHECK(m.velocity(0) == Approx(v0).margin(1e-15));
        CHECK(m.regime() == c.regime());
        for (double t : {0.0, 0.4, 3.3})
            CHECK(m.position(t) == Approx(m.sign() * c.position(t + m.time_shift())).margin(1e-14));
        CHECK(std::abs(m.time_shift()) <= m.params().T / 2);
    }
    // Trapped in the left well: sign -1, and the motion never leaves x < 0.
    const Motion left = Motion::from_state(bb(1, -1), -0.8, -0.1);
    CHECK(left.regime() == Regime::even_dc);
    CHECK(left.sign() == -1);
    for (double t = 0; t < 10; t += 0.37) CHECK(left.position(t) < 0);
    // On the (+1,-1) separatrix from the left side; on the (-1,+1) one moving down.
    const Motion sl = Motion::from_state(bb(1, -1), -1.0, -1.0);
    CHECK(sl.regime() == Regime::separatrix);
    CHECK(sl.sign() == -1);
    const Motion sd = Motion::from_state(bb(-1, 1), 0.5, -0.75);
    CHECK(sd.sign() == -1);
    CHECK(sd.position(50.0) == Approx(-1.0).margin(1e-15));
}

TEST_CASE("from_state: resting states are equilibria, exactly", "[motion]") {
    struct Rest {
        Quartic u;
        double x0;
    };
    for (const Rest& r :
         {Rest{bb(1, -1), 1.0}, Rest{bb(1, -1), -1.0}, Rest{bb(-1, 1), 1.0}, Rest{bb(-1, 1), -1.0},
          Rest{bb(1, 1), 0.0}, Rest{bb(-1, -1), 0.0}, Rest{bb(0, 1), 0.0}, Rest{bb(0, 0), 3.5},
          Rest{bb(0, -1), 0.0}, Rest{Quartic{0.5, -0.25}, 0.5}}) {
        const Motion m = Motion::from_state(r.u, r.x0, 0.0);
        INFO("c4 = " << r.u.c4 << ", c2 = " << r.u.c2 << ", x0 = " << r.x0);
        CHECK(m.regime() == Regime::equilibrium);
        CHECK(m.position(7.7) == r.x0);
        CHECK(m.velocity(7.7) == 0);
        CHECK(m.params().dc == r.x0);
        CHECK(!m.series().has_value());
    }
    // A hair off the well bottom is a (tiny) oscillation, not an equilibrium.
    CHECK(Motion::from_state(bb(1, -1), 1.0 + 1e-8, 0.0).regime() == Regime::even_dc);
    // ... also a hair off it in x0 and v0 both, below the rounding of x (a state from
    // the rigid body's even_dc axis): the small oscillation of the linearized well,
    // v(t) = v0 cos ωt - δ ω sin ωt, with ω² = U''(x_b) = -4 c2 at the bottom
    // x_b² = -c2/(2 c4) and δ = x0 - x_b = (x0² - x_b²)/(x0 + x_b), the numerator by fma
    // (exact to one rounding).
    const Quartic well{0.5, -1.5487009744333986};
    const double x0 = 1.2444681492241569, v0 = -5.6536977690878063e-18;
    const Motion tiny = Motion::from_state(well, x0, v0);
    CHECK(tiny.regime() == Regime::even_dc);
    const double bottom2 = -well.c2 / (2 * well.c4);  // exact: c4 = 1/2
    const double delta = std::fma(x0, x0, -bottom2) / (x0 + std::sqrt(bottom2));
    const double omega = std::sqrt(-4 * well.c2);
    for (double t : {0.0, 0.3, 1.7, 25.0}) {
        INFO("t = " << t);
        CHECK(tiny.position(t) == Approx(x0).epsilon(1e-16));
        const double v = v0 * std::cos(omega * t) - delta * omega * std::sin(omega * t);
        CHECK(tiny.velocity(t) == Approx(v).epsilon(1e-9));
    }
    // Canonical equilibria rest at the canonical start.
    CHECK(Motion::canonical({0.3, -2.1}, potential_minimum({0.3, -2.1})).position(1.0) ==
          Approx(std::sqrt(3.5)).epsilon(1e-15));
    CHECK(Motion::canonical(bb(-1, 1), 0.0).position(1.0) == 0);
}

TEST_CASE("from_state and canonical refuse unbound motion", "[motion]") {
    // (-1,+1) outside the barriers, above them, and the lower-right archetypes.
    CHECK_THROWS_WITH(Motion::from_state(bb(-1, 1), 2.0, 0.0),
                      Catch::Contains("from_state") && Catch::Contains("unbound") &&
                          Catch::Contains("outside the barriers"));
    CHECK_THROWS_WITH(Motion::from_state(bb(-1, 1), 1.5, -3.0), Catch::Contains("unbound"));
    CHECK_THROWS_AS(Motion::from_state(bb(-1, 1), 0.0, 1.1), DomainError);
    CHECK_THROWS_AS(Motion::from_state(bb(-1, 1), 1.0, 1e-9), DomainError);  // off the top
    CHECK_THROWS_AS(Motion::from_state(bb(-1, -1), 0.1, 0.0), DomainError);
    CHECK_THROWS_AS(Motion::from_state(bb(-1, 0), 0.0, 0.1), DomainError);
    CHECK_THROWS_AS(Motion::from_state(bb(0, -1), 0.2, 0.0), DomainError);
    CHECK_THROWS_AS(Motion::from_state(bb(0, 0), 0.0, 1.0), DomainError);
    CHECK_THROWS_AS(Motion::from_state(bb(1, 1), std::nan(""), 0.0), DomainError);
    CHECK_THROWS_WITH(Motion::canonical(bb(-1, 1), 0.75),
                      Catch::Contains("canonical") && Catch::Contains("unbound"));
    CHECK_THROWS_AS(Motion::canonical(bb(-1, -1), 1.0), DomainError);
    CHECK_THROWS_AS(Motion::canonical(bb(1, 1), -1.0), DomainError);  // below the minimum
}

TEST_CASE("physical motion is the backbone motion rescaled (Appendix A)", "[motion]") {
    // x(t) = q(λt)/ξ with q from (ξ x0, (ξ/λ) v0) in the backbone (σ, γ) = archetype.
    for (const auto& [u, x0, v0] :
         {std::tuple{Quartic{0.3, -2.1}, 1.0, 0.5}, std::tuple{Quartic{0.3, -2.1}, 0.1, 3.0},
          std::tuple{Quartic{-0.3, 2.1}, 0.5, 1.0}, std::tuple{Quartic{0.7, 1.3}, 0.4, -2.0},
          std::tuple{Quartic{2.5, 0}, -0.3, 0.2}, std::tuple{Quartic{0, 1.7}, 0.3, -0.8}}) {
        const Scaling s = scaling_of(u);
        const Motion phys = Motion::from_state(u, x0, v0);
        const Motion back =
            Motion::from_state(backbone_quartic(archetype_of(u)), s.xi * x0, s.xi / s.lambda * v0);
        INFO("c4 = " << u.c4 << ", c2 = " << u.c2);
        CHECK(phys.regime() == back.regime());
        CHECK(phys.params().T == Approx(back.params().T / s.lambda).epsilon(1e-14));
        for (double t : {0.3, 2.0, 9.1})
            CHECK(phys.position(t) == Approx(back.position(s.lambda * t) / s.xi).margin(1e-14));
    }
}

TEST_CASE("the harmonic archetype from any state is x0 cos wt + (v0/w) sin wt", "[motion]") {
    const Quartic u{0, 1.7};
    const double w = std::sqrt(3.4);
    for (const auto& [x0, v0] : {std::pair{0.3, -0.8}, std::pair{-2.0, 0.0}, std::pair{0.0, 5.0}}) {
        const Motion m = Motion::from_state(u, x0, v0);
        CHECK(m.regime() == Regime::harmonic);
        for (double t : {0.0, 0.7, -3.1, 40.0}) {
            const double want = x0 * std::cos(w * t) + v0 / w * std::sin(w * t);
            CHECK(m.position(t) == Approx(want).margin(1e-14 * std::hypot(x0, v0 / w)));
        }
    }
}

TEST_CASE("energy is conserved along motions from a state", "[motion]") {
    for (const auto& [u, x0, v0] :
         {std::tuple{bb(1, -1), 1.3, -0.7238}, std::tuple{bb(-1, 1), 0.3, 0.9},
          std::tuple{Quartic{0.3, -2.1}, -2.0, 0.0}}) {
        const Motion m = Motion::from_state(u, x0, v0);
        const double E0 = energy(u, x0, v0);
        double worst = 0;
        for (double t = -20; t < 20; t += 0.173)
            worst = std::max(worst, std::abs(energy(u, m.position(t), m.velocity(t)) - E0));
        INFO("worst |E(t) - E0| = " << worst);
        CHECK(worst <= 1e-14);
    }
}

TEST_CASE("random states: the start is reproduced and the flow composes", "[motion]") {
    // For states drawn across every bound archetype (physical units too): x(0), v(0)
    // give back (x0, v0), and the motion through (x(s), v(s)) is x(t + s).
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    quartic::test::WorstError start, flow;
    for (const Quartic u : {bb(1, 1), bb(1, 0), bb(1, -1), bb(-1, 1), Quartic{0.3, -2.1},
                            Quartic{-0.3, 2.1}, Quartic{0, 1.7}}) {
        for (int n = 0; n < 400; ++n) {
            const double x0 = 1.9 * unit(rng), v0 = 1.9 * unit(rng);
            if (classify(u, energy(u, x0, v0)).regime == Regime::unbound) continue;
            Motion m = [&] {
                try {
                    return Motion::from_state(u, x0, v0);
                } catch (const DomainError&) {  // (-1,+1) outside the barriers
                    return Motion::canonical(u, 0.0);
                }
            }();
            if (m.regime() == Regime::equilibrium) continue;
            const double scale = std::hypot(std::sqrt(m.params().A1), std::abs(v0));
            std::string at = "c4=" + std::to_string(u.c4);
            at.append(" x0=").append(std::to_string(x0)).append(" v0=").append(std::to_string(v0));
            start.update(
                std::max(std::abs(m.position(0) - x0), std::abs(m.velocity(0) - v0)) / scale, at);
            const double s = 3.7 * unit(rng);
            const Motion later = Motion::from_state(u, m.position(s), m.velocity(s));
            for (double t : {0.0, 0.9, -2.3})
                flow.update(std::abs(later.position(t) - m.position(t + s)) / scale, at);
        }
    }
    INFO("start: " << start.describe() << "; flow: " << flow.describe());
    CHECK(start.value <= 1e-14);
    CHECK(flow.value <= 1e-13);
}
