// SPDX-License-Identifier: BSD-3-Clause
// RK4 references (core/rk4.hpp) against closed forms and the mpmath Jacobi-function
// table tests/data/rk4/quartic_jacobi.csv (make_quartic_table.py).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/motion.hpp"
#include "core/rk4.hpp"
#include "reference_table.hpp"

using quartic::core::default_rk4_step;
using quartic::core::DomainError;
using quartic::core::Quartic;
using quartic::core::rk4_quartic;

namespace {

// U = c2 x² with c2 = 2: x(t) = x0 cos 2t + (v0/2) sin 2t.
const Quartic harmonic{0, 2};
constexpr double hx0 = 0.8, hv0 = -0.6;
double harmonic_x(double t) { return hx0 * std::cos(2 * t) + hv0 / 2 * std::sin(2 * t); }

double max_error_harmonic(const std::vector<double>& times, double dt) {
    const auto tr = rk4_quartic(harmonic, hx0, hv0, times, dt);
    double err = 0;
    for (std::size_t i = 0; i < times.size(); ++i)
        err = std::max(err, std::abs(tr.x[i] - harmonic_x(times[i])));
    return err;
}

// One case of the mpmath table: the quartic, its canonical start and the exact x(t).
struct TableCase {
    std::string name;
    Quartic u;
    double k = 0;
    double x0 = 0, v0 = 0, amplitude = 0;
    std::vector<double> t, x;
};

std::vector<TableCase> table_cases() {
    const quartic::test::ReferenceTable tab("rk4/quartic_jacobi.csv");
    std::vector<TableCase> out;
    for (const std::string& name : tab.distinct("case")) {
        TableCase c;
        c.name = name;
        const auto rows = tab.rows_where("case", name);
        c.u = {tab.number(rows[0], "c4"), tab.number(rows[0], "c2")};
        c.k = tab.number(rows[0], "k");
        for (std::size_t r : rows) {
            c.t.push_back(tab.number(r, "t"));
            c.x.push_back(tab.number(r, "x"));
            c.amplitude = std::max(c.amplitude, std::abs(c.x.back()));
            if (c.t.back() == 0) {
                c.x0 = c.x.back();
                c.v0 = tab.number(r, "v");
            }
        }
        out.push_back(std::move(c));
    }
    return out;
}

double max_error_table(const TableCase& c, double dt) {
    const auto tr = rk4_quartic(c.u, c.x0, c.v0, c.t, dt);
    double err = 0;
    for (std::size_t i = 0; i < c.t.size(); ++i) err = std::max(err, std::abs(tr.x[i] - c.x[i]));
    return err;
}

const TableCase& find_case(const std::vector<TableCase>& cases, const std::string& name) {
    for (const auto& c : cases)
        if (c.name == name) return c;
    throw std::runtime_error("no table case " + name);
}

}  // namespace

// The observed order log2(e(h)/e(h/2)): 4 for RK4, i.e. the error falls ~16-fold.
double observed_order(double e_h, double e_half) { return std::log2(e_h / e_half); }

TEST_CASE("RK4 error falls 16-fold when the step halves", "[rk4]") {
    SECTION("harmonic closed form") {
        const std::vector<double> times{7.3, -13.1, 20.0};
        const double e1 = max_error_harmonic(times, 0.02);
        const double e2 = max_error_harmonic(times, 0.01);
        const double e3 = max_error_harmonic(times, 0.005);
        INFO("errors " << e1 << " " << e2 << " " << e3);
        CHECK(observed_order(e1, e2) == Approx(4).margin(0.05));
        CHECK(observed_order(e2, e3) == Approx(4).margin(0.05));
    }
    SECTION("Jacobi cn and sn motions from the mpmath table, over ten periods") {
        // The steps are small enough for the h^5 term to be minor and large enough for
        // round-off to be negligible (errors 5e-12 to 5e-11 at h = 0.001).
        const auto cases = table_cases();
        for (const std::string name : {"p1p1", "p1m1_crossing", "physical_class2"}) {
            const TableCase& c = find_case(cases, name);
            const double e1 = max_error_table(c, 0.002);
            const double e2 = max_error_table(c, 0.001);
            INFO(name << ": errors " << e1 << " " << e2);
            CHECK(observed_order(e1, e2) == Approx(4).margin(0.15));
        }
    }
}

