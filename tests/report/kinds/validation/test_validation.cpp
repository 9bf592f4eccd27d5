// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "figures/figure_checks.hpp"
#include "plot/markup.hpp"
#include "plot/style.hpp"

using namespace quartic;
using namespace quartic::report;
using quartic::report::test::artists_of;
using quartic::report::test::build;
using quartic::report::test::for_each_case;
using quartic::report::test::line_labelled;
using quartic::report::test::minus;

namespace {

// An independent solution of (dx/dt)² = 2E - 2(c4 x⁴ + c2 x²) from the canonical start,
// straight from the Jacobi functions (Boost.Math; the code under test sums Fourier series
// instead): with A1,2 = (-c2 ± sqrt(c2² + 4 c4 E))/(2 c4) (eq:roots_physical),
//   c4 > 0, A2 < 0:  x = sqrt(A1) cn(sqrt(2c4 (A1 - A2)) t, k),  k² = A1/(A1 - A2);
//   c4 > 0, A2 > 0:  x = sqrt(A1) dn(sqrt(2c4 A1) t, k),         k² = (A1 - A2)/A1;
//   c4 < 0:          x = sqrt(A1) sn(sqrt(2|c4| A2) t, k),       k² = A1/A2  (A1 < A2);
//   c4 = 0:          x = sqrt(E/c2) cos(sqrt(2 c2) t).
// Each x(u) repeats after u = 4K(k) (cn, sn) or 2K(k) (dn); the paper's period T is the
// cn/sn period and two dn periods (eq:proof_freq_sols).
struct Jacobi {
    enum Kind { cn, dn, sn, harmonic } kind;
    double amplitude, rate, k, T, dc;

    Jacobi(double c4, double c2, double E) {
        if (c4 == 0) {
            kind = harmonic;
            amplitude = std::sqrt(E / c2);
            rate = std::sqrt(2 * c2);
            k = 0;
            T = 2 * std::numbers::pi / rate;
            dc = 0;
            return;
        }
        const double s = std::sqrt(c2 * c2 + 4 * c4 * E);
        const double A1 = (-c2 + s) / (2 * c4), A2 = (-c2 - s) / (2 * c4);  // c4 < 0: A1 < A2
        amplitude = std::sqrt(A1);
        if (c4 > 0 && A2 < 0) {
            kind = cn;
            rate = std::sqrt(2 * c4 * (A1 - A2));
            k = std::sqrt(A1 / (A1 - A2));
        } else if (c4 > 0) {
            kind = dn;
            rate = std::sqrt(2 * c4 * A1);
            k = std::sqrt((A1 - A2) / A1);
        } else {
            kind = sn;
            rate = std::sqrt(-2 * c4 * A2);
            k = std::sqrt(A1 / A2);
        }
        const double K = boost::math::ellint_1(k);
        T = 4 * K / rate;
        // The mean of sqrt(A1) dn over its period 2K: ∫0^K dn du = am(K, k) = π/2 (DLMF §22.16(i)).
        dc = kind == dn ? std::numbers::pi * amplitude / (2 * K) : 0;
    }

    double operator()(double t) const {
        const double u = rate * t;
        switch (kind) {
        case cn: return amplitude * boost::math::jacobi_cn(k, u);
        case sn: return amplitude * boost::math::jacobi_sn(k, u);
        case dn: {  // dn = sqrt(k'² + k² cn²): Boost's own dn is unreliable near odd K
            const double c = boost::math::jacobi_cn(k, u);
            return amplitude * std::sqrt((1 - k * k) + k * k * c * c);
        }
        case harmonic: return amplitude * std::cos(u);
        }
        return 0;
    }
};

// max |q - x| over a case's series, its x axis in units of the period T.
double max_error(const ValidationOutcome& o, const Jacobi& x) {
    double worst = 0;
    for (std::size_t j = 0; j < o.x.size(); ++j)
        worst = std::max(worst, std::abs(o.q[j] - x(o.x[j] * x.T)));
    return worst;
}

// The mean of a line sampled at x = 0, 1/(n-1), ..., 1 (one period, both ends): the
// trapezoid rule, exact to round-off for a periodic function this smooth.
double period_mean(const std::vector<double>& y) {
    double s = 0;
    for (std::size_t i = 0; i + 1 < y.size(); ++i) s += y[i];
    return s / double(y.size() - 1);
}

bool has_dc_line(const plot::Axes& ax) {
    for (const auto* l : report::test::artists_with_role<plot::Line>(ax, "dc"))
        if (l->y.size() == 2 && l->y[0] == l->y[1]) return true;
    return false;
}

}  // namespace

