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
using quartic::report::test::minus;

namespace {

const double root2 = std::sqrt(2.0);  // Ω0 of (0,+1) (Discussion)

// The line whose legend label contains `part` (exactly one).
const plot::Line& line_with(const plot::Axes& ax, const std::string& part) {
    const plot::Line* found = nullptr;
    int n = 0;
    for (const auto* l : artists_of<plot::Line>(ax))
        if (l->label.find(part) != std::string::npos) {
            found = l;
            ++n;
        }
    INFO(part);
    REQUIRE(n == 1);
    return *found;
}

// y(-t) = parity · y(t) on a grid symmetric about 0.
void check_parity(const plot::Line& l, int parity) {
    const std::size_t n = l.x.size();
    for (std::size_t i = 0; i < n; ++i) {
        REQUIRE(l.x[n - 1 - i] == Approx(-l.x[i]).margin(1e-15));
        CHECK(l.y[n - 1 - i] == Approx(parity * l.y[i]).epsilon(1e-14).margin(1e-15));
    }
}

void check_values(const plot::Line& l, double (*f)(double), double amplitude) {
    for (std::size_t i = 0; i < l.x.size(); ++i)
        CHECK(l.y[i] == Approx(amplitude * f(root2 * l.x[i])).epsilon(1e-14).margin(1e-15));
}

}  // namespace

TEST_CASE("wick: compute gives √ε cos, sin, cosh, sinh(Ω0 τ) and RK4 on the two branches",
          "[report][wick]") {
    const auto e = report::test::paper_experiment("figS1-wick");
    const auto& spec = std::get<WickSpec>(e.spec);
    const WickResult r = compute(e, spec);
    CHECK(r.Omega0 == Approx(root2).epsilon(1e-15));
    CHECK(r.amplitude == std::sqrt(spec.energy));
    REQUIRE(r.t.size() == std::size_t(spec.samples));
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        const double u = root2 * r.t[i], a = r.amplitude;
        CHECK(r.cos_q[i] == Approx(a * std::cos(u)).epsilon(1e-14).margin(1e-15));
        CHECK(r.sin_q[i] == Approx(a * std::sin(u)).epsilon(1e-14).margin(1e-15));
        CHECK(r.cosh_q[i] == Approx(a * std::cosh(u)).epsilon(1e-14).margin(1e-15));
        CHECK(r.sinh_q[i] == Approx(a * std::sinh(u)).epsilon(1e-14).margin(1e-15));
        CHECK(r.separatrix_q[i] == Approx(a * std::exp(u) / 2).epsilon(1e-14).margin(1e-15));
    }
    REQUIRE(r.branches.size() == 2);
    CHECK(r.branches[0].energy == -spec.energy);
    CHECK(r.branches[1].energy == spec.energy);
    double (*branch[2])(double) = {[](double x) { return std::cosh(x); },
                                   [](double x) { return std::sinh(x); }};
    for (int k = 0; k < 2; ++k) {
        const ImaginaryTimeBranch& b = r.branches[std::size_t(k)];
        INFO(b.name);
        REQUIRE(b.dots_t.size() > 5);
        for (std::size_t i = 0; i < b.dots_t.size(); ++i) {
            CHECK(b.dots_q[i] ==
                  Approx(branch[k](root2 * b.dots_t[i])).epsilon(1e-11).margin(1e-12));
            CHECK(b.dots_q[i] >= spec.y_range.lo);  // only the dots inside the box
            CHECK(b.dots_q[i] <= spec.y_range.hi);
        }
        CHECK(b.max_relative_error < 1e-11);
        CHECK(b.rk4_samples > 0);
    }
    const std::vector<Metric> metrics = figure_metrics(e, spec, r);
    REQUIRE(metrics.size() == 2);
    CHECK(metrics[0].value == r.branches[0].max_relative_error);
    CHECK(metrics[1].energy_drift == r.branches[1].energy_drift);
}

TEST_CASE("wick: real-time cos/sin of (0,+1) beside their imaginary-time cosh/sinh",
          "[report][wick]") {
    const auto [e, b] = build(report::test::paper_experiment("figS1-wick"));
    REQUIRE(b.figure.rows == 1);
    REQUIRE(b.figure.cols == 2);
    const plot::Axes& left = b.figure.panel(0, 0);
    CHECK(left.title.find("Real → Imaginary Time") == 0);
    REQUIRE(artists_of<plot::Line>(left).size() == 4);
    const plot::Line& c = line_with(left, "cos(");
    const plot::Line& s = line_with(left, "sin(");
    const plot::Line& ch = line_with(left, "cosh(");
    const plot::Line& sh = line_with(left, "sinh(");
    // Real time dashed, imaginary time solid; even blue, odd red.
    CHECK_FALSE(c.dash.empty());
    CHECK_FALSE(s.dash.empty());
    CHECK(ch.dash.empty());
    CHECK(sh.dash.empty());
    CHECK(c.color == ch.color);
    CHECK(s.color == sh.color);
    CHECK(c.color != s.color);
    check_parity(c, +1);
    check_parity(ch, +1);
    check_parity(s, -1);
    check_parity(sh, -1);
    check_values(
        c, [](double x) { return std::cos(x); }, 1);
    check_values(
        s, [](double x) { return std::sin(x); }, 1);
    check_values(
        ch, [](double x) { return std::cosh(x); }, 1);
    check_values(
        sh, [](double x) { return std::sinh(x); }, 1);
    CHECK(c.label.find("even") == 0);
    CHECK(s.label.find("odd") == 0);
}

