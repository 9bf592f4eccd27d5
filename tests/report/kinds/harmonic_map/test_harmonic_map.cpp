// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/harmonic_map.hpp"
#include "figures/figure_checks.hpp"
#include "figures/spacecraft_checks.hpp"

using namespace quartic;
using namespace quartic::report;
using report::test::artists_of;
using report::test::items;
using report::test::member;
using report::test::number;
using report::test::text;

namespace {

const plot::Style paper_style;
const plot::Color odd_sine = paper_style.cycle[2], odd_cosine = paper_style.cycle[0],
                  even_cosine = paper_style.cycle[3];

core::HarmonicMap core_map(const HarmonicMapSpec& spec) {
    return core::harmonic_map(
        spec.family.family(),
        core::linear_grid(spec.family.range.lo, spec.family.range.hi, spec.samples), spec.modes,
        {spec.max_harmonic, spec.threshold});
}

// The crossing rings of a panel (black rings with points; the legend has none).
const plot::Markers* crossing_rings(const plot::Axes& ax) {
    const plot::Markers* found = nullptr;
    for (const auto* m : artists_of<plot::Markers>(ax))
        if (m->shape == plot::MarkerShape::ring) {
            REQUIRE(found == nullptr);
            found = m;
        }
    REQUIRE(found != nullptr);
    return found;
}

// The lines n Ω0 of a panel (not the legend samples or the modes).
std::vector<const plot::Line*> map_lines(const plot::Axes& ax) {
    return report::test::artists_with_role<plot::Line>(ax, "harmonic line");
}

// The paper file's family: a mass 0.2 at distance d on the minor axis of (3, 2, 1), the
// body-frame angular momentum h = (1, 0, 0.5) held: I(d) = (3 + 0.2d², 2 + 0.2d², 1).
report::test::Clock clock_at(double d) {
    const double a = 0.2 * d * d;
    const std::array<double, 3> I{3 + a, 2 + a, 1};
    return report::test::clock_of(I, {1 / I[0], 0, 0.5 / I[2]});
}

// Its separatrix 2 E I2 = L²: with a = 0.2 d², (1/(3 + a) + 1/4)(2 + a) = 5/4, i.e.
// a² + 4a - 1 = 0, a = √5 - 2.
const double separatrix_d = std::sqrt(5 * (std::sqrt(5.0) - 2));

}  // namespace

TEST_CASE("harmonic map: the crossings drawn and listed are core::harmonic_map's",
          "[report][harmonic_map]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("harmonic-map"));
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    const core::HarmonicMap map = core_map(spec);
    const auto& listed = items(member(b.data, "crossings"));
    REQUIRE(map.crossings.size() >= 10);
    REQUIRE(listed.size() == map.crossings.size());
    for (std::size_t i = 0; i < listed.size(); ++i) {
        const core::Crossing& c = map.crossings[i];
        CHECK(number(listed[i], "parameter") == c.parameter);
        CHECK(number(listed[i], "axis") == c.axis);
        CHECK(number(listed[i], "n") == c.n);
        CHECK(number(listed[i], "frequency") == c.frequency);
        CHECK(number(listed[i], "weight") == c.weight);
        CHECK(text(listed[i], "channel") == core::to_string(c.channel));
        CHECK(text(listed[i], "mode") == spec.modes[std::size_t(c.mode)].name);
        // At the crossing the harmonic n of the body's own clock is the mode frequency.
        CHECK(c.n * clock_at(c.parameter).Omega0 == Approx(c.frequency).epsilon(1e-8));
    }
    REQUIRE(b.figure.cols == 3);
    for (int axis = 1; axis <= 3; ++axis) {
        INFO("axis " << axis);
        const plot::Markers* rings = crossing_rings(b.figure.panel(0, axis - 1));
        std::vector<double> x, y;
        for (const core::Crossing& c : map.crossings)
            if (c.axis == axis) {
                x.push_back(c.parameter);
                y.push_back(c.frequency);
            }
        CHECK(!x.empty());
        CHECK(rings->x == x);
        CHECK(rings->y == y);
    }
    REQUIRE(b.metrics.size() == 1);
    CHECK(b.metrics[0].passed());
}

