// SPDX-License-Identifier: BSD-3-Clause
// kind: motifs (figures/motifs.yaml): the kernels against their closed forms and against
// quadrature of the separatrix motions, the pendulum's lines against the trapezoidal
// quadrature of θ' from Boost's Jacobi functions, the parity of every row, the metrics and
// the JSON.
#include <catch2/catch.hpp>

#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/ooura_fourier_integrals.hpp>
#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "figures/figure_checks.hpp"
#include "report/json.hpp"
#include "report/kinds/motifs/spec.hpp"

using namespace quartic;
using namespace quartic::report;

namespace {

constexpr double pi = boost::math::constants::pi<double>();

MotifsResult paper_result() {
    const auto e = report::test::paper_experiment("motifs");
    return compute(e, std::get<MotifsSpec>(e.spec));
}

// ∫ f(t) e^{-iωt} dt over the line of an even f, 2 ∫0^∞ f(t) cos(ωt) dt (Ooura's rule).
template <class F>
double even_transform(F f, double omega) {
    static boost::math::quadrature::ooura_fourier_cos<double> rule;
    if (omega == 0) return 0;  // not oscillatory: the callers skip it
    return 2 * rule.integrate(f, omega).first;
}

// The line n of θ' by the midpoint rule over one clock T (exact for a trigonometric
// polynomial of degree below the point count; the rest decays as e^{-N decay}). Midpoints,
// since Boost 1.74's jacobi_dn is wrong at exactly u = K (0.86399 for k = ½, not k' =
// 0.86603, with either promotion policy) and the ends hit it. θ' from
// Boost's cn and dn (DLMF 22.19(i)): libration 2kω0 cn(ω0 t, k), rotation (2ω0/k)
// dn(ω0 t/k, k), with T = 4K(k)/ω0 and 4K(k)k/ω0 from Boost's K.
double quadrature_line(double omega0, double e, int n) {
    const bool libration = e < 1;
    const double k = libration ? std::sqrt(e) : 1 / std::sqrt(e);
    const double K = boost::math::ellint_1(k);
    const double T = libration ? 4 * K / omega0 : 4 * K * k / omega0;
    const int N = 4096;
    double sum = 0;
    for (int j = 0; j < N; ++j) {
        const double t = T * (j + 0.5) / N;
        const double rate = libration ? 2 * k * omega0 * boost::math::jacobi_cn(k, omega0 * t)
                                      : 2 * omega0 / k * boost::math::jacobi_dn(k, omega0 * t / k);
        sum += rate * std::cos(2 * pi * n * t / T);
    }
    return 2 * sum / N;
}

}  // namespace

TEST_CASE("motifs: the pendulum's kernel is the Fourier transform of 2ω0 sech(ω0 t)",
          "[report][motifs]") {
    // design §2: F(ω) = ∫ 2ω0 sech(ω0 t) e^{-iωt} dt = 2π sech(πω/(2ω0)); the figure draws
    // F/2π at u = ω/ω0. Both checked, for the paper's ω0 = 1 and for ω0 = 2.5.
    report::test::TempDir dir;
    for (const double omega0 : {1.0, 2.5}) {
        INFO("omega0 = " << omega0);
        const auto e = report::test::experiment_from_text(
            dir, "w", "kind: motifs\nomega0: " + std::to_string(omega0) + "\n");
        const MotifsKernels k = compute(e, std::get<MotifsSpec>(e.spec)).kernels;
        REQUIRE(k.u.size() == k.pendulum.size());
        double worst_closed = 0, worst_quadrature = 0;
        for (std::size_t i = 1; i < k.u.size(); i += 8) {
            const double u = k.u[i];
            const double F = even_transform(
                [omega0](double t) { return 2 * omega0 / std::cosh(omega0 * t); }, u * omega0);
            worst_quadrature = std::max(worst_quadrature, std::abs(k.pendulum[i] - F / (2 * pi)));
            worst_closed =
                std::max(worst_closed, std::abs(k.pendulum[i] - 1 / std::cosh(pi * u / 2)));
        }
        CHECK(k.pendulum.front() == Approx(1).epsilon(1e-15));
        CHECK(worst_closed < 1e-15);
        CHECK(worst_quadrature < 1e-12);
    }
}

TEST_CASE(
    "motifs: the quartic's kernels are 1/cosh and 1/sinh, the transforms of its "
    "separatrices",
    "[report][motifs]") {
    const MotifsKernels k = paper_result().kernels;
    REQUIRE(k.u.size() == k.quartic_cosh.size());
    REQUIRE(k.u.size() == k.quartic_sinh.size());
    CHECK(std::isinf(k.quartic_sinh.front()));
    double worst_cosh = 0, worst_sinh = 0, worst_quadrature = 0;
    for (std::size_t i = 1; i < k.u.size(); ++i) {
        const double u = k.u[i];
        worst_cosh = std::max(worst_cosh, std::abs(k.quartic_cosh[i] - 1 / std::cosh(pi * u / 2)));
        worst_sinh = std::max(worst_sinh, std::abs(k.quartic_sinh[i] - 1 / std::sinh(pi * u / 2)) *
                                              std::tanh(pi * u / 2));
        if (i % 8 != 0) continue;
        // (+1, −1) at ε = 0: q = √2 sech(√2 τ) = ∫0^∞ C(Ω) cos(Ωτ) dΩ (eq:proof_sep_transform),
        // so ζC(Ω) = (1/π) ∫ q e^{-iΩτ} dτ with ζ = 1, Ω = √2 u.
        const double r2 = std::sqrt(2.0);
        const double C = even_transform([r2](double t) { return r2 / std::cosh(r2 * t); }, r2 * u);
        worst_quadrature = std::max(worst_quadrature, std::abs(k.quartic_cosh[i] - C / pi));
    }
    CHECK(worst_cosh < 1e-15);
    CHECK(worst_sinh < 1e-15);  // relative to 1/sinh
    CHECK(worst_quadrature < 1e-12);
}

