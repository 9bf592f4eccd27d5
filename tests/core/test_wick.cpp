// SPDX-License-Identifier: BSD-3-Clause
// The imaginary-time images of the bound motions (core/wick.hpp) against the mpmath
// table tests/data/wick/wick_images.csv (make_wick_table.py: q(iτ) from ellipfun at the
// complex argument iΩ_L τ, an independent route) and against RK4 of each image's own
// equation, integrated to its escape.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "core/error.hpp"
#include "core/grid.hpp"
#include "core/wick.hpp"
#include "reference_table.hpp"

using namespace quartic;
using core::WickBranch;
using quartic::test::ReferenceTable;
using quartic::test::WorstError;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// Every bound regime at three energies, one within 1e-6 of its separatrix where it has
// one ((+1,-1) over the barrier and inside a well, (-1,+1)); the others at 1e-6 above
// their equilibrium, as the table has them.
struct Case {
    const char* regime;
    int sigma, gamma;
    double eps;
};
const Case cases[] = {
    {"single_well", 1, 1, 1e-6},
    {"single_well", 1, 1, 0.5},
    {"single_well", 1, 1, 20},
    {"pure_quartic", 1, 0, 1e-6},
    {"pure_quartic", 1, 0, 1},
    {"pure_quartic", 1, 0, 100},
    {"double_well_over", 1, -1, 1e-6},
    {"double_well_over", 1, -1, 0.3},
    {"double_well_over", 1, -1, 5},
    {"double_well_inside", 1, -1, -1e-6},
    {"double_well_inside", 1, -1, -0.2},
    {"double_well_inside", 1, -1, -0.45},
    {"barrier_well", -1, 1, 0.499999},
    {"barrier_well", -1, 1, 0.2},
    {"barrier_well", -1, 1, 1e-3},
    {"harmonic", 0, 1, 1e-6},
    {"harmonic", 0, 1, 1},
    {"harmonic", 0, 1, 100},
};

core::WickImage image_of(const Case& c, std::optional<WickBranch> b = {}) {
    return core::wick_image(core::backbone_quartic({c.sigma, c.gamma}), c.eps, b);
}

std::string name_of(const Case& c) {
    return std::string(c.regime) + " eps=" + std::to_string(c.eps);
}

// The branches of a case: its own, and for the harmonic archetype both.
std::vector<WickBranch> branches_of(const Case& c) {
    if (c.sigma == 0) return {WickBranch::bounce, WickBranch::transit};
    return {c.sigma > 0 ? WickBranch::bounce : WickBranch::transit};
}

// The time the closed form reaches |Q| = level (harmonic: a cosh or a sinh of Ω0 τ).
double harmonic_escape(const core::WickImage& w, double level) {
    const double a = w.q0 > 0 ? w.q0 : w.v0 / w.real.Omega0;
    return (w.branch == WickBranch::bounce ? std::acosh(level / a) : std::asinh(level / a)) /
           w.real.Omega0;
}

}  // namespace

TEST_CASE("wick: each image's archetype, energy and start", "[core][wick]") {
    using core::Archetype;
    struct Want {
        Case c;
        Archetype image;
        WickBranch branch;
    };
    const Want want[] = {
        {{"", 1, 1, 0.5}, {-1, -1}, WickBranch::bounce},
        {{"", 1, 0, 0.5}, {-1, 0}, WickBranch::bounce},
        {{"", 1, -1, 0.5}, {-1, 1}, WickBranch::bounce},
        {{"", 1, -1, -0.2}, {-1, 1}, WickBranch::bounce},
        {{"", -1, 1, 0.2}, {-1, -1}, WickBranch::transit},
        {{"", 0, 1, 0.5}, {0, -1}, WickBranch::bounce},
    };
    for (const Want& x : want) {
        INFO(x.c.sigma << "," << x.c.gamma << " eps=" << x.c.eps);
        const core::WickImage w = image_of(x.c);
        CHECK(w.branch == x.branch);
        CHECK(core::archetype_of(w.image) == x.image);
        CHECK(core::image_archetype({x.c.sigma, x.c.gamma}, w.branch) == x.image);
        if (x.branch == WickBranch::bounce) {
            CHECK(w.image_energy == -x.c.eps);  // even branch: -ε
            CHECK(w.v0 == 0);
            CHECK(w.q0 * w.q0 == Approx(w.real.A1).epsilon(1e-15));
        } else {
            CHECK(w.image_energy == x.c.eps);  // odd branch: +ε
            CHECK(w.q0 == 0);
            CHECK(w.v0 == Approx(std::sqrt(2 * x.c.eps)).epsilon(1e-15));
        }
        // The start lies on the image's energy surface: v0²/2 + U'(q0) = E'.
        const double x2 = w.q0 * w.q0;
        CHECK(w.v0 * w.v0 / 2 + (w.image.c4 * x2 + w.image.c2) * x2 ==
              Approx(w.image_energy).epsilon(1e-14).margin(1e-300));
    }
    // The shared note's example: (+1,-1) at ε = -0.2 (k = 1.0702790404) onto (-1,+1) at +0.2.
    const core::WickImage w = image_of({"", 1, -1, -0.2});
    CHECK(w.real.k == Approx(1.0702790404).epsilon(1e-10));
    CHECK(w.image.c4 == -0.5);
    CHECK(w.image.c2 == 1);
    CHECK(w.image_energy == 0.2);
    // The harmonic archetype's odd partner sin → sinh, at +ε.
    const core::WickImage s = image_of({"", 0, 1, 0.5}, WickBranch::transit);
    CHECK(s.image_energy == 0.5);
    CHECK(s.v0 == 1);
    CHECK(s.tau_star == inf);
}

