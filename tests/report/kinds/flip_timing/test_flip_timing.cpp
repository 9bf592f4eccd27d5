// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>

#include <cmath>
#include <vector>

#include "figures/figure_checks.hpp"
#include "figures/spacecraft_checks.hpp"

using namespace quartic;
using namespace quartic::report;
using report::test::artists_of;
using report::test::items;
using report::test::member;
using report::test::number;

namespace {

// For the normalized body at distance δ = k'² from the separatrix: T/2 = 2K(k)/√C1
// (eq:Dzhanibekov_period) with K(k) = R_F(0, δ, 1) (DLMF 19.25.1), and the plateau
// fraction 1 - F(arcsin level, k)/K(k) of y2 = √C3 sn(√C1 t, k) (core/flip_timing.hpp),
// both from Boost.
double half_period(double delta, double C1) {
    return 2 * boost::math::ellint_rf(0.0, delta, 1.0) / std::sqrt(C1);
}

double plateau(double delta, double level) {
    const double k = std::sqrt(1 - delta);
    return 1 - boost::math::ellint_1(k, std::asin(level)) / boost::math::ellint_rf(0.0, delta, 1.0);
}

bool decreasing(const std::vector<double>& v) {
    for (std::size_t i = 0; i + 1 < v.size(); ++i)
        if (!(v[i + 1] < v[i])) return false;
    return true;
}

}  // namespace

TEST_CASE("flip timing: T/2 and the plateau against δ, spectral and RK4", "[report][flip_timing]") {
    const auto e = report::test::paper_experiment("flip-timing");
    const auto& spec = std::get<FlipTimingSpec>(e.spec);
    const FlipTimingResult r = compute(e, spec);
    REQUIRE(r.points.size() == std::size_t(spec.samples));
    std::vector<double> delta, flip, fraction, flip_rk4, fraction_rk4;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        const core::FlipTimingPoint& p = r.points[i];
        const double d = p.distance;
        const double expected_d =
            std::pow(10.0, std::log10(spec.distance_range.lo) +
                               double(i) / double(spec.samples - 1) *
                                   std::log10(spec.distance_range.hi / spec.distance_range.lo));
        CHECK(d == Approx(expected_d).epsilon(1e-12));
        INFO("δ = " << d);
        CHECK(p.spectral.flip_interval == Approx(half_period(d, spec.C1)).epsilon(1e-13));
        CHECK(p.T == Approx(2 * half_period(d, spec.C1)).epsilon(1e-13));
        CHECK(p.spectral.plateau_fraction == Approx(plateau(d, spec.level)).margin(1e-10));
        CHECK(p.rk4.flip_interval == Approx(p.spectral.flip_interval).epsilon(1e-9));
        CHECK(p.rk4.plateau_fraction == Approx(p.spectral.plateau_fraction).margin(1e-9));
        CHECK(p.rk4.zero_crossings >= 3);
        delta.push_back(d);
        flip.push_back(p.spectral.flip_interval);
        fraction.push_back(p.spectral.plateau_fraction);
        flip_rk4.push_back(p.rk4.flip_interval);
        fraction_rk4.push_back(p.rk4.plateau_fraction);
    }
    // The asymptote beside the dense spectral line: 2 ln(4/√δ)/√C1.
    REQUIRE(r.asymptote.size() == r.line.distance.size());
    for (std::size_t i = 0; i < r.asymptote.size(); ++i)
        CHECK(r.asymptote[i] ==
              Approx(2 * std::log(4 / std::sqrt(r.line.distance[i])) / std::sqrt(spec.C1)));
    // Towards the separatrix (δ -> 0) the flip waits longer and the plateau takes more of
    // the period: both fall as δ grows, for RK4 as for the series.
    CHECK(decreasing(flip));
    CHECK(decreasing(fraction));
    CHECK(decreasing(flip_rk4));
    CHECK(decreasing(fraction_rk4));
    CHECK(fraction.front() > 0.85);
    CHECK(fraction.back() < 0.35);
    const std::vector<Metric> metrics = figure_metrics(e, spec, r);
    REQUIRE(metrics.size() == 2);
    CHECK(metrics[0].value == r.max_relative_flip_error);
    CHECK(metrics[1].value == r.max_plateau_error);
    for (const Metric& m : metrics) {
        INFO(m.name << ": " << m.value);
        CHECK(m.passed());
        CHECK(m.value > 0);
        CHECK(m.energy_drift < 1e-12);
    }
}

TEST_CASE("flip timing: two log panels, lines, dots and the separatrix asymptote",
          "[report][flip_timing]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("flip-timing"));
    const auto& spec = std::get<FlipTimingSpec>(e.spec);
    REQUIRE(b.figure.cols == 2);
    for (const plot::Axes& ax : b.figure.panels) {
        CHECK(ax.x.scale == plot::Scale::log);
        const plot::Line* line = report::test::line_labelled(ax, "spectral");
        REQUIRE(line != nullptr);
        CHECK(line->x.size() > 4 * std::size_t(spec.samples));
        CHECK(decreasing(line->y));
        const auto dots = artists_of<plot::Markers>(ax);
        REQUIRE(dots.size() == 1);
        CHECK(dots.front()->x.size() == std::size_t(spec.samples));
    }
    const plot::Axes& left = b.figure.panel(0, 0);
    const plot::Line* flip = report::test::line_labelled(left, "spectral");
    for (std::size_t i = 0; i < flip->x.size(); ++i)
        CHECK(flip->y[i] == Approx(half_period(flip->x[i], spec.C1)).epsilon(1e-13));
    // 2 ln(4/√δ)/√C1 (K ≈ ln(4/k'), DLMF 19.12.1) meets T/2 as δ -> 0.
    const auto lines = artists_of<plot::Line>(left);
    const plot::Line* asymptote = lines.front() == flip ? lines.back() : lines.front();
    CHECK(std::abs(asymptote->y.front() - flip->y.front()) / flip->y.front() < 1e-7);
    CHECK(std::abs(asymptote->y.back() - flip->y.back()) / flip->y.back() > 1e-2);
    const plot::Axes& right = b.figure.panel(0, 1);
    CHECK(*right.y.min == 0);
    CHECK(*right.y.max == 1);
}

TEST_CASE("flip timing: without RK4 there are no dots and no metrics", "[report][flip_timing]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(
        report::test::experiment_from_text(dir, "spectral", R"yaml(kind: flip_timing
C1: 4
distance_range: [1e-6, 0.1]
samples: 6
rk4: false
)yaml"));
    CHECK(b.metrics.empty());
    for (const plot::Axes& ax : b.figure.panels) CHECK(artists_of<plot::Markers>(ax).empty());
    const auto& points = items(member(b.data, "points"));
    REQUIRE(points.size() == 6);
    CHECK(points[0].find("rk4") == nullptr);
    CHECK(number(points[0], "flip_interval") == Approx(half_period(1e-6, 4)).epsilon(1e-13));
}

TEST_CASE("flip timing: the rendered figure has its size and ink", "[report][flip_timing]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("flip-timing"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    const plot::Style& st = b.figure.style;
    for (std::size_t p = 0; p < 2; ++p) {
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, p), st.cycle[0]) >
              300);  // lines
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, p), st.cycle[3]) >
              150);  // dots
    }
}
