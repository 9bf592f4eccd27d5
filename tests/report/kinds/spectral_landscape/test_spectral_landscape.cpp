// SPDX-License-Identifier: BSD-3-Clause
// kind spectral_landscape: the ridges against the Fourier series of the Jacobi functions
// (DLMF 22.11.2 for cn above the (+1, −1) barrier, 22.11.3 for dn inside a well) with K
// and K' from Boost's ellint_1, the kernel surface through every stick's top, the comb
// spacing, the tick labels at the camera's projection of their anchors and clear of each
// other in the laid-out figure, and reruns byte for byte.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_rf.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "figures/figure_checks.hpp"
#include "figures/view_checks.hpp"
#include "plot/layout.hpp"
#include "plot/render.hpp"
#include "render3d/camera.hpp"
#include "report/figures/view3d.hpp"
#include "report/json.hpp"
#include "figures/spacecraft_checks.hpp"

using namespace quartic;
using namespace quartic::report;
using boost::math::ellint_rf;
using report::test::artists_of;
using report::test::items;
using report::test::member;
using report::test::number;
using report::test::text;

namespace {

const std::string yaml = R"yaml(kind: spectral_landscape
sigma: 1
gamma: -1
distance_range: [1e-6, 0.3]
ridges: 5
frequency_max: 8
weight_floor: 1e-8
)yaml";

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST_CASE("spectral_landscape: ridges are the Jacobi functions' Fourier coefficients",
          "[report][spectral_landscape]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "l", yaml));
    const auto& panels = items(member(b.data, "panels"));
    REQUIRE(panels.size() == 2);
    CHECK(text(panels[0], "side") == "trapped");
    CHECK(text(panels[1], "side") == "crossing");
    for (const Json& panel : panels) {
        const bool trapped = text(panel, "side") == "trapped";
        const auto& ridges = items(member(panel, "ridges"));
        REQUIRE(ridges.size() == 5);
        double previous_Omega0 = 0;
        for (const Json& r : ridges) {
            const double d = number(r, "distance"), eps = trapped ? -d : d;
            INFO((trapped ? "trapped" : "crossing") << ", distance " << d);
            CHECK(number(r, "epsilon") == eps);
            // eq:roots_backbone for (+1, −1): A1,2 = 1 ± sqrt(1 + 2ε), ζ = 1, with
            // A2 = −2ε/(1 + s) (no cancellation beside ε = 0)
            const double s = std::sqrt(1 + 2 * eps), A1 = 1 + s, A2 = -2 * eps / (1 + s);
            const double OmegaL = std::sqrt(2 * s), k = std::sqrt(A1 / (2 * s));
            // the modulus m of dn (trapped: m² = 2s/A1 = 1/k²) or cn (crossing: m = k),
            // m² and m'² each from its own numerator; K = R_F(0, m'², 1), K' = R_F(0, m², 1)
            // (DLMF 19.25.1)
            const double m2 = trapped ? 2 * s / A1 : A1 / (2 * s);
            const double mp2 = trapped ? A2 / A1 : -A2 / (2 * s);
            const double K = ellint_rf(0.0, mp2, 1.0), Kp = ellint_rf(0.0, m2, 1.0);
            const double m = std::sqrt(m2);
            const double q = std::exp(-std::numbers::pi * Kp / K);
            // T = 4 Re K(k)/Ω_L, Re K(k) = K(1/k)/k for k > 1
            const double T = trapped ? 4 * K / (k * OmegaL) : 4 * K / OmegaL;
            const double Omega0 = 2 * std::numbers::pi / T;
            CHECK(rel(number(r, "Omega0"), Omega0) < 1e-13);
            if (!trapped) CHECK(rel(number(r, "kappa"), Kp) < 1e-13);  // κ = K'(k)
            // towards the separatrix (the first ridges) the comb tightens
            CHECK(number(r, "Omega0") > previous_Omega0);
            previous_Omega0 = number(r, "Omega0");
            const auto& w = items(member(r, "weights"));
            REQUIRE(w.size() >= 2);
            for (std::size_t i = 0; i < w.size(); ++i) {
                const int n = int(number(w[i], "n"));
                INFO("n = " << n);
                double ref;
                if (trapped) {
                    // x = sqrt(A1) dn(sqrt(A1) t, 1/k): DC sqrt(A1) π/(2K), then
                    // sqrt(A1) (2π/K) q^j/(1 + q^2j) at j π sqrt(A1)/K = 2j Ω0
                    CHECK(n % 2 == 0);
                    const int j = n / 2;
                    ref = j == 0 ? std::sqrt(A1) * std::numbers::pi / K  // c0 = 2 DC
                                 : std::sqrt(A1) * 2 * std::numbers::pi / K * std::pow(q, j) /
                                       (1 + std::pow(q, 2 * j));
                } else {
                    // x = sqrt(A1) cn(Ω_L t, k): sqrt(A1) 2π/(kK) q^(n/2)/(1 + q^n), n odd
                    CHECK(n % 2 == 1);
                    ref = std::sqrt(A1) * 2 * std::numbers::pi / (m * K) * std::pow(q, n / 2.0) /
                          (1 + std::pow(q, n));
                }
                CHECK(rel(number(w[i], "weight"), ref) < 1e-11);
                // the sticks sit at n Ω0, the comb spacing 2 Ω0
                if (n == 0)
                    CHECK(number(w[i], "frequency") == 0);
                else
                    CHECK(rel(number(w[i], "frequency"), n * Omega0) < 1e-13);
                if (i > 0)
                    CHECK(rel(number(w[i], "frequency") - number(w[i - 1], "frequency"),
                              2 * Omega0) < 1e-12);
                // the surface: the kernel 2Ω0/(ζ cosh(κΩ/Ω_L)) through the stick's top
                CHECK(rel(number(w[i], "envelope"), number(w[i], "weight")) < 1e-12);
                if (!trapped)
                    CHECK(rel(number(w[i], "envelope"),
                              2 * Omega0 / std::cosh(Kp * n * Omega0 / OmegaL)) < 1e-12);
            }
        }
    }
}

