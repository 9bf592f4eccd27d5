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

#include <fmt/format.h>

#include "core/attitude.hpp"
#include "core/inertia_modulation.hpp"
#include "core/rigid_body.hpp"
#include "figures/figure_checks.hpp"
#include "figures/spacecraft_checks.hpp"
#include "report/pipeline.hpp"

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
            for (const char* key : {"t0", "t1", "p0", "p1", "flip_amplitude"}) number(g, key);
            // A state that still flips has its interval, RK4 against T/2; one that no
            // longer flips has none.
            if (number(g, "flip_amplitude") < std::sqrt(0.5)) {
                CHECK(std::isnan(number(g, "flip_interval_rk4")));  // null in the file
                CHECK(std::isnan(number(g, "flip_interval_exact")));
                continue;
            }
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
    // ... its flips every T/2 before, and none once it wobbles about axis 1.
    const auto& f2 = items(member(rows[1], "flips"));
    REQUIRE(f2.size() >= 2);
    const double T2 = number(items(member(member(rows[1], "samples"), "T"))[0]);
    for (std::size_t i = 0; i + 1 < f2.size(); ++i)
        CHECK(number(f2[i + 1]) - number(f2[i]) == Approx(T2 / 2).epsilon(1e-3));
    CHECK(number(f2.back()) < number(g2, "t0"));
    CHECK(number(g2, "flip_amplitude") < std::sqrt(0.5));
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
    REQUIRE(b.figure.rows == 6);
    REQUIRE(b.figure.cols == 3);
    for (int i = 0; i < 3; ++i) {
        const plot::Axes& w = b.figure.panel(2 * i, 0);
        const plot::Axes& d = b.figure.panel(2 * i, 1);
        const plot::Axes& p = b.figure.panel(2 * i, 2);
        // The filmstrip under them: a 3D view under each panel.
        for (int c = 0; c < 3; ++c)
            CHECK(
                report::test::artists_of<plot::ImageSource>(b.figure.panel(2 * i + 1, c)).size() ==
                1);
        CHECK(artists_with_role<plot::Line>(w, "omega").size() == 3);
        for (const plot::Axes* ax : {&w, &d, &p})
            CHECK(artists_with_role<plot::Area>(*ax, "deployment").size() == 1);
        const auto flips = artists_with_role<plot::Markers>(w, "flip");
        REQUIRE(flips.size() == 1);
        CHECK(flips[0]->x.size() >= 3);
        REQUIRE(d.ref_lines.size() == 1);
        CHECK(d.ref_lines[0].value == 0);
        // T/2 after the segment where the state still flips (not row 2's wobble).
        CHECK(artists_with_role<plot::Line>(p, "half period after").size() == (i == 1 ? 0 : 1));
        CHECK(p.y.scale == plot::Scale::log);
    }
    // The branch on each side of the separatrix, by body axis and rank.
    std::vector<std::string> notes;
    for (const auto* t : report::test::artists_of<plot::Text>(b.figure.panel(2, 1)))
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

namespace {

std::vector<core::Vec3> vecs(const Json& j) {
    std::vector<core::Vec3> out;
    for (const Json& v : items(j)) out.push_back(vec(v));
    return out;
}

// R of the JSON's quaternion [x, y, z, w].
core::Matrix3 rotation_of(const Json& q) {
    const auto& v = items(q);
    return core::rotation_matrix({number(v[3]), number(v[0]), number(v[1]), number(v[2])});
}

}  // namespace

TEST_CASE("inertia_modulation: R(t) keeps L = |L| e_Z fixed in space while the masses move",
          "[report][inertia_modulation][attitude]") {
    // The law the integrator does not impose: R(t) I(t) ω(t) from the JSON stays |L| e_Z.
    for (const Json& r : items(member(paper().b.data, "rows"))) {
        INFO(text(r, "label"));
        const Json& s = member(r, "samples");
        const auto& q = items(member(s, "quaternion"));
        const std::vector<core::Vec3> w = vecs(member(s, "omega")), I = vecs(member(s, "moments"));
        REQUIRE(q.size() == w.size());
        const double L = std::hypot(I[0][0] * w[0][0], I[0][1] * w[0][1], I[0][2] * w[0][2]);
        double worst = 0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const core::Vec3 Li =
                core::multiply(rotation_of(q[i]),
                               core::Vec3{I[i][0] * w[i][0], I[i][1] * w[i][1], I[i][2] * w[i][2]});
            worst = std::max(worst, std::hypot(Li[0], Li[1], Li[2] - L) / L);
        }
        CHECK(worst <= 1e-10);
    }
}