TEST_CASE("motifs: the pendulum's lines are the quadrature of θ' from Boost's Jacobi functions",
          "[report][motifs]") {
    const auto e = report::test::paper_experiment("motifs");
    const auto& spec = std::get<MotifsSpec>(e.spec);
    const MotifsResult r = compute(e, spec);
    for (const MotifCase& c : r.rows[0]) {
        INFO(c.name);
        REQUIRE(c.lines.size() >= 3);
        const double scale = c.amplitude * spec.omega0;  // max |θ'|
        for (std::size_t i = 0; i < 6 && i < c.lines.size(); ++i) {
            INFO("n = " << c.lines[i].n);
            CHECK(std::abs(c.lines[i].coefficient -
                           quadrature_line(spec.omega0, c.energy, c.lines[i].n)) < 1e-12 * scale);
        }
        // The other parity is absent: the quadrature of the first of them is 0.
        const int absent = c.dc_even ? 1 : 2;
        CHECK(std::abs(quadrature_line(spec.omega0, c.energy, absent)) < 1e-12 * scale);
        // The DC: 2Ω0 in rotation (the mean rate), 0 in libration.
        CHECK(std::abs(c.dc - (c.dc_even ? 2 * c.Omega0 : 0)) < 1e-15 * scale);
    }
}

TEST_CASE("motifs: the parity of every row", "[report][motifs]") {
    const MotifsResult r = paper_result();
    const char* regimes[2][3] = {{"libration", "rotation", "rotation"}, {"even_dc", "odd", "odd"}};
    const bool dc_even[2][3] = {{false, true, true}, {true, false, false}};
    for (std::size_t row = 0; row < 2; ++row)
        for (std::size_t i = 0; i < 3; ++i) {
            const MotifCase& c = r.rows[row][i];
            INFO(c.name);
            CHECK(c.regime == regimes[row][i]);
            CHECK(c.dc_even == dc_even[row][i]);
            CHECK((c.dc != 0) == dc_even[row][i]);
            REQUIRE_FALSE(c.lines.empty());
            for (const core::Harmonic& h : c.lines) {
                CHECK(h.n % 2 == (dc_even[row][i] ? 0 : 1));
                CHECK(h.kind == core::Kind::cos);  // cosines in θ' and in q
            }
            // The clock: the lines are multiples of Ω0 = 2π/T.
            CHECK(c.Omega0 == Approx(2 * pi / c.T).epsilon(1e-15));
        }
}

TEST_CASE("motifs: near the separatrix the lines read the kernel", "[report][motifs]") {
    // At e − 1 = ε = 1e-4, κ = K' is π/2 to k'²/4: mpmath gives the largest distance of the
    // lines from sech(πu/2) for u <= 4 as 1.42e-5 (pendulum) and 6.8e-6 (double well).
    const MotifsResult r = paper_result();
    for (const auto& row : r.rows) {
        const MotifCase& c = row[1];
        INFO(c.name);
        for (std::size_t j = 0; j < c.line_u.size(); ++j) {
            const double u = c.line_u[j];
            if (u > 4) break;
            CHECK(std::abs(c.reading_w[j] - 1 / std::cosh(pi * u / 2)) < 3e-5);
        }
    }
}

TEST_CASE("motifs: the series against RK4, six metrics within tolerance", "[report][motifs]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("motifs"));
    REQUIRE(b.metrics.size() == 6);
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value);
        CHECK(m.passed());
        CHECK(m.value > 0);
        CHECK(m.energy_drift >= 0);
    }
    REQUIRE(b.figure.panels.size() == 6);
    CHECK(b.figure.panels[1].y.scale == plot::Scale::log);
    CHECK(b.figure.panels[5].y.scale == plot::Scale::log);
    const std::string json = dump(b.data);
    for (const char* key : {"\"T\"", "\"Omega0\"", "\"k\"", "\"parity\"", "\"harmonics\"",
                            "\"kernels\"", "\"quartic_sinh\"", "\"max_error\"", "\"energy_drift\""})
        CHECK(json.find(key) != std::string::npos);
}

TEST_CASE("motifs: a step too long fails the comparisons", "[report][motifs]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(
        report::test::experiment_from_text(dir, "coarse", "kind: motifs\ndt: 0.1\n"));
    REQUIRE(b.metrics.size() == 6);
    CHECK(std::none_of(b.metrics.begin(), b.metrics.end(),
                       [](const Metric& m) { return m.passed(); }));
}