TEST_CASE("wick: bounce, transit and the separatrix e^{√2 t}/2 in imaginary time",
          "[report][wick]") {
    const auto [e, b] = build(report::test::paper_experiment("figS1-wick"));
    const auto& spec = std::get<WickSpec>(e.spec);
    const plot::Axes& right = b.figure.panel(0, 1);
    CHECK(right.title.find("Imaginary Time") == 0);
    const plot::Line& bounce = line_with(right, "bounce");
    const plot::Line& transit = line_with(right, "transit");
    const plot::Line& sep = line_with(right, "separatrix");
    check_parity(bounce, +1);
    check_parity(transit, -1);
    check_values(
        bounce, [](double x) { return std::cosh(x); }, 1);
    check_values(
        transit, [](double x) { return std::sinh(x); }, 1);
    check_values(
        sep, [](double x) { return std::exp(x) / 2; }, 1);
    CHECK(bounce.label.find("<i>ε</i> = " + minus + "1") != std::string::npos);
    CHECK(sep.label.find("/2") != std::string::npos);
    CHECK(sep.color != bounce.color);
    CHECK(sep.color != transit.color);
    // Both panels: the box of the experiment, curves clipped to it.
    for (const auto& ax : b.figure.panels) {
        CHECK(ax.x.min == spec.t_range.lo);
        CHECK(ax.x.max == spec.t_range.hi);
        CHECK(ax.y.min == spec.y_range.lo);
        CHECK(ax.y.max == spec.y_range.hi);
    }
}

TEST_CASE("wick: RK4 on U = -x² lies on the bounce and transit, forward and backward",
          "[report][wick]") {
    const auto [e, b] = build(report::test::paper_experiment("figS1-wick"));
    const auto& spec = std::get<WickSpec>(e.spec);
    const auto dots = artists_of<plot::Markers>(b.figure.panel(0, 1));
    REQUIRE(dots.size() == 2);
    double (*branch[2])(double) = {[](double x) { return std::cosh(x); },
                                   [](double x) { return std::sinh(x); }};
    for (int k = 0; k < 2; ++k) {
        const plot::Markers& m = *dots[std::size_t(k)];
        REQUIRE(m.x.size() > 5);
        bool before = false, after = false;
        for (std::size_t i = 0; i < m.x.size(); ++i) {
            CHECK(m.y[i] == Approx(branch[k](root2 * m.x[i])).epsilon(1e-11).margin(1e-12));
            CHECK(m.y[i] >= spec.y_range.lo);  // only the dots inside the box
            CHECK(m.y[i] <= spec.y_range.hi);
            before |= m.x[i] < 0;
            after |= m.x[i] > 0;
        }
        CHECK(before);
        CHECK(after);
    }
    REQUIRE(b.metrics.size() == 2);
    CHECK(b.metrics[0].name.find("(0, " + minus + "1) bounce: RK4 " + minus + " closed form") == 0);
    CHECK(b.metrics[1].name.find("(0, " + minus + "1) transit") == 0);
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value << ", drift " << m.energy_drift);
        CHECK(m.passed());
        CHECK(m.value < 1e-11);
    }
    const auto& branches = std::get<Json::Array>(b.data.find("branches")->variant());
    REQUIRE(branches.size() == 2);
    CHECK(std::get<double>(branches[0].find("energy")->variant()) == -1);
    CHECK(std::get<double>(branches[1].find("energy")->variant()) == 1);
    CHECK(std::get<double>(b.data.find("Omega0")->variant()) == Approx(root2).epsilon(1e-15));
}

TEST_CASE("wick: another energy scales every branch by sqrt(ε)", "[report][wick]") {
    report::test::TempDir dir;
    const auto [e, b] = build(report::test::experiment_from_text(dir, "wick4", R"yaml(kind: wick
energy: 4
t_range: [-3, 5]
y_range: [-10, 30]
markers: 17
)yaml"));
    const plot::Axes& left = b.figure.panel(0, 0);
    const plot::Axes& right = b.figure.panel(0, 1);
    check_values(
        line_with(left, "cos("), [](double x) { return std::cos(x); }, 2);
    check_values(
        line_with(right, "bounce"), [](double x) { return std::cosh(x); }, 2);
    check_values(
        line_with(right, "transit"), [](double x) { return std::sinh(x); }, 2);
    // The separatrix drawn is the asymptote both branches approach: sqrt(ε) e^{√2 τ}/2.
    check_values(
        line_with(right, "separatrix"), [](double x) { return std::exp(x) / 2; }, 2);
    CHECK(line_with(right, "bounce").label.find("2 cosh(") != std::string::npos);
    for (const Metric& m : b.metrics) CHECK(m.passed());
}

TEST_CASE("wick: the PNG has the experiment's size and both panels their curves",
          "[report][wick][raster]") {
    const auto [e, b] = build(report::test::paper_experiment("figS1-wick"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::Style& st = b.figure.style;
    report::test::check_ink(b.figure, r, st.cycle[0], 200);  // cos, cosh; bounce
    report::test::check_ink(b.figure, r, st.cycle[1], 200);  // sin, sinh; transit
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    CHECK(report::test::count_colour(r, plot::pixel_box(layout, 1), st.cycle[2]) >
          200);  // separatrix
    CHECK(report::test::count_colour(r, plot::pixel_box(layout, 0), st.cycle[2]) == 0);
}