TEST_CASE("validation: the paper's 12 cases pass at 1e-9 against RK4", "[report][validation]") {
    const auto e = report::test::paper_experiment("validation-oscillatory");
    const auto& spec = std::get<ValidationSpec>(e.spec);
    REQUIRE(spec.cases.size() == 12);
    CHECK(e.figure.tolerance == 1e-9);
    const ValidationResult r = compute(e, spec);
    const std::vector<Metric> metrics = figure_metrics(e, spec, r);
    REQUIRE(metrics.size() == 12);
    for (const Metric& m : metrics) {
        INFO(m.name << ": " << m.value << ", drift " << m.energy_drift);
        CHECK(m.passed());
        CHECK(m.value > 0);  // a real comparison: RK4 never agrees to the last bit
        CHECK(m.tolerance == 1e-9);
        CHECK(m.energy_drift < 1e-11);
    }
    CHECK(metrics[3].name ==
          "(+1, " + minus + "1): ε = " + minus + "0.25: spectral " + minus + " RK4");
    REQUIRE(r.cases.size() == 12);
    for (const ValidationOutcome& o : r.cases) {
        CHECK(o.max_error < 1e-9);
        CHECK(o.terms.size() >= 1);
        CHECK(o.dt > 0);
    }
    const Json data = figure_data(e, spec, r);
    const auto& cases = std::get<Json::Array>(data.find("cases")->variant());
    REQUIRE(cases.size() == 12);
    for (const Json& c : cases) CHECK(c.find("params")->find("harmonics") != nullptr);
}

TEST_CASE("validation: each series is the Jacobi solution over one period T",
          "[report][validation]") {
    const auto e = report::test::paper_experiment("validation-oscillatory");
    const auto& spec = std::get<ValidationSpec>(e.spec);
    const ValidationResult r = compute(e, spec);
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
        const ValidationCase& c = spec.cases[i];
        const ValidationOutcome& o = r.cases[i];
        INFO(o.name);
        const Jacobi x(c.quartic.c4, c.quartic.c2, c.energy);
        REQUIRE(o.x.size() == std::size_t(spec.samples));
        CHECK(o.x.front() == 0);
        CHECK(o.x.back() == 1);  // the axis is t/T
        CHECK(max_error(o, x) < 1e-12);
        // The RK4 dots are on it too, at the markers' times.
        CHECK(o.rk4_x.size() == std::size_t(spec.markers));
        for (std::size_t j = 0; j < o.rk4_x.size(); ++j)
            CHECK(o.rk4_q[j] == Approx(x(o.rk4_x[j] * x.T)).margin(1e-9));
    }
}

TEST_CASE("validation: each panel draws its series, its area and its RK4 dots",
          "[report][validation]") {
    const auto [e, b] = build(report::test::paper_experiment("validation-oscillatory"));
    const auto& spec = std::get<ValidationSpec>(e.spec);
    CHECK(b.figure.rows == 4);
    CHECK(b.figure.cols == 3);
    const ValidationResult r = compute(e, spec);
    for_each_case(b, spec, [&](const plot::Axes& ax, const ValidationCase&, std::size_t i) {
        const plot::Line* line = line_labelled(ax, "Spectral series");
        REQUIRE(line != nullptr);
        CHECK(line->x == r.cases[i].x);
        CHECK(line->y == r.cases[i].q);
        const auto dots = artists_of<plot::Markers>(ax);
        REQUIRE(dots.size() == 1);
        CHECK(dots.front()->y == r.cases[i].rk4_q);
        // The shaded area runs from the curve to zero, so a DC offset shows as area above.
        const auto areas = artists_of<plot::Area>(ax);
        REQUIRE(areas.size() == 1);
        CHECK(areas.front()->baseline == 0);
        CHECK(areas.front()->y == line->y);
        CHECK(has_dc_line(ax) == (r.cases[i].dc != 0));
    });
}

TEST_CASE("validation: the DC offset appears exactly on the k > 1 branch", "[report][validation]") {
    const auto e = report::test::paper_experiment("validation-oscillatory");
    const auto& spec = std::get<ValidationSpec>(e.spec);
    const ValidationResult r = compute(e, spec);
    int with_dc = 0;
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
        const ValidationCase& c = spec.cases[i];
        INFO(r.cases[i].name);
        const Jacobi x(c.quartic.c4, c.quartic.c2, c.energy);
        const bool trapped = x.kind == Jacobi::dn;  // (+1,-1) at ε < 0
        CHECK(trapped == (c.kind.regime == core::Regime::even_dc));
        CHECK(period_mean(r.cases[i].q) == Approx(x.dc).margin(1e-13));
        CHECK(r.cases[i].dc == Approx(x.dc).margin(1e-13));
        CHECK((r.cases[i].dc != 0) == trapped);
        with_dc += trapped;
    }
    CHECK(with_dc == 2);  // ε = -0.25 and -0.001
    // Values: π sqrt(A1)/(2K) at ε = -0.25 and -0.001 (mpmath, 30 digits).
    CHECK(period_mean(r.cases[3].q) == Approx(0.881899883481242294924).epsilon(1e-13));
    CHECK(period_mean(r.cases[4].q) == Approx(0.428182880711855409925).epsilon(1e-13));
}

