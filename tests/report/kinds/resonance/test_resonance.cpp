// SPDX-License-Identifier: BSD-3-Clause
// kind: resonance (figures/resonance.yaml): the JSON against the closed forms of
// core/resonance.hpp recomputed here from the body's series, the parity channels of the
// paper (eq:proof_space_class) for the allowed peaks, RK4 against the exact RMS, and the
// drawing: one panel per drive in the column of its axis, marks at every n Ω0 solid or
// faint, the inset, ink in the rendered PNG.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "core/resonance.hpp"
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
        report::test::build(report::test::paper_experiment("resonance"));
    return built;
}

bool flag(const Json& j, std::string_view key) { return std::get<bool>(member(j, key).variant()); }

// The paper's channels of the T = 16 body (C1 > C3): axis 1 even cosine + DC, axes 2 and
// 3 odd; the centrifugal ω3² holds the even harmonics (odd n ± odd m).
bool paper_allows(const std::string& drive, int axis, int n) {
    if (drive == "centrifugal") return n % 2 == 0;
    return (n % 2 == 0) == (axis == 1);
}

}  // namespace

TEST_CASE("resonance: the drives' JSON holds the exact sweep, peaks and RK4",
          "[report][resonance]") {
    const auto& [e, b] = paper();
    const auto& spec = std::get<ResonanceSpec>(e.spec);
    const auto& drives = items(member(b.data, "drives"));
    REQUIRE(drives.size() == 7);
    const core::BodySpectrum body = core::body_series(spec.body.inertia, spec.body.omega0, 1e-16);
    const double Omega0 = 2 * std::numbers::pi / 16;
    for (std::size_t i = 0; i < drives.size(); ++i) {
        const Json& d = drives[i];
        const std::string drive = text(d, "drive");
        const int axis = int(number(items(member(d, "axes"))[0]));
        INFO(drive << " axis " << axis);
        CHECK(number(d, "Omega0") == Approx(Omega0).epsilon(1e-12));
        CHECK(number(d, "zeta") == 0.01);
        const core::FourierCoefficients g = core::drive_series(body, spec.drives[i].load, 1e-16);
        const auto& ws = items(member(member(d, "sweep"), "omega_s"));
        const auto& rms = items(member(member(d, "sweep"), "rms"));
        REQUIRE(ws.size() == rms.size());
        REQUIRE(ws.size() >= 801);
        CHECK(number(ws.front()) == Approx(0.2 * Omega0));
        CHECK(number(ws.back()) == Approx(8 * Omega0));
        for (std::size_t j = 0; j < ws.size(); j += 37)
            CHECK(number(rms[j]) ==
                  Approx(core::steady_state(g, {number(ws[j]), 0.01}).rms()).epsilon(1e-14));
        const auto& peaks = items(member(d, "peaks"));
        REQUIRE(peaks.size() == 8);
        double forbidden = 0, allowed = 1e300;
        for (const Json& p : peaks) {
            const int n = int(number(p, "n"));
            CHECK(number(p, "frequency") == Approx(n * Omega0).epsilon(1e-12));
            CHECK(flag(p, "allowed") == paper_allows(drive, axis, n));
            if (flag(p, "allowed"))
                allowed = std::min(allowed, number(p, "rms"));
            else
                forbidden = std::max(forbidden, number(p, "rms"));
        }
        CHECK(number(d, "forbidden_ratio") == Approx(forbidden / allowed).epsilon(1e-14));
        const auto& rk4 = items(member(d, "rk4"));
        REQUIRE(rk4.size() == 2);  // the strongest allowed peak and rk4: [4.5]
        for (const Json& c : rk4)
            CHECK(std::abs(number(c, "rms_rk4") - number(c, "rms_exact")) <=
                  1e-6 * number(c, "rms_exact"));
    }
    REQUIRE(b.metrics.size() == 7);
    for (const Metric& m : b.metrics) CHECK(m.passed());
}