TEST_CASE("wick: closed forms against mpmath's q(iτ) at the complex argument", "[core][wick]") {
    const ReferenceTable tab("wick/wick_images.csv");
    REQUIRE(tab.size() >= 100);
    WorstError worst_value, worst_tau, worst_energy;
    std::size_t near_pole = 0;
    for (std::size_t r = 0; r < tab.size(); ++r) {
        const Case c{"", int(tab.number(r, "sigma")), int(tab.number(r, "gamma")),
                     tab.number(r, "epsilon")};
        const WickBranch b =
            tab.text(r, "branch") == "bounce" ? WickBranch::bounce : WickBranch::transit;
        const core::WickImage w = image_of(c, b);
        const std::string where = tab.text(r, "regime") + " eps=" + tab.text(r, "epsilon") + " " +
                                  tab.text(r, "branch") + " tau=" + tab.text(r, "tau");
        INFO(where);
        if (tab.text(r, "tau_star") == "inf") {
            CHECK(w.tau_star == inf);
        } else {
            const double ts = tab.number(r, "tau_star");
            worst_tau.update(std::abs(w.tau_star - ts) / ts, where);
        }
        const double tau = tab.number(r, "tau");
        const double want = tab.number(r, "image");
        const double got = w.value(tau);
        // The image's conditioning, the table's |d ln Q/d ln τ|: one rounding of τ, or of
        // the scale Ω_L of the argument, costs that many ulps. Near the pole it is
        // τ/(τ* - τ); toward a harmonic limit it grows like Ω_L τ on the way there too
        // (nc ≈ cosh), to 8.9 at 0.5 τ* for ε = 1e-14 in (+1,+1).
        const double steep = tab.number(r, "conditioning");
        const double rel = std::abs(got - want) / std::abs(want);
        worst_value.update(rel / (1 + steep), where);
        CHECK(rel <= 2e-14 * (1 + steep));
        if (tab.text(r, "fraction") == "0.999") ++near_pole;
        // Parity: a bounce is even in τ, a transit odd.
        const double mirrored = w.value(-tau);
        CHECK(mirrored == (b == WickBranch::bounce ? got : -got));
        // The derivative closes the image's energy: Q'²/2 + U'(Q) = E'.
        const double v = w.derivative(tau);
        const double q2 = got * got;
        const double U = (w.image.c4 * q2 + w.image.c2) * q2;
        const double scale = v * v / 2 + std::abs(U) + std::abs(w.image_energy);
        worst_energy.update(std::abs(v * v / 2 + U - w.image_energy) / scale, where);
    }
    INFO("value (per unit of conditioning): " << worst_value.describe());
    INFO("tau*: " << worst_tau.describe());
    INFO("energy of the closed form: " << worst_energy.describe());
    // Measured: 1.05e-14 ((+1,+1) at ε = 1e-6, halfway to τ*), 2.0e-16 and 3.9e-15.
    CHECK(worst_value.value < 2e-14);
    CHECK(worst_tau.value < 1e-15);
    CHECK(worst_energy.value < 1e-13);
    CHECK(near_pole == 19);  // every case with a finite τ* has a row at 0.999 τ*
}

