// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "core/rigid_body.hpp"
#include "core/spacecraft_setup.hpp"
#include "figures/figure_checks.hpp"
#include "figures/spacecraft_checks.hpp"

using namespace quartic;
using namespace quartic::report;
using report::test::artists_of;
using report::test::Clock;
using report::test::clock_of;
using report::test::items;
using report::test::K_of;
using report::test::member;
using report::test::number;
using report::test::text;

namespace {

const plot::Style paper_style;
const plot::Color red = paper_style.cycle[1], green = paper_style.cycle[2],
                  blue = paper_style.cycle[0];

// The bars of a stable axis (1 or 3) in a spectrum panel.
std::vector<const plot::Bars*> bars_of_axis(const plot::Axes& ax, int axis) {
    return report::test::artists_with_role<plot::Bars>(
        ax, "spectral lines axis " + std::to_string(axis));
}

// The rings of the intermediate axis (not the legend's empty sample).
const plot::Markers* rings_of(const plot::Axes& ax) {
    const auto rings = report::test::artists_with_role<plot::Markers>(ax, "spectral lines axis 2");
    REQUIRE(rings.size() == 1);
    return rings.front();
}

// The harmonic numbers n = x/Ω0 of the positions, each checked to be an integer.
std::vector<int> harmonics_at(const std::vector<double>& x, double Omega0) {
    std::vector<int> n;
    for (double v : x) {
        const double r = v / Omega0;
        CHECK(std::abs(r - std::round(r)) < 1e-9);
        n.push_back(int(std::lround(r)));
    }
    return n;
}

bool all_of_parity(const std::vector<int>& n, int parity) {
    return std::all_of(n.begin(), n.end(), [parity](int i) { return i % 2 == parity; });
}

// The parity selection of eq:proof_space_class on one spectrum panel: the stable axis
// with k > 1 (axis 1 when C1 > C3, axis 3 when C3 > C1) has the DC bar and even
// harmonics only, the other stable axis odd cosine harmonics only, the intermediate
// axis (rings) odd sine harmonics only; together they fill every harmonic shown.
void check_parity(const plot::Axes& ax, const Clock& c, double f_hi) {
    const auto major = bars_of_axis(ax, 1), minor = bars_of_axis(ax, 3);
    REQUIRE(major.size() == 1);
    REQUIRE(minor.size() == 1);
    const bool c1_greater = c.C1 > c.C3;
    const auto even = harmonics_at((c1_greater ? major : minor).front()->x, c.Omega0);
    const auto odd = harmonics_at((c1_greater ? minor : major).front()->x, c.Omega0);
    const auto sine = harmonics_at(rings_of(ax)->x, c.Omega0);
    CHECK(all_of_parity(even, 0));
    CHECK(std::count(even.begin(), even.end(), 0) == 1);  // the DC bar
    CHECK(all_of_parity(odd, 1));
    CHECK(all_of_parity(sine, 1));
    CHECK(sine == odd);
    std::set<int> every(even.begin(), even.end());
    every.insert(odd.begin(), odd.end());
    const int top = int(std::floor((f_hi + c.Omega0 / 2) / c.Omega0));
    CHECK(every.size() == std::size_t(top + 1));
    CHECK(*every.rbegin() == top);
    CHECK(sine.size() >= 2);
}

// DLMF 22.11.1-22.11.3 with the nome q = exp(-πK'/K): for C1 > C3, y1 = √C1 dn, y2 =
// √C3 sn, y3 = √C3 cn at u = √C1 t, so harmonic m of Ω0 = π√C1/(2K) has the weight
// √C1 (2π/K) q^(m/2)/(1 ± q^m) (+: cn for odd m, dn for even m; -: sn), and the DC bar
// is c0 = 2·(√C1 π/(2K)).
double dlmf_weight(const Clock& c, int m, bool sine) {
    const double K = K_of(c.k), Kp = K_of(std::sqrt((1 - c.k) * (1 + c.k)));
    const double q = std::exp(-std::numbers::pi * Kp / K), r = std::sqrt(c.C1);
    if (m == 0) return r * std::numbers::pi / K;
    const double qm = std::pow(q, m);
    return r * 2 * std::numbers::pi / K * std::sqrt(qm) / (sine ? 1 - qm : 1 + qm);
}

void check_weights(const plot::Axes& ax, const Clock& c) {
    const auto check = [&](const std::vector<double>& x, const std::vector<double>& h, bool sine) {
        const auto n = harmonics_at(x, c.Omega0);
        for (std::size_t i = 0; i < n.size(); ++i) {
            INFO("harmonic " << n[i] << (sine ? " (sine)" : ""));
            CHECK(h[i] == Approx(dlmf_weight(c, n[i], sine)).epsilon(1e-10));
        }
    };
    check(bars_of_axis(ax, 1).front()->x, bars_of_axis(ax, 1).front()->height, false);
    check(bars_of_axis(ax, 3).front()->x, bars_of_axis(ax, 3).front()->height, false);
    check(rings_of(ax)->x, rings_of(ax)->y, true);
}

// The kernel through DLMF's lines: weight(m) = √C1 (π/K) / cosh(m πK'/(2K)) for cn and dn,
// / sinh for sn (the same q^(m/2)/(1 ± q^m)), continued to any frequency Ω = m Ω0.
double dlmf_kernel(const Clock& c, double frequency, bool sine) {
    const double K = K_of(c.k), Kp = K_of(std::sqrt((1 - c.k) * (1 + c.k)));
    const double x = frequency / c.Omega0 * std::numbers::pi * Kp / (2 * K);
    return std::sqrt(c.C1) * std::numbers::pi / K / (sine ? std::sinh(x) : std::cosh(x));
}

// The weights at `frequency` against DLMF 22.11 (each frequency a harmonic of Ω0).
void check_dlmf(const std::vector<double>& frequency, const std::vector<double>& weight,
                const Clock& c, bool sine, double epsilon, double margin) {
    REQUIRE(frequency.size() == weight.size());
    const auto n = harmonics_at(frequency, c.Omega0);
    for (std::size_t i = 0; i < n.size(); ++i) {
        INFO("harmonic " << n[i] << (sine ? " (sine)" : ""));
        CHECK(weight[i] == Approx(dlmf_weight(c, n[i], sine)).epsilon(epsilon).margin(margin));
    }
}

const std::string both_branches = R"yaml(kind: spacecraft
size: [10, 5]
columns:
  - {C1: 1, T: 10, label: "normalized, C1 > C3"}
  - {moments: [8, 5, 3], omega: [0.5, 0, 2], label: "C3 > C1"}
  - {moments: [5, 3, 8], omega: [0, 1.6, 1], label: "moments out of order"}
frequency_range: [0, 5]
)yaml";

}  // namespace