TEST_CASE("inertia_modulation: R(t) is the exact attitude where the moments are constant",
          "[report][inertia_modulation][attitude]") {
    // Before t0 the body is the torque-free one of the start (core::TorqueFreeAttitude,
    // Landau & Lifshitz §37, whose R(0) the run starts from); after t1 the one started from
    // the state at t1, turned about L (e_Z) onto the RK4 attitude there. The step is half
    // the core's default_rk4_step, which keeps ω within 1e-10 of |ω| over ten periods; the
    // attitude's error follows ω's, so 1e-10 rad over the run (measured: 3e-12).
    for (const Json& r : items(member(paper().b.data, "rows"))) {
        INFO(text(r, "label"));
        const Json& s = member(r, "samples");
        const auto& t = items(member(s, "t"));
        const auto& q = items(member(s, "quaternion"));
        const std::vector<core::Vec3> w = vecs(member(s, "omega")), I = vecs(member(s, "moments"));
        const Json& g = items(member(r, "segments"))[0];
        const double t0 = number(g, "t0"), t1 = number(g, "t1");
        const core::TorqueFreeAttitude before(I[0], w[0]);
        std::size_t k = 0;
        while (number(t[k]) < t1) ++k;
        const core::TorqueFreeAttitude after(I[k], w[k]);
        // The turn about e_Z taking the exact R(0) of `after` onto RK4's R(t1).
        const core::Matrix3 Rk = rotation_of(q[k]), A0 = after.rotation(0);
        core::Matrix3 A0t{};
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) A0t[a][b] = A0[b][a];
        const core::Matrix3 turn = core::multiply(Rk, A0t);
        CHECK(std::abs(turn[2][2] - 1) < 1e-12);  // about Z: both carry L to |L| e_Z
        double worst_before = 0, worst_after = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            const double ti = number(t[i]);
            const core::Matrix3 R = rotation_of(q[i]);
            if (ti <= t0)
                worst_before = std::max(worst_before, core::rotation_angle(before.rotation(ti), R));
            if (i >= k)
                worst_after = std::max(
                    worst_after, core::rotation_angle(
                                     core::multiply(turn, after.rotation(ti - number(t[k]))), R));
        }
        CHECK(worst_before <= 1e-10);
        CHECK(worst_after <= 1e-10);
    }
}

TEST_CASE("inertia_modulation: the animation's frames are the same drawn on one worker or two",
          "[report][inertia_modulation][animation][3d]") {
    report::test::TempDir dir;
    const auto e = report::test::experiment_from_text(dir, "clip", R"yaml(kind: inertia_modulation
samples: 401
filmstrip: false
animation: [gif]
animation_frames: 5
animation_width: 240
animation_height: 160
rows:
  - sweep: rods
    moments: [5, 4, 2]
    axis: 2
    mass: 2.7
    omega: [0.3, 1, 0.55]
    schedule: [{t0: 24, t1: 32, p0: 0, p1: 1}]
    t_end: 60
)yaml");
    const Rendered r = build_experiment(e);
    REQUIRE(r.built.animation);
    const auto one = animation_outputs(r, {}, 1);
    REQUIRE(one.size() == 1);
    CHECK(one[0].name == "clip.gif");
    // each frame drawn and prepared (composited, its palette made) on whichever worker
    for (int workers : {2, 4}) {
        INFO(workers << " workers");
        const auto on = animation_outputs(r, {}, workers);
        REQUIRE(on.size() == 1);
        CHECK(on[0].bytes == one[0].bytes);
    }
    // A frame shows the body in 3D beside ω traced up to its time.
    const plot::Figure f = r.built.animation(2);
    REQUIRE(f.rows == 1);
    REQUIRE(f.cols == 2);
    CHECK(report::test::artists_of<plot::ImageSource>(f.panel(0, 0)).size() == 1);
    // Its time in the ω panel's title, held together by no-break spaces where it wraps.
    CHECK(f.panel(0, 1).title.find("<i>t</i>\u00a0=\u00a0") != std::string::npos);
}

TEST_CASE("inertia_modulation: the caption's numbers are the computed ones",
          "[report][inertia_modulation]") {
    const auto& [e, b] = paper();
    const std::string& caption = e.figure.caption;
    const auto& rows = items(member(b.data, "rows"));
    const auto says = [&](double value, const char* format) {
        const std::string s = fmt::format(fmt::runtime(format), value);
        INFO(s);
        CHECK(caption.find(s) != std::string::npos);
    };
    says(number(items(member(rows[0], "segments"))[0], "flip_interval_rk4"), "every {:.3g}");
    const auto& f2 = items(member(rows[1], "flips"));
    says(number(f2[1]) - number(f2[0]), "every {:.2g} about the minor axis 3");
    says(-number(items(member(member(rows[1], "samples"), "delta")).back()), "δ = −{:.3g}");
    const double amplitude = number(items(member(rows[1], "segments"))[0], "flip_amplitude");
    CHECK(amplitude < 0.64);
    says(0.64, "stays below {:.2f}");
    const Json& g3 = items(member(rows[2], "segments"))[0];
    says(number(items(member(member(rows[2], "samples"), "T"))[0]) / 2, "{:.3g} to");
    says(number(g3, "flip_interval_rk4"), "to {:.4g}");
}