TEST_CASE("harmonic map: the separatrix, where the DC branch changes axis",
          "[report][harmonic_map]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("harmonic-map"));
    const auto& sep = items(member(b.data, "separatrix"));
    REQUIRE(sep.size() == 1);
    CHECK(number(sep[0]) == Approx(separatrix_d).epsilon(1e-13));
    for (const plot::Axes& ax : b.figure.panels) {
        bool marked = false;
        for (const plot::RefLine& r : ax.ref_lines)
            marked |= r.orientation == plot::Orientation::vertical && r.value == number(sep[0]);
        CHECK(marked);
    }
    CHECK(report::test::line_labelled(b.figure.panel(0, 2), "separatrix (DC: axis 1 → 3)") !=
          nullptr);
    const auto& members = items(member(b.data, "members"));
    CHECK(number(members.front(), "dc_axis") == 1);
    CHECK(number(members.back(), "dc_axis") == 3);
}

TEST_CASE("harmonic map: each line is n Ω0 of the body, in its axis's parity channel",
          "[report][harmonic_map]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("harmonic-map"));
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    long checked = 0;
    for (int axis = 1; axis <= 3; ++axis) {
        INFO("axis " << axis);
        const auto lines = map_lines(b.figure.panel(0, axis - 1));
        REQUIRE(lines.size() >= std::size_t(spec.max_harmonic / 2));
        for (const plot::Line* l : lines) {
            const bool sine = l->color == odd_sine, even = l->color == even_cosine;
            REQUIRE((sine || even || l->color == odd_cosine));
            CHECK(sine == (axis == 2));  // eq:proof_space_class: the intermediate axis is class 2
            CHECK(sine == !l->dash.empty());
            for (std::size_t i = 0; i < l->x.size(); ++i) {
                const double p = l->x[i], gap = std::abs(p - separatrix_d);
                if (l->y[i] == 0) {  // the separatrix, where every line ends
                    CHECK(gap < 1e-12);
                    continue;
                }
                if (gap < 1e-3) continue;  // Boost's K(k) at k near 1 is not good enough here
                // The DC (even) branch is axis 1 before the separatrix, axis 3 after it.
                const bool dc_axis = axis == (p < separatrix_d ? 1 : 3);
                CHECK(even == dc_axis);
                const double n = l->y[i] / clock_at(p).Omega0;
                CHECK(std::abs(n - std::round(n)) < 1e-9);
                CHECK(long(std::lround(n)) % 2 == (even ? 0 : 1));
                CHECK(std::lround(n) <= spec.max_harmonic);
                ++checked;
            }
        }
    }
    CHECK(checked > 2500);
}

TEST_CASE("harmonic map: compute gives every line's points as n Ω0 in its parity channel",
          "[report][harmonic_map]") {
    const auto e = report::test::paper_experiment("harmonic-map");
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    const HarmonicMapResult r = compute(e, spec);
    REQUIRE(r.lines.size() == std::size_t(3 * spec.max_harmonic));
    long checked = 0;
    for (int axis = 1; axis <= 3; ++axis)
        for (int n = 1; n <= spec.max_harmonic; ++n)
            for (const HarmonicLinePoint& q :
                 r.lines[std::size_t((axis - 1) * spec.max_harmonic + n - 1)]) {
                INFO("axis " << axis << ", n = " << n << ", p = " << q.p);
                const double gap = std::abs(q.p - separatrix_d);
                if (q.f == 0) {  // the separatrix, where every line ends
                    CHECK(gap < 1e-12);
                    continue;
                }
                if (!std::isfinite(q.f) || gap < 1e-3) continue;  // hidden; Boost's K near k = 1
                CHECK(q.f == Approx(n * clock_at(q.p).Omega0).epsilon(1e-9));
                CHECK((q.channel == core::Channel::odd_sine) == (axis == 2));
                const bool dc_axis = axis == (q.p < separatrix_d ? 1 : 3);
                CHECK((q.channel == core::Channel::even_cosine) == dc_axis);
                CHECK(n % 2 == (dc_axis ? 0 : 1));
                CHECK(r.frequency.hi >= q.f);
                ++checked;
            }
    CHECK(checked > 2500);
    // Each crossing's residual |nΩ0 − mode| / mode, against the clock of its member.
    REQUIRE(r.residuals.size() == r.map.crossings.size());
    REQUIRE_FALSE(r.residuals.empty());
    for (std::size_t i = 0; i < r.residuals.size(); ++i) {
        const core::Crossing& c = r.map.crossings[i];
        const double expected =
            std::abs(c.n * clock_at(c.parameter).Omega0 - c.frequency) / c.frequency;
        INFO("crossing at " << c.parameter << ": " << r.residuals[i] << " vs " << expected);
        CHECK(std::abs(r.residuals[i] - expected) < 1e-10);  // Boost's K(k) against the core's
        CHECK(r.residuals[i] <= r.worst_residual);
        CHECK(r.residuals[i] <= e.figure.tolerance);
    }
}