TEST_CASE("spacecraft: compute gives Fig. 2's lines, kernels, RK4 amplitudes and rates",
          "[report][spacecraft]") {
    const auto e = report::test::paper_experiment("fig2-spacecraft");
    const auto& spec = std::get<SpacecraftSpec>(e.spec);
    const SpacecraftResult r = compute(e, spec);
    CHECK(r.time_row == 0);
    CHECK(r.spectrum_row == 1);
    REQUIRE(r.columns.size() == 3);
    for (std::size_t c = 0; c < 3; ++c) {
        const SpacecraftColumnResult& col = r.columns[c];
        const Clock clock = clock_of(spec.columns[c].inertia, spec.columns[c].omega0);
        INFO("T = " << clock.T);
        const double asked[] = {8, 16, 32};
        CHECK(std::abs(col.solution.body.T() - asked[c]) <= 1e-12 * asked[c]);
        // C1 > C3: axis 1 (dn) the DC term and even harmonics, axis 3 (cn) the odd ones,
        // axis 2 (sn) the odd sines.
        const SpacecraftSpectrum& sp = col.spectrum;
        check_dlmf(sp.line_frequency[0], sp.line_weight[0], clock, false, 1e-10, 0);
        check_dlmf(sp.line_frequency[2], sp.line_weight[2], clock, false, 1e-10, 0);
        check_dlmf(sp.line_frequency[1], sp.line_weight[1], clock, true, 1e-10, 0);
        CHECK(all_of_parity(harmonics_at(sp.line_frequency[0], clock.Omega0), 0));
        CHECK(all_of_parity(harmonics_at(sp.line_frequency[2], clock.Omega0), 1));
        CHECK(sp.line_frequency[1] == sp.line_frequency[2]);
        // The kernels through the lines, at every frequency of the axis.
        REQUIRE(sp.envelope_frequency.size() == 400);
        for (std::size_t i = 0; i < sp.envelope_frequency.size(); ++i) {
            const double f = sp.envelope_frequency[i];
            if (f == 0) continue;  // 1/sinh runs off
            CHECK(sp.envelope[0][i] == Approx(dlmf_kernel(clock, f, false)).epsilon(1e-10));
            CHECK(sp.envelope[1][i] == Approx(dlmf_kernel(clock, f, true)).epsilon(1e-10));
            CHECK(sp.envelope[2][i] == Approx(dlmf_kernel(clock, f, false)).epsilon(1e-10));
        }
        // RK4's Fourier amplitudes: DLMF's where the axis carries the harmonic, zero to the
        // tolerance elsewhere.
        const double largest = std::sqrt(clock.C1) * std::numbers::pi / K_of(clock.k);
        REQUIRE(sp.numerical_frequency.size() == sp.shown.size());
        const auto shown = harmonics_at(sp.numerical_frequency, clock.Omega0);
        for (std::size_t i = 0; i < shown.size(); ++i) {
            const int n = shown[i];
            INFO("harmonic " << n);
            const double w1 = n % 2 == 0 ? dlmf_weight(clock, n, false) : 0;
            const double w3 = n % 2 == 1 ? dlmf_weight(clock, n, false) : 0;
            const double w2 = n % 2 == 1 ? dlmf_weight(clock, n, true) : 0;
            CHECK(std::abs(sp.numerical_weight[0][i] - w1) <= 1e-9 * largest);
            CHECK(std::abs(sp.numerical_weight[1][i] - w2) <= 1e-9 * largest);
            CHECK(std::abs(sp.numerical_weight[2][i] - w3) <= 1e-9 * largest);
        }
        // The time row from y = (√C1, 0, √C3): √C1 dn, √C3 sn, √C3 cn at u = √C1 τ with
        // the column's k (Boost's sn and cn; dn = sqrt((1 - k sn)(1 + k sn)), since Boost's
        // dn is off by 1e-3 where sn = ±1, u = K), RK4 through the same.
        const SpacecraftColumn& body = spec.columns[c];
        const detail::TimeSamples& t = col.time;
        REQUIRE(t.line_t.size() == std::size_t(spec.samples));
        REQUIRE(t.dot_t.size() == std::size_t(spec.markers));
        const double r1 = std::sqrt(body.C1), r3 = std::sqrt(body.C3);
        // The reference's phase is that of 4K(k) with k rounded (T = 32: k' ≈ 1e-6), up to
        // one step of K in k: a value error of at most that step times max|dy/dτ| = √C1 √C3.
        const double step = std::abs(4 * K_of(std::nextafter(body.k, 2.0)) - 4 * K_of(body.k));
        const double margin = 1e-12 * r1 + step * r1 * r3;
        for (std::size_t j = 0; j < t.dot_t.size(); ++j) {
            double cn = 0;
            const double sn = boost::math::jacobi_elliptic(body.k, r1 * t.dot_t[j], &cn);
            const double dn = std::sqrt((1 - body.k * sn) * (1 + body.k * sn));
            CHECK(t.series[0][j] == Approx(r1 * dn).margin(margin));
            CHECK(std::abs(t.series[1][j]) == Approx(r3 * std::abs(sn)).margin(margin));
            CHECK(t.series[2][j] == Approx(r3 * cn).margin(margin));
        }
        CHECK(t.max_error <= e.figure.tolerance);
        CHECK(t.max_error > 0);
    }
}

