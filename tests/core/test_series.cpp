// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "core/detail/clenshaw.hpp"
#include "core/error.hpp"
#include "core/series.hpp"
#include "reference_table.hpp"

using namespace quartic::core;
using quartic::test::bb;
using quartic::test::ReferenceTable;
using quartic::test::Trajectory;
using quartic::test::WorstError;

TEST_CASE("the series equals the Jacobi solution to 1e-13 of the amplitude", "[series]") {
    // motion_canonical.csv: sqrt(A1) cn / dn / sn (mpmath, 60 digits) at 18 times per
    // energy from 0 to 20.3 periods, θ near 0 and π included, for every bound archetype
    // with 1 - k and k - 1 down to 1e-15 at (+1,-1) and 1.05e-8 at (-1,+1).
    const ReferenceTable t("core/motion_canonical.csv");
    const auto e = compare_trajectories(t, [](const ReferenceTable& t, std::size_t i) {
        const SpectralParams p =
            spectral_params({t.number(i, "c4"), t.number(i, "c2")}, t.number(i, "E"));
        const SpectralSeries s(p);
        return Trajectory{[s](double t) { return s.value(t); },
                          [s](double t) { return s.derivative(t); }, p.T};
    });
    check_trajectory_errors(e, 1e-13);
}

TEST_CASE("values and derivatives at many times: the Jacobi table, and value() bit for bit",
          "[series]") {
    // Per motion of motion_canonical.csv all its times at once (lanes of four and a
    // remainder), against mpmath and against the one-point evaluation.
    const ReferenceTable t("core/motion_canonical.csv");
    WorstError x_err, v_err;
    int differing = 0;
    for (std::size_t i = 0; i < t.size();) {
        std::size_t j = i;
        while (j < t.size() && t.text(j, "label") == t.text(i, "label")) ++j;
        const SpectralParams p =
            spectral_params({t.number(i, "c4"), t.number(i, "c2")}, t.number(i, "E"));
        const SpectralSeries s(p);
        std::vector<double> times;
        for (std::size_t r = i; r < j; ++r) times.push_back(t.number(r, "t"));
        std::vector<double> x(times.size()), v(times.size());
        s.values(times, x);
        s.derivatives(times, v);
        for (std::size_t r = i; r < j; ++r) {
            const std::size_t n = r - i;
            const std::string at = quartic::test::label_and_time(t, r);
            x_err.update(std::abs(x[n] - t.number(r, "x")) / t.number(r, "amplitude"), at);
            v_err.update(std::abs(v[n] - t.number(r, "v")) / t.number(r, "vmax"), at);
            differing += x[n] != s.value(times[n]) || v[n] != s.derivative(times[n]);
        }
        i = j;
    }
    INFO("x: " << x_err.describe());
    INFO("v: " << v_err.describe());
    CHECK(x_err.value <= 1e-13);
    CHECK(v_err.value <= 1e-13);
    CHECK(differing == 0);
    const SpectralSeries s(spectral_params(bb(1, 1), 1.0));
    std::vector<double> two(2), three(3);
    CHECK_THROWS_AS(s.values(two, three), std::invalid_argument);
}

TEST_CASE("the number of harmonics follows tol through the tail bound", "[series]") {
    for (const auto& [u, E] : {std::pair{bb(1, -1), 4e-11}, std::pair{bb(1, -1), -4e-11},
                               std::pair{bb(-1, 1), 0.3}, std::pair{bb(1, 1), 5.0}}) {
        const SpectralParams p = spectral_params(u, E);
        for (double tol : {1e-4, 1e-10, 1e-16}) {
            const SpectralSeries s(p, tol);
            const auto& terms = s.terms();
            REQUIRE(!terms.empty());
            const int next = terms.back().n + 2;
            INFO("E = " << E << ", tol = " << tol << ", " << terms.size() << " terms");
            const double amplitude = p.kind.regime == Regime::even_dc
                                         ? (std::sqrt(p.A1) - std::sqrt(p.A2)) / 2
                                         : std::sqrt(p.A1);
            CHECK(tail_bound(p, next) < tol * amplitude);
            CHECK(tail_bound(p, terms.back().n) >= tol * amplitude);
        }
    }
    // Near the separatrix harmonics beyond n = 40 matter (n <= 40 would leave 1e-8).
    CHECK(SpectralSeries(spectral_params(bb(1, -1), 1e-3)).terms().back().n > 40);
    CHECK(SpectralSeries(spectral_params(bb(1, 1), 1.0)).terms().size() < 20);
}