TEST_CASE("spectral_landscape: tick labels at the camera's projection of their anchors",
          "[report][spectral_landscape]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "l", yaml));
    const auto& panels = items(member(b.data, "panels"));
    for (std::size_t p = 0; p < panels.size(); ++p) {
        INFO("panel " << p);
        const Json& cam = member(panels[p], "camera");
        // ticks of three axes and their titles
        CHECK(report::test::check_view_labels(b.figure, p, report::test::camera_of(cam),
                                              number(cam, "aspect"),
                                              member(panels[p], "labels")) >= 12);
    }
}

TEST_CASE("spectral_landscape: the same experiment gives the same bytes twice",
          "[report][spectral_landscape][3d]") {
    report::test::TempDir dir;
    report::test::check_rebuilt_bytes(report::test::experiment_from_text(dir, "l", yaml));
}

TEST_CASE("spectral_landscape: a body's axis, its ridges the Jacobi series in units of ω",
          "[report][spectral_landscape]") {
    // C1 = 1 > C3 = 1 − δ: y1 = dn(t, k), y2 = √C3 sn(t, k), k² = C3 (eq:asym_euler,
    // y = s ω); dn and sn by DLMF 22.11.3 and 22.11.1 with K = R_F(0, k'², 1),
    // K' = R_F(0, k², 1)
    report::test::TempDir dir;
    const double s1 = 1, s2 = 0.5;  // |scalings| of (8, 5, 3): y = (ω1, −ω2/2, ω3/2)
    for (int axis : {1, 2}) {
        INFO("axis " << axis);
        const auto [e, b] = report::test::build(report::test::experiment_from_text(
            dir, "b",
            fmt::format("kind: spectral_landscape\naxis: {}\nmoments: [8, 5, 3]\n"
                        "sides: [trapped]\ndistance_range: [1e-6, 0.3]\nridges: 4\n",
                        axis)));
        const auto& panels = items(member(b.data, "panels"));
        REQUIRE(panels.size() == 1);
        for (const Json& r : items(member(panels[0], "ridges"))) {
            const double d = number(r, "distance");
            INFO("delta " << d);
            CHECK(number(r, "C1") == 1);
            CHECK(number(r, "C3") == 1 - d);
            // The body starts at y3 = r = √C3 rounded (the scalings of (8, 5, 3) are exact),
            // so its C3 is r² exactly: k'² = 1 − r² by one fma.
            const double r3 = std::sqrt(number(r, "C3")), kp2 = -std::fma(r3, r3, -1.0);
            const double K = ellint_rf(0.0, kp2, 1.0), Kp = ellint_rf(0.0, 1 - kp2, 1.0);
            const double q = std::exp(-std::numbers::pi * Kp / K);
            const double Omega0 = std::numbers::pi / (2 * K);  // 2π/T, T = 4K/√C1
            CHECK(rel(number(r, "Omega0"), Omega0) < 1e-13);
            const auto& w = items(member(r, "weights"));
            REQUIRE(w.size() >= 2);
            for (const Json& l : w) {
                const int n = int(number(l, "n"));
                INFO("n = " << n);
                double ref;
                if (axis == 1) {
                    REQUIRE(n % 2 == 0);
                    const int j = n / 2;
                    ref = (j == 0 ? std::numbers::pi / K
                                  : 2 * std::numbers::pi / K * std::pow(q, j) /
                                        (1 + std::pow(q, 2 * j))) /
                          s1;
                } else {
                    REQUIRE(n % 2 == 1);
                    ref =
                        2 * std::numbers::pi / K * std::pow(q, n / 2.0) / (1 - std::pow(q, n)) / s2;
                }
                CHECK(rel(number(l, "weight"), ref) < 1e-11);
                CHECK(rel(number(l, "envelope"), number(l, "weight")) < 1e-12);
                if (n > 0) CHECK(rel(number(l, "frequency"), n * Omega0) < 1e-13);
            }
        }
    }
}