TEST_CASE("spacecraft: parity selection on both sides of the separatrix", "[report][spacecraft]") {
    report::test::TempDir dir;
    const auto [e, b] =
        report::test::build(report::test::experiment_from_text(dir, "branches", both_branches));
    const auto& spec = std::get<SpacecraftSpec>(e.spec);
    REQUIRE(b.figure.rows == 2);
    REQUIRE(b.figure.cols == 3);
    const Clock normalized = clock_of({8, 5, 3}, spec.columns[0].omega0);
    const Clock c3_greater = clock_of({8, 5, 3}, {0.5, 0, 2});
    const Clock permuted = clock_of({5, 3, 8}, {0, 1.6, 1});
    CHECK(normalized.C1 > normalized.C3);
    CHECK(c3_greater.C3 > c3_greater.C1);
    CHECK(permuted.C1 > permuted.C3);
    CHECK(normalized.T == Approx(10).epsilon(1e-12));
    const std::array<Clock, 3> clocks{normalized, c3_greater, permuted};
    const auto& columns = items(member(b.data, "columns"));
    for (int c = 0; c < 3; ++c) {
        INFO("column " << c);
        check_parity(b.figure.panel(1, c), clocks[std::size_t(c)], 5);
        CHECK(number(columns[std::size_t(c)], "T") ==
              Approx(clocks[std::size_t(c)].T).epsilon(1e-13));
    }
    CHECK(text(columns[0], "branch") == "C1>C3");
    CHECK(text(columns[1], "branch") == "C3>C1");
    CHECK(text(columns[2], "branch") == "C1>C3");
    // The normalized column is drawn in the scaled rates: its weights are DLMF's.
    check_weights(b.figure.panel(1, 0), normalized);
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value);
        CHECK(m.passed());
    }
}

