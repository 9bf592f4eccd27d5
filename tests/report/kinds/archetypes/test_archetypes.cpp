// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "figures/figure_checks.hpp"
#include "plot/layout.hpp"
#include "plot/layout_check.hpp"
#include "plot/style.hpp"

using namespace quartic;
using namespace quartic::report;
using quartic::report::test::artists_of;
using quartic::report::test::minus;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Section 2 of the paper (and docs/design.md §2): the bound archetypes and their energies of
// oscillatory motion, lowest < ε < highest; the separatrix energies.
struct Expected {
    bool bound;
    double lowest, highest;
    std::optional<double> separatrix;
};
const std::map<std::pair<int, int>, Expected> expected = {
    {{+1, +1}, {true, 0, inf, {}}},
    {{+1, -1}, {true, -0.5, inf, 0.0}},  // the double-well floor V(±1) = -1/2
    {{+1, 0}, {true, 0, inf, {}}},
    {{-1, +1}, {true, 0, 0.5, 0.5}},  // up to the barrier tops V(±1) = 1/2
    {{-1, -1}, {false, 0, 0, {}}},
    {{-1, 0}, {false, 0, 0, {}}},
    {{0, +1}, {true, 0, inf, {}}},
    {{0, -1}, {false, 0, 0, {}}},
    {{0, 0}, {false, 0, 0, {}}},
};

// Fig. 1's layout: rows σ = +1, −1, 0; columns γ = +1, −1, 0.
constexpr int order[3] = {+1, -1, 0};

std::string sign(int s) { return s > 0 ? "+1" : s < 0 ? minus + "1" : "0"; }

report::test::Built paper_figure() {
    return report::test::build(report::test::paper_experiment("fig1-archetypes"));
}

// The segment at q = 0 spanning the oscillation energies (nullptr if none).
const plot::Line* dashed_line(const plot::Axes& ax) {
    const auto lines = report::test::artists_with_role<plot::Line>(ax, "oscillation energies");
    return lines.empty() ? nullptr : lines.front();
}

}  // namespace

TEST_CASE("archetypes: the 3 x 3 grid in the order of Fig. 1, titled with real minus signs",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    REQUIRE(b.figure.rows == 3);
    REQUIRE(b.figure.cols == 3);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const plot::Axes& ax = b.figure.panel(r, c);
            CHECK(ax.title == fmt::format("({}, {})", sign(order[r]), sign(order[c])));
            CHECK(ax.title.find('-') == std::string::npos);
            CHECK(ax.visible);
        }
    CHECK(b.metrics.empty());
}

TEST_CASE("archetypes: compute gives V(q) = σq⁴/2 + γq² over q_range for every archetype",
          "[report][archetypes]") {
    const auto e = report::test::paper_experiment("fig1-archetypes");
    const auto& spec = std::get<ArchetypesSpec>(e.spec);
    const ArchetypesResult r = compute(e, spec);
    REQUIRE(r.q.size() == std::size_t(spec.samples));
    CHECK(r.q.front() == spec.q_range.lo);
    CHECK(r.q.back() == spec.q_range.hi);
    REQUIRE(r.archetypes.size() == 9);
    for (int p = 0; p < 9; ++p) {
        const ArchetypeFacts& f = r.archetypes[std::size_t(p)];
        const int s = order[p / 3], g = order[p % 3];
        INFO("(" << s << ", " << g << ")");
        CHECK(f.archetype.sigma == s);
        CHECK(f.archetype.gamma == g);
        REQUIRE(f.potential.size() == r.q.size());
        for (std::size_t i = 0; i < r.q.size(); ++i) {
            const double q = r.q[i];
            CHECK(f.potential[i] == Approx(s * q * q * q * q / 2 + g * q * q).margin(1e-15));
        }
        const Expected& x = expected.at({s, g});
        CHECK(f.bound == x.bound);
        if (x.bound) {
            CHECK(f.lowest == x.lowest);
            CHECK(f.highest == x.highest);
        }
        CHECK(f.separatrix == x.separatrix);
    }
}

TEST_CASE("archetypes: each panel draws its V(q), a zero-energy line, fixed ranges",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    const auto& spec = std::get<ArchetypesSpec>(e.spec);
    const ArchetypesResult r = compute(e, spec);
    for (int p = 0; p < 9; ++p) {
        const plot::Axes& ax = b.figure.panel(p / 3, p % 3);
        INFO(ax.title);
        const auto solid = report::test::artists_with_role<plot::Line>(ax, "potential");
        REQUIRE(solid.size() == 1);
        CHECK(solid.front()->x == r.q);
        CHECK(solid.front()->y == r.archetypes[std::size_t(p)].potential);
        const bool zero_line =
            std::any_of(ax.ref_lines.begin(), ax.ref_lines.end(), [](const plot::RefLine& l) {
                return l.orientation == plot::Orientation::horizontal && l.value == 0;
            });
        CHECK(zero_line);
        CHECK(ax.x.min == spec.q_range.lo);
        CHECK(ax.x.max == spec.q_range.hi);
        CHECK(ax.y.min == spec.v_range.lo);
        CHECK(ax.y.max == spec.v_range.hi);
    }
}