TEST_CASE(
    "spectral_landscape: the result: ridges on the log grid, the weight axis, the kernel "
    "surface through the ridges, and the data made from it",
    "[report][spectral_landscape]") {
    report::test::TempDir dir;
    const Experiment e = report::test::experiment_from_text(dir, "l", yaml);
    const auto& spec = std::get<SpectralLandscapeSpec>(e.spec);
    SpectralLandscapeResult r = compute(e, spec);
    CHECK(r.separatrix_energy == 0);  // (+1, −1): the barrier top V(0) = 0
    REQUIRE(r.panels.size() == 2);
    CHECK(r.panels[0].side == LandscapeSide::trapped);
    CHECK(r.panels[1].side == LandscapeSide::crossing);
    double largest = 0;
    for (const LandscapePanel& panel : r.panels) {
        const bool trapped = panel.side == LandscapeSide::trapped;
        INFO((trapped ? "trapped" : "crossing"));
        // 5 ridges from 1e-6 to 0.3, a constant ratio (0.3e6)^(1/4) apart
        REQUIRE(panel.ridges.size() == 5);
        CHECK(panel.ridges.front().distance == 1e-6);
        CHECK(panel.ridges.back().distance == 0.3);
        for (std::size_t k = 1; k < 5; ++k)
            CHECK(rel(panel.ridges[k].distance / panel.ridges[k - 1].distance,
                      std::pow(0.3e6, 0.25)) < 1e-13);
        // the surface: 4 distances per ridge spacing by 97 frequencies from 0 to 8, its rows
        // 0, 4, 8, ... at the ridges
        REQUIRE(panel.surface_distances.size() == 17);
        REQUIRE(panel.surface_frequencies.size() == 97);
        CHECK(panel.surface_frequencies.front() == 0);
        CHECK(panel.surface_frequencies.back() == 8);
        REQUIRE(panel.surface.size() == 17);
        for (std::size_t k = 0; k < 5; ++k) {
            const LandscapeRidge& ridge = panel.ridges[k];
            CHECK(rel(panel.surface_distances[4 * k], ridge.distance) < 1e-15);
            REQUIRE(panel.surface[4 * k].size() == 97);
            // the kernel at Ω = 0: 2 Ω0/ζ (ζ = 1 for (+1, −1)); trapped, the DC stick's top
            CHECK(rel(panel.surface[4 * k][0], 2 * ridge.p.Omega0) < 1e-12);
            if (trapped) {
                REQUIRE(ridge.lines.front().n == 0);
                CHECK(rel(panel.surface[4 * k][0], ridge.lines.front().envelope) < 1e-12);
            }
            CHECK(ridge.energy == (trapped ? -ridge.distance : ridge.distance));
            for (const LandscapeLine& l : ridge.lines) largest = std::max(largest, l.weight);
        }
    }
    // the weight axis from the floor 1e-8 to the largest weight's decade
    CHECK(r.weight_log_lo == -8);
    CHECK(std::pow(10.0, r.weight_log_hi) >= largest);
    CHECK(std::pow(10.0, r.weight_log_hi - 1) < largest);
    const plot::Style style;
    lay_out(e, spec, r, style);
    REQUIRE(r.labels.size() == 2);
    CHECK_FALSE(r.axis_segments.empty());
    const Json data = figure_data(e, spec, r);
    const auto& panels = items(member(data, "panels"));
    REQUIRE(panels.size() == 2);
    const plot::Figure fig = draw(e, spec, r, style);
    for (std::size_t p = 0; p < 2; ++p) {
        INFO("panel " << p);
        const auto& ridges = items(member(panels[p], "ridges"));
        REQUIRE(ridges.size() == r.panels[p].ridges.size());
        for (std::size_t k = 0; k < ridges.size(); ++k)
            CHECK(number(ridges[k], "Omega0") == r.panels[p].ridges[k].p.Omega0);
        const auto& labels = items(member(panels[p], "labels"));
        REQUIRE(labels.size() == r.labels[p].size());
        for (std::size_t k = 0; k < labels.size(); ++k) {
            CHECK(text(labels[k], "markup") == r.labels[p][k].markup);
            CHECK(number(labels[k], "x") == r.labels[p][k].x);
            CHECK(number(labels[k], "y") == r.labels[p][k].y);
        }
        CHECK(report::test::check_view_labels(fig, p, r.camera, 1.45,
                                              member(panels[p], "labels")) == r.labels[p].size());
    }
}