TEST_CASE("resonance: a forbidden channel of a rate drive shows no peak", "[report][resonance]") {
    // At a forbidden n Ω0 the sweep's RMS is no local maximum: the neighbours within
    // 8 ζ n Ω0 (the grid's refinement about each harmonic) are at least as high on one
    // side. At an allowed one it stands above both ends of that window (the top of the
    // damped peak lies a little off n Ω0).
    const auto& [e, b] = paper();
    for (const Json& d : items(member(b.data, "drives"))) {
        if (text(d, "drive") != "rate") continue;
        const auto& ws = items(member(member(d, "sweep"), "omega_s"));
        const auto& rms = items(member(member(d, "sweep"), "rms"));
        for (const Json& p : items(member(d, "peaks"))) {
            const double w = number(p, "frequency");
            INFO("axis " << number(items(member(d, "axes"))[0]) << ", n = " << number(p, "n"));
            double left = 0, right = 0, at = 0, left_end = 0, right_end = 0;
            for (std::size_t j = 0; j < ws.size(); ++j) {
                const double x = number(ws[j]), r = number(rms[j]);
                if (std::abs(x - w) <= 1e-12 * w) at = r;
                if (x < w && x >= w * (1 - 0.08) * (1 - 1e-12)) {
                    if (left == 0) left_end = r;
                    left = std::max(left, r);
                }
                if (x > w && x <= w * (1 + 0.08) * (1 + 1e-12)) {
                    right = std::max(right, r);
                    right_end = r;
                }
            }
            REQUIRE(at > 0);
            if (flag(p, "allowed"))
                CHECK(at > std::max(left_end, right_end));
            else
                CHECK(at <= std::max(left, right));
        }
    }
}

TEST_CASE("resonance: one panel per drive, marks at n Ω0, an inset at the strongest peak",
          "[report][resonance]") {
    const auto& [e, b] = paper();
    const auto& spec = std::get<ResonanceSpec>(e.spec);
    REQUIRE(b.figure.rows == 3);
    REQUIRE(b.figure.cols == 3);
    for (std::size_t i = 0; i < spec.drives.size(); ++i) {
        const ResonanceDrive& d = spec.drives[i];
        const int row = d.load.drive == core::Drive::rate           ? 0
                        : d.load.drive == core::Drive::acceleration ? 1
                                                                    : 2;
        const int col = row == 2 ? 0 : d.load.axes[0] - 1;
        const plot::Axes& ax = b.figure.panel(row, col);
        INFO(ax.title);
        CHECK(ax.y.scale == plot::Scale::log);
        if (row < 2) {
            const char* channel[] = {"even cosine + DC", "odd sine", "odd cosine"};
            CHECK(ax.title.find(channel[d.load.axes[0] - 1]) != std::string::npos);
        } else {
            CHECK(ax.title.find("odd cosine × odd cosine → even cosine + DC") != std::string::npos);
        }
        const auto allowed = artists_with_role<plot::Line>(ax, "allowed harmonic");
        const auto absent = artists_with_role<plot::Line>(ax, "absent harmonic");
        CHECK(allowed.size() + absent.size() == 8);
        for (const plot::Line* l : absent) CHECK(l->alpha < 0.5);
        for (const plot::Line* l : allowed) CHECK(l->alpha > 0.5);
        CHECK(artists_with_role<plot::Line>(ax, "exact RMS").size() == 1);
        CHECK(artists_with_role<plot::Markers>(ax, "RK4 RMS").front()->x.size() == 2);
        REQUIRE(ax.insets.size() == 1);
        const plot::Axes& in = ax.insets[0].axes;
        REQUIRE(report::test::artists_of<plot::Line>(in).size() == 1);
        REQUIRE(report::test::artists_of<plot::Markers>(in).size() == 1);
        const plot::Line& exact = *report::test::artists_of<plot::Line>(in)[0];
        const plot::Markers& rk4 = *report::test::artists_of<plot::Markers>(in)[0];
        double top = 0, worst = 0;
        for (std::size_t j = 0; j < exact.y.size(); ++j) {
            top = std::max(top, std::abs(exact.y[j]));
            worst = std::max(worst, std::abs(exact.y[j] - rk4.y[j]));
        }
        CHECK(worst <= 1e-5 * top);
    }
    // The free cell of the centrifugal row holds the legend.
    CHECK(b.figure.panel(2, 1).visible);
    CHECK(!b.figure.panel(2, 1).decorations);
    CHECK(!b.figure.panel(2, 2).visible);
}

TEST_CASE("resonance: the rendered figure has its size and ink", "[report][resonance]") {
    const auto& [e, b] = paper();
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    for (std::size_t p = 0; p < 7; ++p) {
        INFO("panel " << p);
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, p), b.figure.style.cycle[0]) >
              300);
        REQUIRE(layout.panels[p].insets.size() == 1);
        CHECK(layout.panels[p].insets[0].box.w > 40);
    }
}

TEST_CASE("resonance: a truncated series fails its comparison with RK4", "[report][resonance]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(
        report::test::experiment_from_text(dir, "truncated", R"yaml(kind: resonance
tolerance: 1e-6
body: {C1: 1, T: 16}
series_tolerance: 1e-3
range: [0.2, 14]
rk4: [13]
drives:
  - {drive: rate, axes: [2]}
)yaml"));
    REQUIRE(b.metrics.size() == 1);
    CHECK(!b.metrics[0].passed());
}