TEST_CASE("spacecraft: the paper's Fig. 2, clocks, coefficients and their agreement",
          "[report][spacecraft]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("fig2-spacecraft"));
    const auto& spec = std::get<SpacecraftSpec>(e.spec);
    REQUIRE(spec.columns.size() == 3);
    const auto& columns = items(member(b.data, "columns"));
    REQUIRE(columns.size() == 3);
    const double asked[] = {8, 16, 32};
    for (std::size_t c = 0; c < 3; ++c) {
        INFO("T = " << asked[c]);
        const Json& col = columns[c];
        const double k = number(col, "k"), T = number(col, "T");
        // C1 and k of the state drawn, (k', k, 0) rounded: the paper's values to round-off.
        CHECK(number(col, "C1") == Approx(1).epsilon(1e-15));
        CHECK(number(col, "C3") == Approx(k * k).epsilon(1e-15));
        CHECK(text(col, "branch") == "C1>C3");
        CHECK(number(col, "Omega0") == Approx(2 * std::numbers::pi / T).epsilon(1e-15));
        // The JSON's T is the period of the state drawn, the plateau start
        // (sqrt(k'²), k, 0), whose orbit is fixed by k'² exactly: 4K(k) to the rounding
        // of k, and the period asked for to 1e-12.
        const double step = std::abs(4 * K_of(std::nextafter(k, 2.0)) - 4 * K_of(k));
        CHECK(std::abs(T - 4 * K_of(k)) <= step + 4 * asked[c] * 1e-16);
        CHECK(std::abs(T - asked[c]) <= 1e-12 * asked[c]);
        // The three axes and their channels (eq:proof_space_class, C1 > C3).
        const auto& axes = items(member(col, "axes"));
        REQUIRE(axes.size() == 3);
        CHECK(number(axes[0], "class") == 1);
        CHECK(text(axes[0], "regime") == "even_dc");
        CHECK(text(axes[0], "parity") == "even");
        CHECK(number(axes[0], "dc") > 0);
        CHECK(number(axes[1], "class") == 2);
        CHECK(text(axes[1], "parity") == "odd");
        CHECK(number(axes[1], "dc") == 0);
        CHECK(number(axes[2], "class") == 1);
        CHECK(text(axes[2], "regime") == "odd");
        for (const Json& a : axes) {
            CHECK(items(member(a, "harmonics")).size() >= 10);
            const Json& numerical = member(a, "numerical");
            CHECK(items(member(numerical, "cos")).size() ==
                  std::size_t(4 / number(col, "Omega0")) + 1);
            CHECK(number(member(a, "agreement"), "significant_terms") >= 5);
        }
        // Heights against DLMF 22.11 (the figure draws y = (ω1, -ω2/2, ω3/2)).
        const Clock clock = clock_of(spec.columns[c].inertia, spec.columns[c].omega0);
        CHECK(clock.k == Approx(k).epsilon(1e-15));
        check_parity(b.figure.panel(1, int(c)), clock, 4);
        check_weights(b.figure.panel(1, int(c)), clock);
        CHECK(number(col, "max_error") <= e.figure.tolerance);
        CHECK(number(col, "max_relative") <= spec.relative_tolerance);
    }
    // Per column: coefficients (max / largest), relative above 1e-6, ω(t) against RK4.
    REQUIRE(b.metrics.size() == 9);
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value << ", drift " << m.energy_drift);
        CHECK(m.passed());
        CHECK(m.value > 0);  // RK4 never agrees to the last bit
        CHECK(m.energy_drift < 1e-13);
    }
    CHECK(b.metrics[0].tolerance == 1e-9);
    CHECK(b.metrics[1].tolerance == 1e-6);
    CHECK(b.metrics[6].name == "T = 32: coefficients, |analytic − RK4| / largest");
}