TEST_CASE("The default step keeps RK4 within 1e-9 of the amplitude over ten periods", "[rk4]") {
    double worst = 0;
    for (const TableCase& c : table_cases()) {
        REQUIRE(std::abs(1 - c.k) >= 1e-3 * (1 - 1e-12));
        const double dt = default_rk4_step(c.u, c.x0, c.v0);
        const auto tr = rk4_quartic(c.u, c.x0, c.v0, c.t, dt);
        double err = 0;
        for (std::size_t i = 0; i < c.t.size(); ++i)
            err = std::max(err, std::abs(tr.x[i] - c.x[i]));
        INFO(c.name << ": k = " << c.k << ", dt = " << dt << ", error/amplitude = "
                    << err / c.amplitude << ", energy drift = " << tr.energy_drift);
        CHECK(err <= 1e-9 * c.amplitude);
        CHECK(tr.energy_drift <= 1e-9 * c.amplitude * c.amplitude);
        worst = std::max(worst, err / c.amplitude);
    }
    WARN("worst RK4 error at the default step, ten periods: " << worst << " of the amplitude");
}

TEST_CASE("The default step keeps the harmonic motion within 1e-9 over ten periods", "[rk4]") {
    const double period = std::numbers::pi;  // 2π/2
    std::vector<double> times;
    for (int j = 1; j <= 40; ++j) times.push_back(j * period / 4);
    const double amplitude = std::hypot(hx0, hv0 / 2);
    const double err = max_error_harmonic(times, default_rk4_step(harmonic, hx0, hv0));
    INFO("error/amplitude = " << err / amplitude);
    CHECK(err < 1e-9 * amplitude);
}

TEST_CASE("RK4 lands exactly on every sample time, in any order", "[rk4]") {
    const double dt = 1e-3;
    // None of these is a multiple of dt; a sample one partial step short would be off by
    // about |v| times the remainder, ~1e-4.
    const std::vector<double> times{3.14159, 0.123456, -2.71828, 10.0000001, 0.0004, -0.0007};
    const auto tr = rk4_quartic(harmonic, hx0, hv0, times, dt);
    REQUIRE(tr.t == times);
    for (std::size_t i = 0; i < times.size(); ++i) {
        INFO("t = " << times[i]);
        CHECK(std::abs(tr.x[i] - harmonic_x(times[i])) < 1e-11);
        const double v = -2 * hx0 * std::sin(2 * times[i]) + hv0 * std::cos(2 * times[i]);
        CHECK(std::abs(tr.v[i] - v) < 1e-11);
    }

    SECTION("t = 0 returns the initial state") {
        const std::vector<double> zero{0.0};
        const auto z = rk4_quartic(harmonic, hx0, hv0, zero, dt);
        CHECK(z.x[0] == hx0);
        CHECK(z.v[0] == hv0);
    }
    SECTION("a sample does not depend on the other requested times") {
        for (std::size_t i = 0; i < times.size(); ++i) {
            const std::vector<double> alone{times[i]};
            const auto one = rk4_quartic(harmonic, hx0, hv0, alone, dt);
            CHECK(one.x[0] == tr.x[i]);
            CHECK(one.v[0] == tr.v[i]);
        }
    }
    SECTION("backward integration of an odd motion (class 2, sn) mirrors the forward one") {
        const Quartic u{-0.5, 1.0};
        const std::vector<double> pm{4.2, -4.2};
        const auto s = rk4_quartic(u, 0.0, 0.7, pm, dt);
        CHECK(s.x[1] == Approx(-s.x[0]).margin(1e-13));
        CHECK(s.v[1] == Approx(s.v[0]).margin(1e-13));
    }
}