TEST_CASE("Clenshaw near phi = 0 and pi: the plain recurrence against Reinsch's", "[series]") {
    // The coefficients of a near-separatrix series (1 - k = 1e-15: slow decay, ~600
    // terms), summed at φ within 1e-9 of 0 and π; the reference is a long double
    // term-by-term sum. Measured: the plain recurrence errs ~1e-13 of Σ|a_j| here, the
    // modified one stays at round-off; the series uses Reinsch's.
    const SpectralSeries s(spectral_params(bb(1, -1), 4e-15));
    std::vector<double> a;
    double norm = 0;
    for (const Harmonic& h : s.terms()) {
        a.push_back(h.coefficient);
        norm += std::abs(h.coefficient);
    }
    WorstError plain, reinsch;
    for (double theta : {1e-9, 3e-7, 1e-4, 0.3, 1.2, std::numbers::pi / 2 - 1e-8, 3.0,
                         std::numbers::pi - 1e-6, std::numbers::pi - 2e-9}) {
        const detail::HalfAngle h{std::sin(theta), std::cos(theta)};
        long double c = 0, sn = 0;
        const long double phi = 2.0L * theta;
        for (std::size_t j = 0; j < a.size(); ++j) {
            c += a[j] * std::cos(j * phi);
            sn += a[j] * std::sin(j * phi);
        }
        const auto p = detail::clenshaw_plain(a, h);
        const auto r = detail::clenshaw_reinsch(a, h);
        const std::string at = "theta=" + std::to_string(theta);
        plain.update(std::max(std::abs(p.C - c), std::abs(p.S - sn)) / norm, at);
        reinsch.update(std::max(std::abs(r.C - c), std::abs(r.S - sn)) / norm, at);
    }
    INFO(a.size() << " terms; plain: " << plain.describe() << "; Reinsch: " << reinsch.describe());
    CHECK(reinsch.value <= 2e-15);
    CHECK(reinsch.value <= plain.value);
}

TEST_CASE("the series agrees with Boost's Jacobi functions for moderate k", "[series]") {
    // cn and sn from Boost directly; dn as sqrt(k'² + k² cn²) (Boost 1.74's dn errs near
    // (2n+1)K). Class 1 k < 1 (cn), k > 1 (dn with modulus 1/k), class 2 (sn).
    WorstError err;
    for (const auto& [u, E] :
         {std::pair{bb(1, 1), 0.7}, std::pair{bb(1, -1), 0.2}, std::pair{bb(1, -1), -0.2},
          std::pair{bb(-1, 1), 0.35}, std::pair{Quartic{0.3, -2.1}, -2.0}}) {
        const SpectralParams p = spectral_params(u, E);
        const SpectralSeries s(p);
        const double a = std::sqrt(p.A1);
        for (double f : {0.0, 0.07, 0.2, 0.25, 0.5, 0.66, 0.75, 0.93, 1.4, -0.8}) {
            const double t = f * p.T;
            double want;
            if (p.kind.regime == Regime::even_dc) {
                const double m = 1 / p.k;
                const double cn = boost::math::jacobi_cn(m, p.k * p.Omega_L * t);
                want = a * std::sqrt(p.A2 / p.A1 + m * m * cn * cn);  // dn(u, 1/k)
            } else if (p.kind.spectral_class == 1) {
                want = a * boost::math::jacobi_cn(p.k, p.Omega_L * t);
            } else {
                want = a * boost::math::jacobi_sn(p.k, p.Omega_L * t);
            }
            err.update(std::abs(s.value(t) - want) / a, "E=" + std::to_string(E));
        }
    }
    INFO(err.describe());
    CHECK(err.value <= 2e-15);
}

TEST_CASE("series: periodicity, equilibria and refusals", "[series]") {
    const SpectralParams p = spectral_params({0.7, 1.3}, 5.0);
    const SpectralSeries s(p);
    for (double t : {0.1, 1.3, -2.2})
        CHECK(s.value(t + 3 * p.T) == Approx(s.value(t)).margin(1e-14));
    CHECK(s.Omega0() == p.Omega0);
    const SpectralSeries rest(spectral_params(bb(1, -1), -0.5));
    CHECK(rest.value(12.3) == 1);
    CHECK(rest.derivative(12.3) == 0);
    CHECK(rest.terms().empty());
    CHECK_THROWS_AS(SpectralSeries(spectral_params(bb(1, -1), 0.0)), DomainError);
    CHECK_THROWS_AS(SpectralSeries(spectral_params(bb(-1, 1), 2.0)), DomainError);
    CHECK_THROWS_AS(SpectralSeries(p, -1.0), DomainError);
}
