// SPDX-License-Identifier: BSD-3-Clause
// kind polhodes: the model (views, the projection panel, the legend), the drawn curves
// against the sphere and the energy ellipsoid they must lie on (each projected point
// lifted back onto the sphere, E from ω(0) or from δ by hand), the circled axis against
// the sign of C1 − C3 from eq:C1C3, the separatrix through ±axis 2, the labels at the
// camera's projection of their anchors and clear of each other in the laid-out figure,
// the pixels of a rendered view, and reruns byte for byte.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "figures/figure_checks.hpp"
#include "figures/view_checks.hpp"
#include "pdf_images.hpp"
#include "plot/layout.hpp"
#include "plot/render.hpp"
#include "render3d/camera.hpp"
#include "report/figures/view3d.hpp"
#include "report/json.hpp"
#include "figures/spacecraft_checks.hpp"

using namespace quartic;
using namespace quartic::report;
using report::test::artists_of;
using report::test::artists_with_role;
using report::test::camera_of;
using report::test::items;
using report::test::member;
using report::test::number;
using report::test::numbers_of;
using report::test::text;

namespace {

const std::string yaml = R"yaml(kind: polhodes
size: [12, 4.4]
moments: [8, 5, 3]
count: 6
bodies:
  - {omega: [1, 0.3, 0.4], label: about 1}
  - {omega: [0.1, 0.35, 1], label: about 3}
views:
  - {azimuth: 35, elevation: 25}
  - {azimuth: -60, elevation: 10}
projection: 2-3
samples: 300
)yaml";

const core::Vec3 I{8, 5, 3};

// 2E/L² of a body from ω(0), by hand.
double twoE_over_L2(const core::Vec3& w) {
    double e = 0, l = 0;
    for (int i = 0; i < 3; ++i) {
        e += I[std::size_t(i)] * w[std::size_t(i)] * w[std::size_t(i)];
        l += I[std::size_t(i)] * I[std::size_t(i)] * w[std::size_t(i)] * w[std::size_t(i)];
    }
    return e / l;
}

}  // namespace

TEST_CASE("polhodes: one 3D view per camera, the 2-3 projection, a legend of the axes",
          "[report][polhodes]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "p", yaml));
    REQUIRE(b.figure.rows == 1);
    REQUIRE(b.figure.cols == 3);
    for (int v = 0; v < 2; ++v) {
        const plot::Axes& ax = b.figure.panel(0, v);
        CHECK(artists_of<plot::ImageSource>(ax).size() == 1);
        CHECK(ax.box_aspect == 1.0);
        CHECK_FALSE(ax.decorations);
    }
    const plot::Axes& p = b.figure.panel(0, 2);
    // 6 levels, each about +axis and -axis; 2 separatrix circles; 2 bodies
    CHECK(artists_with_role<plot::Line>(p, "level").size() == 12);
    CHECK(artists_with_role<plot::Line>(p, "separatrix").size() == 2);
    CHECK(artists_with_role<plot::Line>(p, "body").size() == 2);
    const plot::Style st;
    const auto legend = artists_of<plot::Line>(p);
    const auto named = [&](const std::string& head) -> const plot::Line* {
        for (const auto* l : legend)
            if (l->label.rfind(head, 0) == 0) return l;
        return nullptr;
    };
    REQUIRE(named("circles axis 1"));
    CHECK(named("circles axis 1")->color == st.cycle[1]);  // red, as Fig. 2's axis 1
    REQUIRE(named("circles axis 3"));
    CHECK(named("circles axis 3")->color == st.cycle[0]);  // blue, as Fig. 2's axis 3
    REQUIRE(named("separatrix"));
    CHECK(named("separatrix")->color == st.text);
}