TEST_CASE(
    "archetypes: exactly the bound archetypes have a well, between V and the top of their energies",
    "[report][archetypes]") {
    const auto e = report::test::paper_experiment("fig1-archetypes");
    const auto& spec = std::get<ArchetypesSpec>(e.spec);
    const ArchetypesResult r = compute(e, spec);
    int shaded = 0;
    for (int p = 0; p < 9; ++p) {
        const ArchetypeFacts& f = r.archetypes[std::size_t(p)];
        const int s = order[p / 3], g = order[p % 3];
        const Expected& x = expected.at({s, g});
        INFO("(" << s << ", " << g << ")");
        CHECK(f.well_q.empty() == !x.bound);
        if (!x.bound) continue;
        ++shaded;
        const double top = std::min(x.highest, spec.v_range.hi);
        CHECK(f.well_top == top);
        REQUIRE(f.well_v.size() == f.well_q.size());
        for (std::size_t i = 0; i < f.well_q.size(); ++i) {
            const double q = f.well_q[i];
            const double V = s * q * q * q * q / 2 + g * q * q;
            CHECK(f.well_v[i] == Approx(std::min(V, top)).margin(1e-15));
        }
        if (s < 0) {  // (-1,+1): only the pocket between the barrier tops at q = ±1
            CHECK(f.well_q.front() == Approx(-1));
            CHECK(f.well_q.back() == Approx(1));
        } else {
            CHECK(f.well_q.front() == spec.q_range.lo);
            CHECK(f.well_q.back() == spec.q_range.hi);
        }
    }
    CHECK(shaded == 5);
    // Drawn as one area in exactly those panels.
    const auto [e2, b] = paper_figure();
    for (int p = 0; p < 9; ++p) {
        const ArchetypeFacts& f = r.archetypes[std::size_t(p)];
        const auto areas = artists_of<plot::Area>(b.figure.panel(p / 3, p % 3));
        REQUIRE(areas.size() == (f.bound ? 1u : 0u));
        if (f.bound) CHECK(areas.front()->y == f.well_v);
    }
}

TEST_CASE("archetypes: the dashed segment at q = 0 spans the oscillation energies",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    const auto& spec = std::get<ArchetypesSpec>(e.spec);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const plot::Axes& ax = b.figure.panel(r, c);
            const Expected& x = expected.at({order[r], order[c]});
            INFO(ax.title);
            const plot::Line* d = dashed_line(ax);
            if (!x.bound) {
                CHECK(d == nullptr);
                continue;
            }
            REQUIRE(d != nullptr);
            REQUIRE(d->x.size() == 2);
            CHECK(d->x[0] == 0);
            CHECK(d->x[1] == 0);
            CHECK(d->y[0] == Approx(std::max(x.lowest, spec.v_range.lo)).margin(1e-15));
            CHECK(d->y[1] == std::min(x.highest, spec.v_range.hi));
        }
    // Spelled out for the two with a separatrix.
    const plot::Line* well = dashed_line(b.figure.panel(0, 1));  // (+1,-1)
    CHECK(well->y[0] == -0.5);
    CHECK(well->y[1] == spec.v_range.hi);
    const plot::Line* pocket = dashed_line(b.figure.panel(1, 0));  // (-1,+1)
    CHECK(pocket->y[0] == 0);
    CHECK(pocket->y[1] == 0.5);
}

TEST_CASE("archetypes: separatrix energies marked and labelled at the barrier tops",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const plot::Axes& ax = b.figure.panel(r, c);
            const Expected& x = expected.at({order[r], order[c]});
            INFO(ax.title);
            const auto texts = artists_of<plot::Text>(ax);
            const auto marks = artists_of<plot::Markers>(ax);
            if (!x.separatrix) {
                CHECK(texts.empty());
                CHECK(marks.empty());
                continue;
            }
            REQUIRE(texts.size() == 1);
            CHECK(texts.front()->markup.find("separatrix") != std::string::npos);
            CHECK(texts.front()->markup.find("<i>ε</i>") != std::string::npos);
            CHECK(texts.front()->markup.find(*x.separatrix == 0 ? "= 0" : "= ½") !=
                  std::string::npos);
            REQUIRE(marks.size() == 1);
            for (std::size_t i = 0; i < marks.front()->x.size(); ++i) {
                const double q = marks.front()->x[i];
                const double V = order[r] * q * q * q * q / 2 + order[c] * q * q;
                CHECK(marks.front()->y[i] == *x.separatrix);
                CHECK(V == Approx(*x.separatrix).margin(1e-15));  // on the potential: a barrier top
            }
            CHECK(marks.front()->x.size() == (order[r] > 0 ? 1u : 2u));
        }
}