TEST_CASE("wick: RK4 of the image equation follows the closed form and escapes at τ*",
          "[core][wick]") {
    WorstError worst_close, worst_escape, worst_drift;
    for (const Case& c : cases)
        for (const WickBranch b : branches_of(c)) {
            const core::WickImage w = image_of(c, b);
            const std::string where =
                name_of(c) + (b == WickBranch::bounce ? " bounce" : " transit");
            INFO(where);
            const double level = 1e8;
            const double reach =
                std::isfinite(w.tau_star) ? 0.9 * w.tau_star : 0.9 * harmonic_escape(w, level);
            const auto times = core::linear_grid(-reach, reach, 201);
            const core::WickTrajectory tr = core::rk4_wick_image(w, times, level);
            REQUIRE(tr.t.size() == times.size());  // nothing before 0.9τ* escapes
            // Relative to |Q|, and to the scale of the start where a transit crosses 0.
            const double a = std::max(w.q0, w.v0 * reach);
            double err = 0;
            for (std::size_t i = 0; i < tr.t.size(); ++i) {
                const double q = w.value(tr.t[i]);
                err = std::max(err, std::abs(tr.q[i] - q) / std::max(std::abs(q), a));
            }
            worst_close.update(err, where);
            CHECK(err <= 1e-9);
            const double escape =
                std::isfinite(w.tau_star) ? w.tau_star : harmonic_escape(w, level);
            const double rel = std::abs(tr.escape_time - escape) / escape;
            worst_escape.update(rel, where);
            CHECK(rel <= 1e-4);
            worst_drift.update(tr.energy_drift, where);
        }
    INFO("closed form: " << worst_close.describe());
    INFO("escape time: " << worst_escape.describe());
    INFO("energy drift: " << worst_drift.describe());
    // Measured: 6.0e-12 (the harmonic transit at ε = 1e-6), 2.9e-8 ((+1,0) at ε = 100:
    // |Q| = 1e8 lies 1/(ζ 1e8) short of the pole) and 3.4e-12.
    CHECK(worst_close.value < 5e-11);
    CHECK(worst_escape.value < 1e-7);
    CHECK(worst_drift.value < 2e-11);
}

TEST_CASE("wick: RK4 of an image that lingers at its barrier top keeps Q - 1 to the last digits",
          "[core][wick]") {
    // (+1,-1) at ε = -1/2 + 1e-13: the bounce on (-1,+1) starts 2.2e-7 beyond the barrier
    // top Q = 1 and stays near it for half of τ*; Q itself holds that distance to 9
    // digits only (make_wick_barrier.py).
    const ReferenceTable tab("wick/wick_barrier.csv");
    const core::WickImage w = image_of({"", 1, -1, tab.number(0, "epsilon")});
    CHECK(w.tau_star == Approx(tab.number(0, "tau_star")).epsilon(1e-15));
    std::vector<double> times;
    for (std::size_t r = 0; r < tab.size(); ++r) times.push_back(tab.number(r, "tau"));
    const core::WickTrajectory tr = core::rk4_wick_image(w, times);
    REQUIRE(tr.t.size() == times.size());
    WorstError worst;
    for (std::size_t r = 0; r < tab.size(); ++r) {
        const double want = tab.number(r, "image");
        worst.update(std::abs(tr.q[r] - want) / want, tab.text(r, "fraction"));
    }
    INFO("RK4: " << worst.describe());
    // Measured: 4.7e-11 at 0.9 τ* (2.8e-9 with Q as the state, above the figure's 1e-9).
    CHECK(worst.value < 1e-10);
}

TEST_CASE("wick: RK4 samples in any order and both directions, none past the escape",
          "[core][wick]") {
    const core::WickImage w = image_of({"", 1, -1, -0.2});
    const std::vector<double> times{0.5 * w.tau_star, -0.3 * w.tau_star, 0, 2 * w.tau_star,
                                    -0.9 * w.tau_star};
    const core::WickTrajectory tr = core::rk4_wick_image(w, times);
    REQUIRE(tr.t.size() == 4);
    CHECK(tr.index == std::vector<std::size_t>{0, 1, 2, 4});
    for (std::size_t i = 0; i < tr.t.size(); ++i)
        CHECK(tr.q[i] == Approx(w.value(tr.t[i])).epsilon(1e-10));
    CHECK(tr.q[2] == w.q0);
    // The same sample alone gives the same bits.
    const std::vector<double> one{0.5 * w.tau_star};
    CHECK(core::rk4_wick_image(w, one).q[0] == tr.q[0]);
    CHECK_THROWS_AS(core::rk4_wick_image(w, one, 0), core::DomainError);
    CHECK_THROWS_AS(core::rk4_wick_image(w, one, 1e8, 0), core::DomainError);
    const std::vector<double> bad{std::nan("")};
    CHECK_THROWS_AS(core::rk4_wick_image(w, bad), core::DomainError);
}