TEST_CASE("polhodes: every drawn point on the sphere and on its ellipsoid, the circled axis",
          "[report][polhodes]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "p", yaml));
    const auto& curves = items(member(b.data, "curves"));
    const plot::Axes& p = b.figure.panel(0, 2);
    std::vector<const plot::Line*> lines;
    for (const auto* l : artists_of<plot::Line>(p))
        if (!l->role.empty() && l->role != "sphere outline") lines.push_back(l);
    REQUIRE(lines.size() == curves.size());
    const std::vector<core::Vec3> omega{{1, 0.3, 0.4}, {0.1, 0.35, 1}};
    int body = 0;
    for (std::size_t c = 0; c < curves.size(); ++c) {
        const Json& j = curves[c];
        const std::string role = text(j, "role");
        INFO("curve " << c << " (" << role << ")");
        CHECK(lines[c]->role == role);
        // 2E/|L|²: by hand from δ = 2 I2 E/L² − 1, or from the body's ω(0)
        const double twoE = role == "body" ? twoE_over_L2(omega[std::size_t(body++)])
                                           : (1 + number(j, "delta")) / I[1];
        // eq:C1C3 with |L| = 1: which axis the curve circles
        const double C1 = (I[0] - I[1]) / (I[0] * I[1] * I[2]) * (1 - twoE * I[2]);
        const double C3 = (I[1] - I[2]) / (I[0] * I[1] * I[2]) * (twoE * I[0] - 1);
        if (role == "separatrix") {
            CHECK(number(j, "dc_axis") == 0);
            // through -axis 2 and +axis 2: (L2, L3) = (-1, 0), (1, 0)
            CHECK(lines[c]->x.front() == -1);
            CHECK(lines[c]->y.front() == 0);
            const auto top = std::max_element(lines[c]->x.begin(), lines[c]->x.end());
            CHECK(*top == 1);
            CHECK(lines[c]->y[std::size_t(top - lines[c]->x.begin())] == 0);
        } else {
            CHECK(number(j, "dc_axis") == (C1 > C3 ? 1 : 3));
            CHECK(std::abs(number(j, "C1") - C1) < 1e-12 * C1);
            CHECK(std::abs(number(j, "C3") - C3) < 1e-12 * C3);
            CHECK(number(j, "closure") < 1e-12);
            CHECK(std::hypot(lines[c]->x.front() - lines[c]->x.back(),
                             lines[c]->y.front() - lines[c]->y.back()) < 1e-12);
        }
        CHECK(number(j, "sphere_deviation") < 1e-12);
        CHECK(number(j, "ellipsoid_deviation") < 1e-12);
        // Each projected point (L2, L3) lifted back onto the sphere, L1² = 1 − L2² − L3²,
        // lies on the ellipsoid: (1 − L2² − L3²)/I1 + L2²/I2 + L3²/I3 = 2E/L².
        double worst = 0;
        for (std::size_t k = 0; k < lines[c]->x.size(); ++k) {
            const double L2 = lines[c]->x[k], L3 = lines[c]->y[k];
            const double L1sq = 1 - L2 * L2 - L3 * L3;
            CHECK(L1sq > -1e-12);
            worst = std::max(worst,
                             std::abs(L1sq / I[0] + L2 * L2 / I[1] + L3 * L3 / I[2] - twoE) / twoE);
        }
        CHECK(worst < 1e-12);
    }
    for (const Metric& m : b.metrics) CHECK(m.passed());
}

TEST_CASE("polhodes: labels at the camera's projection of their anchors, none overlapping",
          "[report][polhodes]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "p", yaml));
    const auto& views = items(member(b.data, "views"));
    REQUIRE(views.size() == 2);
    for (std::size_t v = 0; v < views.size(); ++v) {
        INFO("view " << v);
        // these two views show every axis label
        CHECK(report::test::check_view_labels(b.figure, v, camera_of(views[v]), 1.0,
                                              member(views[v], "labels")) == 3);
    }
}