TEST_CASE("validation: physical cases, states, several periods and a ragged grid",
          "[report][validation]") {
    report::test::TempDir dir;
    const auto [e, b] =
        build(report::test::experiment_from_text(dir, "mixed", R"yaml(kind: validation
columns: 2
periods: 2
cases:
  - {c4: 2, c2: -3, energy: -0.5}
  - {c4: -0.25, c2: 2, energy: 1.5, label: "a (−1, +1) pocket"}
  - {sigma: 1, gamma: -1, x0: -1.2, v0: 0.3}
  - {c4: 0, c2: 3, energy: 2}
  - {sigma: 1, gamma: 1, epsilon: 0.2}
  - {sigma: 1, gamma: -1, epsilon: -2.5e-8}
  - {sigma: -1, gamma: 1, epsilon: 0.49999}
)yaml"));
    CHECK(b.figure.rows == 4);
    CHECK(b.figure.cols == 2);
    CHECK(b.figure.panels[6].visible);
    CHECK_FALSE(b.figure.panels[7].visible);
    CHECK(b.figure.panels[5].title == "(+1, " + minus + "1): <i>ε</i> = " + minus + "2.5×10⁻⁸");
    CHECK(b.figure.panels[6].title == "(" + minus + "1, +1): <i>ε</i> = +0.49999");
    const double pt = b.figure.style.font.title;
    const auto sub = [pt](const char* x, const char* i) {
        return "<i>" + std::string(x) + "</i>" + plot::sub(i, pt);
    };
    CHECK(b.figure.panels[0].title == sub("c", "4") + " = 2, " + sub("c", "2") + " = " + minus +
                                          "3: <i>E</i> = " + minus + "0.5");
    CHECK(b.figure.panels[1].title == "a (−1, +1) pocket");
    CHECK(b.figure.panels[2].title == "(+1, " + minus + "1): " + sub("x", "0") + " = " + minus +
                                          "1.2, " + sub("v", "0") + " = 0.3");
    CHECK(b.metrics[2].name ==
          "(+1, " + minus + "1): x₀ = " + minus + "1.2, v₀ = 0.3: spectral " + minus + " RK4");
    CHECK(b.figure.panels[4].title == "(+1, +1): <i>ε</i> = +0.2");
    REQUIRE(b.metrics.size() == 7);
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value);
        CHECK(m.passed());
    }
    const auto& spec = std::get<ValidationSpec>(e.spec);
    const ValidationResult r = compute(e, spec);
    // Canonical starts: the Jacobi forms above. Not case 5: at ε = -2.5e-8 Boost's Jacobi
    // functions, which form k' from k, lose 1e-8 of k'² and so of the period (the core's
    // series there is tested against mpmath in tests/core).
    for (std::size_t i : {0u, 1u, 3u, 4u, 6u}) {
        const ValidationCase& c = spec.cases[i];
        const Jacobi x(c.quartic.c4, c.quartic.c2, c.energy);
        CHECK(r.cases[i].x.back() == 2);
        INFO(b.figure.panels[i].title);
        CHECK(max_error(r.cases[i], x) < 1e-12);
        CHECK(has_dc_line(b.figure.panels[i]) == (i == 0));
    }
    CHECK(has_dc_line(b.figure.panels[5]));
    // The state (-1.2, 0.3) lies in the left well of (+1,-1): the curve starts there and
    // its mean is minus the DC term of its energy.
    const ValidationCase& s = spec.cases[2];
    const Jacobi well(s.quartic.c4, s.quartic.c2, s.energy);
    const std::vector<double>& q = r.cases[2].q;
    CHECK(q.front() == Approx(-1.2).margin(1e-13));
    CHECK(s.energy == Approx(0.3 * 0.3 / 2 + 0.5 * std::pow(1.2, 4) - 1.2 * 1.2).margin(1e-15));
    double mean = 0;  // two periods
    for (std::size_t j = 0; j + 1 < q.size(); ++j) mean += q[j];
    mean /= double(q.size() - 1);
    CHECK(mean == Approx(-well.dc).margin(1e-13));
    CHECK(has_dc_line(b.figure.panels[2]));
}

TEST_CASE("validation: one legend beside the first row, a dotted DC line labelled DC",
          "[report][validation]") {
    const auto [e, b] = build(report::test::paper_experiment("validation-oscillatory"));
    int legends = 0;
    for (const auto& ax : b.figure.panels) legends += ax.legend.show;
    CHECK(legends == 1);
    const plot::Axes& host = b.figure.panel(0, b.figure.cols - 1);
    CHECK(host.legend.show);
    CHECK(host.legend.position == plot::LegendPos::outside_right);
    const auto entries = plot::legend_entries(host);
    REQUIRE(entries.size() == 2);
    CHECK(entries[0].label == "Spectral series");
    CHECK(entries[1].label == "RK4");
    const auto texts = artists_of<plot::Text>(b.figure.panels[3]);
    REQUIRE(texts.size() == 1);
    CHECK(texts.front()->markup == "DC");
    CHECK(texts.front()->y == Approx(0.881899883481242294924).epsilon(1e-13));
}

TEST_CASE("validation: the PNG has the experiment's size and every panel its line and dots",
          "[report][validation][raster]") {
    const auto [e, b] = build(report::test::paper_experiment("validation-oscillatory"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    report::test::check_ink(b.figure, r, b.figure.style.cycle[0], 100);  // spectral line
    report::test::check_ink(b.figure, r, b.figure.style.cycle[3], 100);  // RK4 dots
}