TEST_CASE("wick: the decay rate read off the real-time coefficients is Ω0 τ*", "[core][wick]") {
    const ReferenceTable tab("wick/wick_images.csv");
    WorstError worst;
    int strict = 0, checked = 0;
    for (const Case& c : cases) {
        if (c.sigma == 0) continue;
        const core::WickImage w = image_of(c);
        const core::DecayReading d = core::spectral_decay_rate(w.real);
        // The table's Ω0 τ* for this case.
        double want = 0;
        for (std::size_t r = 0; r < tab.size(); ++r)
            if (tab.number(r, "sigma") == c.sigma && tab.number(r, "gamma") == c.gamma &&
                tab.number(r, "epsilon") == c.eps)
                want = tab.number(r, "decay");
        REQUIRE(want > 0);
        INFO(name_of(c) << ": rate " << d.rate << " over n = " << d.n_first << ".." << d.n_last
                        << (d.strict ? "" : " (first two harmonics)"));
        const double rel = std::abs(d.rate - want) / want;
        if (d.strict) worst.update(rel, name_of(c));
        CHECK(rel <= 1e-6);
        CHECK(d.rate == Approx(w.real.Omega0 * w.tau_star).epsilon(1e-6));
        strict += d.strict;
        ++checked;
    }
    INFO(worst.describe() << "; " << strict << " of " << checked << " strictly");
    // Measured: 2.8e-10 ((+1,-1) at ε = 1e-6: the residual e^{-2nd} < 1e-8 of the first
    // harmonic used, spread over Δn = 82) where the criterion leaves two harmonics or more,
    // every case but
    // (+1,+1) at ε = 1e-6 (d = 8.6: only n = 3 has e^{-2nd} < 1e-8 above 1e-14 of c_1), whose
    // first two harmonics give the rate within 1.8e-9 (e^{-2d}/2).
    CHECK(worst.value < 1e-9);
    CHECK(strict == 14);
    // A single line has no rate.
    CHECK(std::isnan(core::spectral_decay_rate(image_of({"", 0, 1, 1}).real).rate));
}

TEST_CASE(
    "wick: τ* stays finite at the separatrix and grows without bound toward the harmonic "
    "limit",
    "[core][wick]") {
    const double pi = std::numbers::pi;
    for (double eps : {1e-4, 1e-8, 1e-12}) {
        INFO(eps);
        // κ → π/2 from both sides of the (+1,-1) separatrix and below the (-1,+1) one.
        for (const Case& c :
             {Case{"", 1, -1, eps}, Case{"", 1, -1, -eps}, Case{"", -1, 1, 0.5 - eps}}) {
            const core::WickImage w = image_of(c);
            CHECK(w.tau_star * w.real.Omega_L == Approx(pi / 2).epsilon(2 * std::sqrt(eps) + 1e-6));
        }
    }
    // (+1,+1) toward the equilibrium: k → 0, κ ≈ ln(4/k) → ∞.
    double last = 0;
    for (double eps : {1e-2, 1e-4, 1e-8, 1e-12}) {
        const core::WickImage w = image_of({"", 1, 1, eps});
        CHECK(w.real.kappa == Approx(std::log(4 / w.real.k)).epsilon(0.01));
        CHECK(w.tau_star > last);
        last = w.tau_star;
    }
}

TEST_CASE("wick: motions without a period have no image", "[core][wick]") {
    using core::DomainError;
    const auto dw = core::backbone_quartic({1, -1});
    CHECK_THROWS_AS(core::wick_image(dw, 0), DomainError);     // separatrix
    CHECK_THROWS_AS(core::wick_image(dw, -0.5), DomainError);  // well bottom
    CHECK_THROWS_AS(core::wick_image(core::backbone_quartic({-1, 1}), 0.7), DomainError);
    CHECK_THROWS_AS(core::wick_image(core::backbone_quartic({-1, -1}), 1), DomainError);
    CHECK_THROWS_AS(core::wick_image(core::backbone_quartic({0, 1}), 0), DomainError);
    // A class 1 motion is even, a class 2 one odd.
    CHECK_THROWS_AS(core::wick_image(dw, 0.5, WickBranch::transit), DomainError);
    CHECK_THROWS_AS(core::wick_image(core::backbone_quartic({-1, 1}), 0.2, WickBranch::bounce),
                    DomainError);
    try {
        core::wick_image(dw, 0);
        FAIL("no error");
    } catch (const DomainError& e) {
        CHECK(std::string(e.what()).find("separatrix") != std::string::npos);
    }
}