TEST_CASE("archetypes: ticks ±1, ±1/2 and 0 on the outer panels, one legend",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    CHECK(b.figure.share_x);
    CHECK(b.figure.share_y);
    const plot::Axes& corner = b.figure.panel(2, 0);
    CHECK(corner.x.ticks == std::vector<double>{-1, -0.5, 0, 0.5, 1});
    CHECK(corner.x.tick_labels ==
          std::vector<std::string>{minus + "1", minus + "½", "0", "+½", "+1"});
    CHECK(corner.y.ticks == std::vector<double>{-1, -0.5, 0, 0.5, 1});
    CHECK(corner.y.tick_labels ==
          std::vector<std::string>{minus + "1", minus + "½", "0", "+½", "+1"});
    // Only the bottom row and left column label (matplotlib's label_outer).
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    for (int p = 0; p < 9; ++p) {
        const bool bottom = p / 3 == 2, left = p % 3 == 0;
        CHECK(layout.panels[std::size_t(p)].x.tick_labels_shown == bottom);
        CHECK(layout.panels[std::size_t(p)].y.tick_labels_shown == left);
    }
    int legends = 0;
    for (const auto& ax : b.figure.panels) legends += ax.legend.show;
    CHECK(legends == 1);
    const auto entries = plot::legend_entries(corner);
    REQUIRE(entries.size() == 2);
    CHECK(entries[0].label == "potential well");
    CHECK(entries[1].label == "oscillation energies");
}

TEST_CASE("archetypes: the JSON lists each archetype's bound state and energies",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    const Json* all = b.data.find("archetypes");
    REQUIRE(all != nullptr);
    const auto& items = std::get<Json::Array>(all->variant());
    REQUIRE(items.size() == 9);
    for (const Json& item : items) {
        const int s = int(std::get<std::int64_t>(item.find("sigma")->variant()));
        const int g = int(std::get<std::int64_t>(item.find("gamma")->variant()));
        const Expected& x = expected.at({s, g});
        INFO("(" << s << ", " << g << ")");
        CHECK(std::get<bool>(item.find("bound")->variant()) == x.bound);
        const Json* range = item.find("oscillation_energy");
        REQUIRE(range != nullptr);
        if (!x.bound) {
            CHECK(range->is_null());
        } else {
            CHECK(std::get<double>(range->find("min")->variant()) == x.lowest);
            CHECK(std::get<double>(range->find("max")->variant()) == x.highest);
        }
        const auto& seps = std::get<Json::Array>(item.find("separatrix_energies")->variant());
        CHECK(seps.size() == (x.separatrix ? 1u : 0u));
        if (x.separatrix) CHECK(std::get<double>(seps.front().variant()) == *x.separatrix);
    }
}

TEST_CASE(
    "archetypes: the PNG has the experiment's size, every panel its curve, only bound ones shade",
    "[report][archetypes][raster]") {
    const auto [e, b] = paper_figure();
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::Style& st = b.figure.style;
    report::test::check_ink(b.figure, r, st.cycle[0], 100);  // V(q)
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    for (int p = 0; p < 9; ++p) {
        const Expected& x = expected.at({order[p / 3], order[p % 3]});
        const long shade = report::test::count_colour(r, plot::pixel_box(layout, std::size_t(p)),
                                                      st.cycle[2], st.lines.area_alpha, 12);
        INFO(b.figure.panels[std::size_t(p)].title << ": " << shade << " shaded pixels");
        if (x.bound)
            CHECK(shade > 2000);
        else
            CHECK(shade == 0);
    }
}

TEST_CASE("archetypes: Fig. 1 passes the layout check (no label struck through by its line)",
          "[report][archetypes]") {
    const auto [e, b] = paper_figure();
    std::vector<std::string> faults;
    for (const plot::LayoutWarning& w :
         plot::check_layout(b.figure, plot::compute_layout(b.figure)))
        faults.push_back(w.message());
    CHECK(faults.empty());
    // The (−1, +1) label stands above its barrier tops, clear of the dashed segment below.
    const auto texts = artists_of<plot::Text>(b.figure.panel(1, 0));
    REQUIRE(texts.size() == 1);
    CHECK(texts.front()->y > 0.5);
    CHECK(texts.front()->valign == plot::VAlign::bottom);
}
