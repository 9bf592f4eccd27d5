// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "figures/figure_checks.hpp"
#include "plot/style.hpp"

using namespace quartic;
using namespace quartic::report;
using quartic::report::test::artists_of;
using quartic::report::test::build;
using quartic::report::test::for_each_case;
using quartic::report::test::line_labelled;
using quartic::report::test::minus;

namespace {

// The separatrices (eq:proof_sep_transform, DLMF 22.5(ii)) for U = c4 x⁴ + c2 x²:
//   c4 > 0 > c2 at E = 0:        x = sqrt(-c2/c4) sech(sqrt(-2 c2) t)
//   c4 < 0 < c2 at E = c2²/4|c4|: x = sqrt(c2/(2|c4|)) tanh(sqrt(c2) t)
// (backbone: sqrt2 sech(sqrt2 τ) and tanh τ), written out here from the roots
// A1 = -c2/c4 (double root A2 = 0) and A1 = A2 = c2/(2|c4|).
struct ClosedForm {
    bool sech;
    double amplitude, rate;
    ClosedForm(double c4, double c2)
        : sech(c4 > 0),
          amplitude(c4 > 0 ? std::sqrt(-c2 / c4) : std::sqrt(c2 / (-2 * c4))),
          rate(c4 > 0 ? std::sqrt(-2 * c2) : std::sqrt(c2)) {}
    double operator()(double t) const {
        return sech ? amplitude / std::cosh(rate * t) : amplitude * std::tanh(rate * t);
    }
};

}  // namespace

TEST_CASE("separatrix: the paper's two panels, titled and with their legend",
          "[report][separatrix]") {
    const auto [e, b] = build(report::test::paper_experiment("validation-separatrix"));
    REQUIRE(b.figure.panels.size() == 2);
    CHECK(b.figure.panels[0].title ==
          "Separatrix: (<i>σ</i>, <i>γ</i>) = (+1, " + minus + "1), <i>ε</i> = 0");
    CHECK(b.figure.panels[1].title ==
          "Separatrix: (<i>σ</i>, <i>γ</i>) = (" + minus + "1, +1), <i>ε</i> = ½");
    CHECK(b.figure.panels[0].legend.show);
    const auto entries = plot::legend_entries(b.figure.panels[0]);
    REQUIRE(entries.size() == 3);
    CHECK(entries[0].label == "Spectral");
    CHECK(entries[1].label == "Closed form");
    CHECK(entries[2].label == "RK4");  // as every other figure names its reference
    const plot::Line* cf = line_labelled(b.figure.panels[0], "Closed form");
    REQUIRE(cf != nullptr);
    CHECK_FALSE(cf->dash.empty());
    CHECK(cf->width < line_labelled(b.figure.panels[0], "Spectral")->width);
}

TEST_CASE("separatrix: the continuum integral is the closed form to 1e-12 for |Ω_L t| <= 10",
          "[report][separatrix]") {
    const auto e = report::test::paper_experiment("validation-separatrix");
    const auto& spec = std::get<SeparatrixSpec>(e.spec);
    const SeparatrixResult r = compute(e, spec);
    REQUIRE(r.t.size() == std::size_t(spec.samples));
    CHECK(r.t.back() == spec.t_end);
    REQUIRE(r.cases.size() == spec.cases.size());
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
        const SeparatrixOutcome& o = r.cases[i];
        INFO(o.name);
        const ClosedForm x(spec.cases[i].quartic.c4, spec.cases[i].quartic.c2);
        double worst = 0, worst_closed = 0;
        for (std::size_t j = 0; j < r.t.size(); ++j) {
            const double t = r.t[j];
            worst_closed = std::max(worst_closed, std::abs(o.q_closed[j] - x(t)));
            if (x.rate * t <= 10) worst = std::max(worst, std::abs(o.q_integral[j] - x(t)));
        }
        CHECK(worst < 1e-12);
        CHECK(worst_closed < 1e-15);
        CHECK(o.integral_error < 1e-12);
    }
    const std::vector<Metric> metrics = figure_metrics(e, spec, r);
    REQUIRE(metrics.size() == 4);
    CHECK(metrics[0].name ==
          "(σ, γ) = (+1, " + minus + "1), ε = 0: continuum integral " + minus + " closed form");
    CHECK(metrics[3].name == "(σ, γ) = (" + minus + "1, +1), ε = ½: RK4 " + minus + " closed form");
    CHECK(metrics[0].value == r.cases[0].integral_error);
    CHECK(metrics[3].value == r.cases[1].rk4_max_error);
}