TEST_CASE("Near a separatrix compensated RK4 has no double round-off floor", "[rk4]") {
    // 1e-8 of the barrier height from each separatrix, ten periods at dt = 5e-5, against
    // the spectral motion through the same double start state. A plain double update
    // is off by ~5e-5 (+1,-1) and ~2e-5 (-1,+1) of the amplitude there (measured at
    // 2e-8); the compensated one by 9e-10 and 1.7e-9.
    struct Near {
        Quartic u;
        double x0, v0;
    };
    for (const Near c : {Near{{0.5, -1.0}, std::sqrt(1 + std::sqrt(1 - 1e-8)), 0.0},
                         Near{{-0.5, 1.0}, 0.0, std::sqrt(1 - 1e-8)}}) {
        const auto m = quartic::core::Motion::from_state(c.u, c.x0, c.v0);
        const double period = m.params().T, amplitude = std::sqrt(m.params().A1);
        std::vector<double> times;
        for (int j = 1; j <= 200; ++j) times.push_back(j * 10 * period / 200);
        const auto tr = rk4_quartic(c.u, c.x0, c.v0, times, 5e-5);
        double err = 0;
        for (std::size_t i = 0; i < times.size(); ++i)
            err = std::max(err, std::abs(tr.x[i] - m.position(times[i])));
        INFO("c2 = " << c.u.c2 << ": T = " << period << ", error/amplitude = " << err / amplitude);
        CHECK(tr.compensated);
        CHECK(err <= 2e-8 * amplitude);
    }
}

TEST_CASE("The reported energy drift is the largest over the samples", "[rk4]") {
    const Quartic u{0.5, -1.0};
    for (const double x0 : {1.3, 1.4128}) {  // plain double, then compensated (near E = 0)
        std::vector<double> times;
        for (int j = -20; j <= 40; ++j) times.push_back(0.37 * j);
        const auto tr = rk4_quartic(u, x0, 0.0, times, 0.01);
        const auto E = [&](double x, double v) {
            return v * v / 2 + (u.c4 * x * x + u.c2) * x * x;
        };
        double drift = 0;
        for (std::size_t i = 0; i < times.size(); ++i)
            drift = std::max(drift, std::abs(E(tr.x[i], tr.v[i]) - E(x0, 0.0)));
        INFO("x0 = " << x0 << ", compensated = " << tr.compensated);
        CHECK(tr.compensated == (x0 > 1.41));
        CHECK(tr.energy_drift > 0);
        CHECK(tr.energy_drift == Approx(drift).margin(1e-15));
        CHECK(tr.dt == 0.01);
    }
}

TEST_CASE("RK4 refuses bad steps, times and unbound motions", "[rk4]") {
    const std::vector<double> times{1.0};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const double dt : {0.0, -1e-3, nan, inf})
        CHECK_THROWS_AS(rk4_quartic(harmonic, 1, 0, times, dt), DomainError);
    const std::vector<double> bad_times{1.0, nan};
    CHECK_THROWS_AS(rk4_quartic(harmonic, 1, 0, bad_times, 1e-3), DomainError);
    // (-1,+1) above the barrier runs off to infinity in finite time (~2.3 here)
    const std::vector<double> late{1.0, 5.0};
    CHECK_THROWS_WITH(rk4_quartic(Quartic{-0.5, 1.0}, 0.0, 1.5, late, 1e-3),
                      Catch::Contains("not finite"));
    CHECK_THROWS_AS(rk4_quartic(harmonic, inf, 0, times, 1e-3), DomainError);
    CHECK_THROWS_AS(default_rk4_step(Quartic{0.5, 1.0}, 1e200, 0.0), DomainError);

    // above the barrier, then outside it
    CHECK_THROWS_AS(default_rk4_step(Quartic{-0.5, 1.0}, 0.0, 1.2), DomainError);
    CHECK_THROWS_AS(default_rk4_step(Quartic{-0.5, 1.0}, 1.5, 0.0), DomainError);
    CHECK_THROWS_AS(default_rk4_step(Quartic{-0.5, -1.0}, 0.1, 0.0), DomainError);
    CHECK_THROWS_AS(default_rk4_step(Quartic{0, -1.0}, 0.1, 0.0), DomainError);
    // No time scale at the rest x = 0 of U = c4 x^4 (or anywhere on U = 0): RK4 is exact
    // there with any step, and the default is the cap of every step.
    CHECK(default_rk4_step(Quartic{0.5, 0.0}, 0.0, 0.0) == quartic::core::rk4_rest_step);
    CHECK(default_rk4_step(Quartic{0, 0}, 3.0, 0.0) == quartic::core::rk4_rest_step);
    CHECK_THROWS_AS(default_rk4_step(harmonic, nan, 0.0), DomainError);
    CHECK_NOTHROW(default_rk4_step(Quartic{0.5, -1.0}, 0.0, 0.0));  // the barrier top
    // on the separatrices themselves the step stays positive and finite
    for (const double dt : {default_rk4_step(Quartic{0.5, -1.0}, 0.0, 0.0),
                            default_rk4_step(Quartic{-0.5, 1.0}, 0.0, 1.0),
                            // (-1,+1) resting on a barrier top, E = 1/2 exactly
                            default_rk4_step(Quartic{-0.5, 1.0}, -1.0, 0.0),
                            // v0 = 1 + 1 ulp: E rounds above the barrier height
                            default_rk4_step(Quartic{-0.5, 1.0}, 0.0, std::nextafter(1.0, 2.0))}) {
        CHECK(dt > 0);
        CHECK(std::isfinite(dt));
    }
}