namespace {

// Fig. 2's bodies started on the plateau, y(0) = (√k'², k, 0): the gap C1 - C3 = y1² is
// then carried to full precision, and with it T (spacecraft_setup.hpp).
Experiment plateau_start(Experiment e) {
    auto& spec = std::get<SpacecraftSpec>(e.spec);
    const double asked[] = {8, 16, 32};
    for (std::size_t c = 0; c < spec.columns.size(); ++c) {
        SpacecraftColumn& col = spec.columns[c];
        const core::NormalizedBody nb =
            core::normalized_body(col.C1, asked[c], col.inertia, core::StartPhase::plateau);
        col.omega0 = nb.omega0;
        col.T = core::TorqueFreeBody(nb.inertia, nb.omega0).T();
    }
    return e;
}

}  // namespace

TEST_CASE("spacecraft: a plateau start holds T exactly and is drawn from the canonical phase",
          "[report][spacecraft]") {
    const auto [e0, paper] = report::test::build(report::test::paper_experiment("fig2-spacecraft"));
    const auto [e, b] = report::test::build(plateau_start(e0));
    const auto& columns = items(member(b.data, "columns"));
    const auto& paper_columns = items(member(paper.data, "columns"));
    const double asked[] = {8, 16, 32};
    for (std::size_t c = 0; c < 3; ++c) {
        INFO("T = " << asked[c]);
        CHECK(std::abs(number(columns[c], "T") - asked[c]) <= 1e-12 * asked[c]);
        // The panels start where y = (1, 0, k): half a period before the core's epoch.
        CHECK(number(columns[c], "time_origin") == Approx(-asked[c] / 4).epsilon(1e-12));
        const plot::Axes& time = b.figure.panel(0, int(c));
        const auto lines = artists_of<plot::Line>(time);
        REQUIRE(lines.size() >= 3);
        const double k = number(paper_columns[c], "k");
        CHECK(lines[0]->y.front() == Approx(1).epsilon(1e-12));
        CHECK(lines[1]->y.front() == Approx(0).margin(1e-12));
        CHECK(lines[2]->y.front() == Approx(k).epsilon(1e-12));
        // The same spectrum as the paper's start: the periods differ by 3.3e-12 at most.
        const auto mine = bars_of_axis(b.figure.panel(1, int(c)), 1).front();
        const auto theirs = bars_of_axis(paper.figure.panel(1, int(c)), 1).front();
        REQUIRE(mine->height.size() == theirs->height.size());
        for (std::size_t i = 0; i < mine->height.size(); ++i)
            CHECK(mine->height[i] == Approx(theirs->height[i]).epsilon(1e-10));
    }
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value);
        CHECK(m.passed());
    }
}

TEST_CASE("spacecraft: rows, envelopes and the RK4 overlay follow the experiment",
          "[report][spacecraft]") {
    report::test::TempDir dir;
    const auto [e, b] =
        report::test::build(report::test::experiment_from_text(dir, "bare", R"yaml(kind: spacecraft
columns:
  - {C1: 2, T: 6}
rows: [spectrum]
envelopes: false
numerical_spectrum: false
weight_range: [1e-4, 10]
)yaml"));
    REQUIRE(b.figure.rows == 1);
    const plot::Axes& ax = b.figure.panel(0, 0);
    CHECK(ax.y.scale == plot::Scale::log);
    CHECK(ax.y.min == 1e-4);
    CHECK(ax.y.max == 10);
    CHECK(artists_of<plot::Line>(ax).empty());                                     // no kernels
    for (const auto* m : artists_of<plot::Markers>(ax)) CHECK(m->color == green);  // no RK4 dots
    CHECK(b.metrics.size() == 2);  // no time row: no ω(t) comparison
    CHECK(ax.title == "<i>C</i>₁ = 2, <i>T</i> = 6");
}

TEST_CASE("spacecraft: the rendered Fig. 2 has its size and the axis colours in every panel",
          "[report][spacecraft]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("fig2-spacecraft"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    for (int c = 0; c < 3; ++c) {
        INFO("column " << c);
        const plot::PixelBox time = plot::pixel_box(layout, std::size_t(c));
        const plot::PixelBox spectrum = plot::pixel_box(layout, std::size_t(3 + c));
        for (plot::Color colour : {red, green, blue})
            CHECK(report::test::count_colour(r, time, colour) > 150);
        CHECK(report::test::count_colour(r, spectrum, red, 0.45) > 1000);
        CHECK(report::test::count_colour(r, spectrum, blue, 0.45) > 1000);
        CHECK(report::test::count_colour(r, spectrum, green) > 40);
    }
}