TEST_CASE("spectral_landscape: what is drawn fills each panel of the paper's figure, inside it",
          "[report][spectral_landscape][3d]") {
    // The ink of the rendered view (the floor, the axes, every ridge and the surface) and
    // the boxes of the labels over it: together across most of the panel and up most of
    // it, no ink on its border, no label leaving it.
    const auto [e, b] = report::test::build(report::test::paper_experiment("spectral-landscape"));
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    const auto& panels = items(member(b.data, "panels"));
    REQUIRE(panels.size() == 2);
    for (std::size_t p = 0; p < panels.size(); ++p) {
        INFO("panel " << p);
        const plot::Axes& ax = b.figure.panels.at(p);
        const double aspect = number(member(panels[p], "camera"), "aspect");
        const int H = 400, W = int(std::lround(H * aspect));
        const auto sources = artists_of<plot::ImageSource>(ax);
        REQUIRE(sources.size() == 1);
        const plot::Raster r = sources[0]->render(W, H);
        double x0 = 1, x1 = 0, y0 = 1, y1 = 0;
        bool on_border = false;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                if ((r.at(x, y) >> 24) != 0) {
                    on_border = on_border || x == 0 || y == 0 || x == W - 1 || y == H - 1;
                    x0 = std::min(x0, double(x) / W);
                    x1 = std::max(x1, double(x + 1) / W);
                    y0 = std::min(y0, 1 - double(y + 1) / H);  // axes fractions, y up
                    y1 = std::max(y1, 1 - double(y) / H);
                }
        CHECK_FALSE(on_border);
        for (const Json& l : items(member(panels[p], "labels"))) {
            INFO(text(l, "markup"));
            detail::AnchoredLabel a;
            a.chars = int(number(l, "chars"));
            const detail::LabelBox box =
                detail::label_box(a, number(l, "x"), number(l, "y"), aspect, layout.panels[p].box.h,
                                  plot::Style{}.font.annotation);
            CHECK(box.x0 >= 0);
            CHECK(box.x1 <= 1);
            CHECK(box.y0 >= 0);
            CHECK(box.y1 <= 1);
            x0 = std::min(x0, box.x0);
            x1 = std::max(x1, box.x1);
            y0 = std::min(y0, box.y0);
            y1 = std::max(y1, box.y1);
        }
        CHECK(x1 - x0 >= 0.9);
        CHECK(y1 - y0 >= 0.8);  // 0.71 with the camera of elevation 26° fitted to the whole box
    }
}