TEST_CASE("separatrix: each panel draws the integral over its area, the closed form and RK4",
          "[report][separatrix]") {
    const auto [e, b] = build(report::test::paper_experiment("validation-separatrix"));
    const auto& spec = std::get<SeparatrixSpec>(e.spec);
    const SeparatrixResult r = compute(e, spec);
    for_each_case(b, spec, [&](const plot::Axes& ax, const SeparatrixCase&, std::size_t i) {
        const plot::Line* integral = line_labelled(ax, "Spectral");
        const plot::Line* closed = line_labelled(ax, "Closed form");
        REQUIRE(integral != nullptr);
        REQUIRE(closed != nullptr);
        CHECK(integral->y == r.cases[i].q_integral);
        CHECK(closed->y == r.cases[i].q_closed);
        const auto areas = artists_of<plot::Area>(ax);
        REQUIRE(areas.size() == 1);
        CHECK(areas.front()->y == integral->y);
        CHECK(areas.front()->baseline == 0);
        const auto dots = artists_of<plot::Markers>(ax);
        REQUIRE(dots.size() == 1);
        CHECK(dots.front()->y == r.cases[i].rk4_x);
    });
}

TEST_CASE("separatrix: RK4 from the closed form's state at t = 0 follows it to t = 8",
          "[report][separatrix]") {
    const auto e = report::test::paper_experiment("validation-separatrix");
    const auto& spec = std::get<SeparatrixSpec>(e.spec);
    const SeparatrixResult r = compute(e, spec);
    const std::vector<Metric> metrics = figure_metrics(e, spec, r);
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
        const SeparatrixOutcome& o = r.cases[i];
        INFO(o.name);
        const ClosedForm x(spec.cases[i].quartic.c4, spec.cases[i].quartic.c2);
        REQUIRE(o.rk4_t.size() == std::size_t(spec.markers));
        CHECK(o.rk4_t.front() == 0);
        CHECK(o.rk4_x.front() == x(0));  // (sqrt2, 0) or (0, 1)
        CHECK(o.x0 == x(0));
        for (std::size_t j = 0; j < o.rk4_t.size(); ++j)
            CHECK(o.rk4_x[j] == Approx(x(o.rk4_t[j])).margin(1e-10));
        const Metric& m = metrics[2 * i + 1];
        INFO(m.name << ": " << m.value << ", drift " << m.energy_drift);
        CHECK(m.passed());
        CHECK(m.energy_drift < 1e-14);
    }
}

TEST_CASE(
    "separatrix: over a long time round-off carries RK4 off the separatrix, and the metric says so",
    "[report][separatrix]") {
    report::test::TempDir dir;
    const auto [e, b] =
        build(report::test::experiment_from_text(dir, "long", R"yaml(kind: separatrix
t_end: 40
samples: 800
cases:
  - {sigma: 1, gamma: -1}
  - {c4: -0.25, c2: 2, label: "physical (−1, +1)"}
)yaml"));
    REQUIRE(b.metrics.size() == 4);
    CHECK(b.metrics[0].passed());  // the integral has no such drift
    CHECK(b.metrics[2].passed());
    CHECK_FALSE(b.metrics[1].passed());
    CHECK_FALSE(b.metrics[3].passed());
    CHECK(b.figure.panels[1].title == "physical (−1, +1)");
    const SeparatrixResult r = compute(e, std::get<SeparatrixSpec>(e.spec));
    // A deviation δ from the separatrix grows like δ e^{Ω_L t} (Ω_L = √2 in both). With δ
    // between a fraction of an ulp of the start and the truncation error of the RK4 steps
    // (1e-17 to 1e-12), it passes 1e-9 at Ω_L t between ln(1e3) ≈ 6.9 and ln(1e8) ≈ 18.4.
    for (const SeparatrixOutcome& o : r.cases) {
        CHECK(o.rk4_departs_after * std::sqrt(2) > std::log(1e-9 / 1e-12));
        CHECK(o.rk4_departs_after * std::sqrt(2) < std::log(1e-9 / 1e-17));
    }
    // (+1,-1) stays bounded (it falls into a well or crosses); (-1,+1) runs away.
    CHECK(std::isnan(r.cases[0].rk4_runaway_after));
    CHECK(r.cases[1].rk4_runaway_after < 40);
    const auto& cases = std::get<Json::Array>(b.data.find("cases")->variant());
    CHECK(std::isnan(std::get<double>(cases[0].find("rk4_runaway_after")->variant())));
    // The y range is the separatrix's: runaway dots are clipped, not autoscaled.
    CHECK(b.figure.panels[1].y.max.value() < 2.5);
}

TEST_CASE("separatrix: the PNG has the experiment's size and every panel its line and dots",
          "[report][separatrix][raster]") {
    const auto [e, b] = build(report::test::paper_experiment("validation-separatrix"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    report::test::check_ink(b.figure, r, b.figure.style.cycle[0], 100);
    report::test::check_ink(b.figure, r, b.figure.style.cycle[3], 50);
}
