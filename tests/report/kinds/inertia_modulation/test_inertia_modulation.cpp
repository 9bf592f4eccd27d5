// SPDX-License-Identifier: BSD-3-Clause
// kind: inertia_modulation (figures/inertia-modulation.yaml): the JSON's keys, its
// samples' δ recomputed from ω and the moments, T against TorqueFreeBody, the branches
// and flip intervals the three rows are made to show, the checks as metrics (and a step
// too long failing them), and the drawing: three panels a row, the deployments shaded,
// the flips marked, the separatrix and the branch on each side.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/rigid_body.hpp"
#include "figures/figure_checks.hpp"
#include "figures/spacecraft_checks.hpp"

using namespace quartic;
using namespace quartic::report;
using report::test::artists_with_role;
using report::test::items;
using report::test::member;
using report::test::number;
using report::test::text;

namespace {

const report::test::Built& paper() {
    static const report::test::Built built =
        report::test::build(report::test::paper_experiment("inertia-modulation"));
    return built;
}

core::Vec3 vec(const Json& j) {
    const auto& v = items(j);
    return {number(v[0]), number(v[1]), number(v[2])};
}

std::string branch_text(const Json& b) {
    return text(b, "rank") +
           (text(b, "rank") == "separatrix" ? "" : " " + std::to_string(int(number(b, "axis"))));
}

}  // namespace

TEST_CASE("inertia_modulation: the JSON holds samples, segments and the three checks",
          "[report][inertia_modulation]") {
    const auto& [e, b] = paper();
    const auto& rows = items(member(b.data, "rows"));
    REQUIRE(rows.size() == 3);
    for (const Json& r : rows) {
        INFO(text(r, "label"));
        const Json& s = member(r, "samples");
        const auto& t = items(member(s, "t"));
        const auto& w = items(member(s, "omega"));
        const auto& I = items(member(s, "moments"));
        const auto& delta = items(member(s, "delta"));
        const auto& T = items(member(s, "T"));
        REQUIRE(items(member(s, "branch")).size() == t.size());
        REQUIRE(w.size() == t.size());
        for (std::size_t i = 0; i < t.size(); i += 97) {
            // δ = 2 E I_mid / L² − 1 from the sample itself.
            const core::Vec3 wi = vec(w[i]), Ii = vec(I[i]);
            core::Vec3 sorted = Ii;
            std::sort(sorted.begin(), sorted.end());
            double twoE = 0, L2 = 0;
            for (int k = 0; k < 3; ++k) {
                twoE += Ii[k] * wi[k] * wi[k];
                L2 += Ii[k] * Ii[k] * wi[k] * wi[k];
            }
            CHECK(number(delta[i]) == Approx(twoE * sorted[1] / L2 - 1).margin(1e-14));
            CHECK(number(T[i]) == Approx(core::TorqueFreeBody(Ii, wi).T()).epsilon(1e-10));
        }
        CHECK(number(r, "L_drift") <= 1e-10);
        CHECK(number(r, "energy_balance") <= 1e-9);
        CHECK(number(r, "after_error") <= 1e-9);
        for (const Json& g : items(member(r, "segments"))) {
            for (const char* key : {"t0", "t1", "p0", "p1", "flip_interval_rk4"}) number(g, key);
            CHECK(number(g, "flip_interval_rk4") ==
                  Approx(number(g, "flip_interval_exact")).epsilon(1e-9));
        }
    }
    REQUIRE(b.metrics.size() == 9);
    for (const Metric& m : b.metrics) CHECK(m.passed());
}

TEST_CASE("inertia_modulation: the rows show the paper's three claims",
          "[report][inertia_modulation]") {
    const auto& rows = items(member(paper().b.data, "rows"));
    // Row 1: (5, 4, 2) → (5, 5.5, 3.5); the DC term leaves axis 1, now intermediate.
    const Json& s1 = member(rows[0], "samples");
    const core::Vec3 end = vec(items(member(s1, "moments")).back());
    CHECK(end[0] == Approx(5));
    CHECK(end[1] == Approx(5.5));
    CHECK(end[2] == Approx(3.5));
    const Json& g1 = items(member(rows[0], "segments"))[0];
    CHECK(branch_text(member(g1, "branch_before")) == "major 1");
    CHECK(branch_text(member(g1, "branch_after")) == "minor 3");
    // Row 2: across the separatrix, the DC term from axis 3 (minor) to axis 1 (major).
    const Json& g2 = items(member(rows[1], "segments"))[0];
    CHECK(branch_text(member(g2, "branch_before")) == "minor 3");
    CHECK(branch_text(member(g2, "branch_after")) == "major 1");
    CHECK(number(items(member(member(rows[1], "samples"), "delta")).back()) < -0.05);
    // Row 3: the same side, the flip interval doubled.
    const Json& g3 = items(member(rows[2], "segments"))[0];
    CHECK(branch_text(member(g3, "branch_before")) == "major 1");
    CHECK(branch_text(member(g3, "branch_after")) == "major 1");
    const double T0 = number(items(member(member(rows[2], "samples"), "T"))[0]);
    CHECK(number(g3, "flip_interval_exact") / (T0 / 2) == Approx(2).epsilon(0.02));
}

TEST_CASE("inertia_modulation: three panels a row, deployments shaded, flips marked",
          "[report][inertia_modulation]") {
    const auto& [e, b] = paper();
    REQUIRE(b.figure.rows == 3);
    REQUIRE(b.figure.cols == 3);
    for (int i = 0; i < 3; ++i) {
        const plot::Axes& w = b.figure.panel(i, 0);
        const plot::Axes& d = b.figure.panel(i, 1);
        const plot::Axes& p = b.figure.panel(i, 2);
        CHECK(artists_with_role<plot::Line>(w, "omega").size() == 3);
        for (const plot::Axes* ax : {&w, &d, &p})
            CHECK(artists_with_role<plot::Area>(*ax, "deployment").size() == 1);
        const auto flips = artists_with_role<plot::Markers>(w, "flip");
        REQUIRE(flips.size() == 1);
        CHECK(flips[0]->x.size() >= 3);
        REQUIRE(d.ref_lines.size() == 1);
        CHECK(d.ref_lines[0].value == 0);
        CHECK(artists_with_role<plot::Line>(p, "half period after").size() == 1);
        CHECK(p.y.scale == plot::Scale::log);
    }
    // The branch on each side of the separatrix, by body axis and rank.
    std::vector<std::string> notes;
    for (const auto* t : report::test::artists_of<plot::Text>(b.figure.panel(1, 1)))
        notes.push_back(t->markup);
    CHECK(std::count(notes.begin(), notes.end(), "<i>δ</i> &gt; 0: DC on axis 3 (minor)") == 1);
    CHECK(std::count(notes.begin(), notes.end(), "<i>δ</i> &lt; 0: DC on axis 1 (major)") == 1);
}

TEST_CASE("inertia_modulation: a step too long fails the checks", "[report][inertia_modulation]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(
        report::test::experiment_from_text(dir, "coarse", R"yaml(kind: inertia_modulation
dt: 0.1
rows:
  - sweep: tip_masses
    moments: [5, 4, 2]
    axis: 1
    mass: 0.75
    omega: [1, 0.2, 0.25]
    schedule: [{t0: 5, t1: 15, p0: 0, p1: 1}]
    t_end: 60
)yaml"));
    REQUIRE(b.metrics.size() == 3);
    CHECK(std::none_of(b.metrics.begin(), b.metrics.end(),
                       [](const Metric& m) { return m.passed(); }));
}