TEST_CASE("polhodes: the rendered view shows the separatrix crossing at +axis 2",
          "[report][polhodes][render3d][3d]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "p", yaml));
    const render3d::Camera cam = camera_of(items(member(b.data, "views"))[0]);
    const int W = 400, H = 400;
    const plot::Raster r = artists_of<plot::ImageSource>(b.figure.panel(0, 0))[0]->render(W, H);
    // +axis 2 faces this camera: both separatrix circles cross there, drawn dark
    const render3d::ImagePoint q = render3d::project(cam, W, H, {0, 1, 0});
    REQUIRE(q.in_view);
    const std::uint32_t px = r.at(int(q.x), int(q.y));
    CHECK((px >> 24) == 255);
    CHECK(((px >> 16) & 0xff) < 90);
    CHECK(((px >> 8) & 0xff) < 90);
    CHECK((px & 0xff) < 90);
    // the translucent sphere at the centre: neither empty nor opaque
    const render3d::ImagePoint o = render3d::project(cam, W, H, {0, 0, 0});
    long translucent = 0;
    for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
            const std::uint32_t p = r.at(int(o.x) + dx + 40, int(o.y) + dy + 40);
            translucent += (p >> 24) > 20 && (p >> 24) < 255;
        }
    CHECK(translucent > 0);
    // the corners are the axes background
    CHECK((r.at(1, 1) >> 24) == 0);
    CHECK((r.at(W - 2, H - 2) >> 24) == 0);
}

TEST_CASE("polhodes: the PDF embeds each view at the PNG's pixels, at the figure's dpi",
          "[report][polhodes][render3d][3d]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "p", yaml));
    CHECK(b.figure.print_dpi == b.figure.dpi);
    const plot::FigureLayout L = plot::compute_layout(b.figure);
    const auto pdf = dir.write("p.pdf", plot::render_pdf_bytes(b.figure));
    const std::vector<quartic::test::PdfImage> images = quartic::test::pdf_images(pdf.string());
    REQUIRE(images.size() == 2);  // the two views
    for (std::size_t v = 0; v < images.size(); ++v) {
        INFO("view " << v);
        const plot::PixelBox px = plot::pixel_box(L, v);
        CHECK(images[v].width == px.width);
        CHECK(images[v].height == px.height);
        CHECK(images[v].x_ppi == int(b.figure.dpi));
    }
}

TEST_CASE("polhodes: the same experiment gives the same bytes twice", "[report][polhodes][3d]") {
    report::test::TempDir dir;
    report::test::check_rebuilt_bytes(report::test::experiment_from_text(dir, "p", yaml));
}

TEST_CASE("polhodes: the paper's figure: Fig. 2's bodies circle axis 1", "[report][polhodes]") {
    const auto [e, b] = report::test::build(report::test::paper_experiment("polhodes"));
    int bodies = 0;
    for (const Json& c : items(member(b.data, "curves"))) {
        if (text(c, "role") != "body") continue;
        ++bodies;
        CHECK(number(c, "dc_axis") == 1);  // C1 = 1 > C3 = k²
        CHECK(number(c, "sphere_deviation") < 1e-12);
        CHECK(number(c, "ellipsoid_deviation") < 1e-12);
        CHECK(number(c, "closure") < 1e-12);
    }
    CHECK(bodies == 3);
    for (const Metric& m : b.metrics) CHECK(m.passed());
}