TEST_CASE("harmonic map: lines below the weight threshold are hidden", "[report][harmonic_map]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("harmonic-map"));
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    const core::MapMember m = core::map_member(spec.family.family(), 0.0, spec.max_harmonic);
    int hidden = 0, shown = 0;
    for (int axis = 1; axis <= 3; ++axis) {
        const auto lines = map_lines(b.figure.panel(0, axis - 1));
        for (int n = 1; n <= spec.max_harmonic; ++n) {
            double weight = 0;
            for (const core::MapLine& l : m.lines)
                if (l.axis == axis && l.n == n) weight = l.weight;
            bool drawn = false;
            for (const plot::Line* l : lines)
                for (std::size_t i = 0; i < l->x.size(); ++i)
                    drawn |= l->x[i] == 0 && std::abs(l->y[i] - n * m.Omega0) < 1e-12;
            INFO("axis " << axis << ", n = " << n << ", weight " << weight / m.largest_weight);
            CHECK(drawn == (weight >= spec.threshold * m.largest_weight));
            (drawn ? shown : hidden) += 1;
        }
    }
    CHECK(shown >= 6);
    CHECK(hidden >= 6);  // the forbidden channel and the weak harmonics
}

TEST_CASE("harmonic map: an energy sweep through E = L²/(2 I2)", "[report][harmonic_map]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(
        report::test::experiment_from_text(dir, "energy", R"yaml(kind: harmonic_map
family: {sweep: energy_ratio, moments: [3, 2, 1], range: [0.8, 1.25]}
samples: 91
max_harmonic: 5
modes:
  - {name: mode, frequency: 0.9}
)yaml"));
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    const core::HarmonicMap map = core_map(spec);
    const auto& sep = items(member(b.data, "separatrix"));
    REQUIRE(sep.size() == 1);
    CHECK(number(sep[0]) == Approx(1).epsilon(1e-12));
    CHECK(items(member(b.data, "crossings")).size() == map.crossings.size());
    CHECK(!map.crossings.empty());
    // No frequency range given: up to the highest line drawn.
    double top = 0;
    for (const core::MapMember& m : map.members)
        for (const core::MapLine& l : m.lines)
            if (l.weight >= spec.threshold * m.largest_weight) top = std::max(top, l.frequency);
    CHECK(*b.figure.panel(0, 0).y.max >= top);
    CHECK(*b.figure.panel(0, 0).y.max <= 1.1 * top);
}

TEST_CASE("harmonic map: the rendered map has its size and every channel's ink",
          "[report][harmonic_map]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("harmonic-map"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    CHECK(report::test::count_colour(r, plot::pixel_box(layout, 1), odd_sine) > 200);
    CHECK(report::test::count_colour(r, plot::pixel_box(layout, 1), odd_cosine) == 0);
    for (std::size_t p : {0u, 2u}) {
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, p), odd_cosine) > 200);
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, p), even_cosine) > 200);
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, p), odd_sine) == 0);
    }
}