TEST_CASE("rk4_quartic_within ends a reference where it leaves the motion's region", "[rk4]") {
    // The (-1,+1) separatrix x = tanh(sqrt2 t) of U = -x^4 + 2x² (E = 1, the barrier top
    // x = 1): RK4 from (0, sqrt2) drifts over the unstable barrier, on both sides of t = 0.
    const Quartic u{-1, 2};
    const double v0 = std::sqrt(2.0);
    std::vector<double> times;
    for (int i = -150; i <= 150; ++i) times.push_back(i / 10.0);
    const double dt = 5e-4;  // (1e-3 happens to fall back inside, to the other barrier)
    const auto tr = quartic::core::rk4_quartic_within(u, 0, v0, times, dt, 1.0);
    REQUIRE(std::isfinite(tr.left_forward));
    REQUIRE(std::isfinite(tr.left_backward));
    CHECK(tr.left_forward > 5);
    CHECK(tr.left_forward < 15);
    CHECK(tr.left_backward == -tr.left_forward);  // x -> -x, t -> -t: the same run mirrored
    // Inside, the very steps of rk4_quartic; from where it left, NaN.
    std::vector<double> before;
    for (const double t : times)
        if (std::abs(t) < tr.left_forward) before.push_back(t);
    const auto plain = rk4_quartic(u, 0, v0, before, dt);
    std::size_t j = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        INFO("t = " << times[i]);
        if (std::abs(times[i]) < tr.left_forward) {
            CHECK(tr.x[i] == plain.x[j]);
            CHECK(tr.v[i] == plain.v[j]);
            CHECK(std::abs(tr.x[i]) <= 1 + quartic::core::rk4_region_margin);
            ++j;
        } else {
            CHECK(std::isnan(tr.x[i]));
            CHECK(std::isnan(tr.v[i]));
        }
    }
    CHECK(tr.energy_drift == plain.energy_drift);
    // The time left is a grid point: the state there, stepped from the last grid point
    // inside, is the first beyond the margin.
    CHECK(std::remainder(tr.left_forward, dt) == Approx(0).margin(1e-9));

    // A bounded reference never leaves: the same run as rk4_quartic, no departure.
    const auto bounded = quartic::core::rk4_quartic_within(
        Quartic{0.5, 1}, 0.3, 0.2, times, 1e-3,
        quartic::core::Motion::from_state(Quartic{0.5, 1}, 0.3, 0.2).extent());
    CHECK(std::isnan(bounded.left_forward));
    CHECK(std::isnan(bounded.left_backward));
    CHECK(bounded.x == rk4_quartic(Quartic{0.5, 1}, 0.3, 0.2, times, 1e-3).x);
}