TEST_CASE(
    "polhodes: the result: the curves in the order drawn, on the sphere and the "
    "ellipsoid by hand, and the data made from it",
    "[report][polhodes]") {
    report::test::TempDir dir;
    const Experiment e = report::test::experiment_from_text(dir, "p", yaml);
    const auto& spec = std::get<PolhodesSpec>(e.spec);
    PolhodesResult r = compute(e, spec);
    // 6 levels about +axis and −axis, the 2 bodies, then the separatrix's 2 circles
    REQUIRE(r.curves.size() == 16);
    // the metrics: the largest deviations and closure over the curves
    const std::vector<Metric> largest = figure_metrics(e, spec, r);
    REQUIRE(largest.size() == 3);
    const std::vector<core::Vec3> omega{{1, 0.3, 0.4}, {0.1, 0.35, 1}};
    for (std::size_t c = 0; c < r.curves.size(); ++c) {
        const PolhodeCurve& curve = r.curves[c];
        INFO("curve " << c);
        CHECK(curve.role == (c < 12   ? PolhodeRole::level
                             : c < 14 ? PolhodeRole::body
                                      : PolhodeRole::separatrix));
        // 2E/|L|² from δ = 2 I2 E/L² − 1, or by hand from the body's ω(0)
        const double twoE = curve.role == PolhodeRole::body
                                ? twoE_over_L2(omega[std::size_t(curve.index)])
                                : (1 + curve.p.delta) / I[1];
        // samples + 1 points over one period; the separatrix 2 samples + 1 over its circle
        REQUIRE(curve.p.L.size() == (curve.role == PolhodeRole::separatrix ? 601 : 301));
        for (const core::Vec3& L : curve.p.L) {
            const double sq = L[0] * L[0] + L[1] * L[1] + L[2] * L[2];
            CHECK(std::abs(sq - 1) < 1e-12);
            CHECK(std::abs(L[0] * L[0] / I[0] + L[1] * L[1] / I[1] + L[2] * L[2] / I[2] - twoE) <
                  1e-12 * twoE);
        }
        CHECK(curve.p.sphere_deviation <= largest[0].value);
        CHECK(curve.p.ellipsoid_deviation <= largest[1].value);
        CHECK(curve.p.closure <= largest[2].value);
    }
    CHECK(r.curves[12].label == "about 1");
    CHECK(r.curves[13].label == "about 3");
    CHECK(r.curves[14].p.delta == 0);
    // δ between I2/I1 − 1 and I2/I3 − 1
    CHECK(r.range.lo == -0.375);
    CHECK(std::abs(r.range.hi - 2.0 / 3) < 1e-15);
    REQUIRE(r.cameras.size() == 2);
    const plot::Style style;
    lay_out(e, spec, r, style);
    REQUIRE(r.labels.size() == 2);
    // the data, the metrics and the figure are made from this one result
    const Json data = figure_data(e, spec, r);
    const auto& curves = items(member(data, "curves"));
    REQUIRE(curves.size() == r.curves.size());
    for (std::size_t c = 0; c < curves.size(); ++c) {
        CHECK(text(curves[c], "role") == to_string(r.curves[c].role));
        CHECK(number(curves[c], "delta") == r.curves[c].p.delta);
    }
    const auto& views = items(member(data, "views"));
    REQUIRE(views.size() == 2);
    for (std::size_t v = 0; v < 2; ++v) {
        const auto& labels = items(member(views[v], "labels"));
        REQUIRE(labels.size() == r.labels[v].size());
        CHECK(r.labels[v].size() == 3);
        for (std::size_t k = 0; k < labels.size(); ++k) {
            CHECK(text(labels[k], "markup") == r.labels[v][k].markup);
            CHECK(number(labels[k], "x") == r.labels[v][k].x);
            CHECK(number(labels[k], "y") == r.labels[v][k].y);
        }
        CHECK(report::test::check_view_labels(draw(e, spec, r, style), v, r.cameras[v], 1.0,
                                              member(views[v], "labels")) == 3);
    }
    const std::vector<Metric> m = figure_metrics(e, spec, r);
    REQUIRE(m.size() == 3);
    // each the largest over the curves
    double sphere = 0, ellipsoid = 0, closure = 0;
    for (const PolhodeCurve& c : r.curves) {
        sphere = std::max(sphere, c.p.sphere_deviation);
        ellipsoid = std::max(ellipsoid, c.p.ellipsoid_deviation);
        closure = std::max(closure, c.p.closure);
    }
    CHECK(m[0].value == sphere);
    CHECK(m[1].value == ellipsoid);
    CHECK(m[2].value == closure);
}
