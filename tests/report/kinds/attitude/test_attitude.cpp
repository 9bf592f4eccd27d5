// SPDX-License-Identifier: BSD-3-Clause
// kind attitude: the filmstrip model (panels, colours, labels, the ω row), its result
// against references compute did not produce (the T-handle's moments in closed form
// from L&L §32, the period from Boost's K, the orientation from an RK4 integration of
// Euler's equations with the quaternion, the equivalent box's moments), the pixels of a
// rendered 3D panel, reruns byte for byte, and the animation capability (its plan, the
// frames, the files, --format's check of the sides).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/attitude.hpp"
#include "figures/figure_checks.hpp"
#include "figures/spacecraft_checks.hpp"
#include "figures/view_checks.hpp"
#include "plot/layout_check.hpp"
#include "plot/render.hpp"
#include "render3d/camera.hpp"
#include "report/json.hpp"
#include "report/kinds/attitude/view.hpp"
#include "report/kinds/wick/spec.hpp"
#include "report/pipeline.hpp"

using namespace quartic;
using namespace quartic::report;
using report::test::artists_of;
using report::test::items;
using report::test::member;
using report::test::number;
using report::test::text;

namespace {

const plot::Style paper_style;
const plot::Color red = paper_style.cycle[1], green = paper_style.cycle[2],
                  blue = paper_style.cycle[0];

// Dzhanibekov's wing nut spun about its handle (x), the intermediate axis: 2.3e-5 from
// the separatrix (1 - C3/C1), T = 15.54.
const std::string flip = R"yaml(kind: attitude
size: [12, 4]
frames: 8
bodies:
  - label: wing nut
    t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
)yaml";

// The experiment's result, as build_figure computes it.
AttitudeResult result_of(const Experiment& e) { return compute(e, std::get<AttitudeSpec>(e.spec)); }

std::vector<double> numbers_of(const Json& j) {
    std::vector<double> v;
    for (const Json& x : items(j)) v.push_back(number(x));
    return v;
}

// The 3D panels of row 0 (rows arrangement, one body).
std::vector<const plot::Axes*> views(const BuiltFigure& b) {
    std::vector<const plot::Axes*> v;
    for (int c = 0; c < b.figure.cols; ++c) v.push_back(&b.figure.panel(0, c));
    return v;
}

// The Text artist of a view with that markup (nullptr if none).
const plot::Text* label(const plot::Axes& ax, const std::string& markup) {
    for (const auto* t : artists_of<plot::Text>(ax))
        if (t->markup == markup) return t;
    return nullptr;
}

// The T-handle's moments about its centre of mass, from L&L §32 by hand: handle (m, r,
// ℓ) along x centred at z = 0, shaft (M, R, L) along z from z = r to r + L.
core::Vec3 t_handle_moments(double m, double r, double l, double M, double R, double L) {
    const double zs = r + L / 2, zc = M * zs / (m + M);  // the centre of mass on z
    const double dh = zc, ds = zs - zc;                  // distances of the parts' centres
    const double Ix = m * r * r / 2 + m * dh * dh + M * (3 * R * R + L * L) / 12 + M * ds * ds;
    const double Iy =
        m * (3 * r * r + l * l) / 12 + m * dh * dh + M * (3 * R * R + L * L) / 12 + M * ds * ds;
    const double Iz = m * (3 * r * r + l * l) / 12 + M * R * R / 2;
    return {Ix, Iy, Iz};
}

}  // namespace

TEST_CASE("attitude: one 3D panel per instant, the time under each, the ω row below",
          "[report][attitude]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "flip", flip));
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    REQUIRE(b.figure.rows == 2);
    REQUIRE(b.figure.cols == spec.frames);
    const double T = spec.bodies[0].T;
    const AttitudeResult r = result_of(e);
    const auto& panels = r.bodies[0].panels;
    REQUIRE(int(panels.size()) == spec.frames);
    const std::vector<std::string> fractions{"<i>T</i>/16",   "3<i>T</i>/16", "5<i>T</i>/16",
                                             "7<i>T</i>/16",  "9<i>T</i>/16", "11<i>T</i>/16",
                                             "13<i>T</i>/16", "15<i>T</i>/16"};
    for (int i = 0; i < spec.frames; ++i) {
        INFO("panel " << i);
        const plot::Axes& ax = b.figure.panel(0, i);
        CHECK(artists_of<plot::ImageSource>(ax).size() == 1);
        CHECK(ax.box_aspect.has_value());
        CHECK_FALSE(ax.decorations);
        // the time under each view
        CHECK(ax.x.label == "<i>t</i> = " + fractions[std::size_t(i)]);
        const AttitudePanel& p = panels[std::size_t(i)];
        CHECK(p.t == Approx((2 * i + 1) * T / 16).epsilon(1e-15));
        CHECK(p.piece.t.front() == Approx(i * T / 8).margin(1e-12));
        CHECK(p.piece.t.back() == Approx((i + 1) * T / 8).margin(1e-12));
        // the ω row: one piece of the span per panel, three lines, a marker at t_i
        const plot::Axes& w = b.figure.panel(1, i);
        const auto lines = artists_of<plot::Line>(w);
        REQUIRE(lines.size() == 3);
        CHECK(lines[0]->x.front() == Approx(i * T / 8).margin(1e-12));
        CHECK(lines[0]->x.back() == Approx((i + 1) * T / 8).margin(1e-12));
        CHECK(artists_of<plot::Markers>(w).size() == 3);
        CHECK(artists_of<plot::Markers>(w)[0]->x[0] == p.t);
    }
    CHECK(b.figure.panel(0, 0).y.label.find("wing nut") == 0);
}

TEST_CASE("attitude: axes in the colours of Fig. 2, L labelled at one place in every panel",
          "[report][attitude]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "flip", flip));
    // The legend: axis 1, 2, 3 in red, green, blue (the spacecraft figure's colours).
    const plot::Axes& last = *views(b).back();
    const auto legend = artists_of<plot::Line>(last);
    REQUIRE(legend.size() >= 4);
    CHECK(legend[0]->label.find("axis 1 (major)") == 0);
    CHECK(legend[0]->color == red);
    CHECK(legend[1]->label.find("axis 2 (intermediate)") == 0);
    CHECK(legend[1]->color == green);
    CHECK(legend[2]->label.find("axis 3 (minor)") == 0);
    CHECK(legend[2]->color == blue);
    const plot::Text* L0 = label(*views(b).front(), "<b><i>L</i></b>");
    REQUIRE(L0 != nullptr);
    for (const plot::Axes* ax : views(b)) {
        // the labels of the arrows that are shown carry their axis's colour
        for (const auto& [name, colour] : {std::pair{"<b>1</b>", red}, std::pair{"<b>2</b>", green},
                                           std::pair{"<b>3</b>", blue}})
            if (const plot::Text* t = label(*ax, name)) CHECK(t->color == colour);
        // L does not move: its label sits at the same place of every view
        const plot::Text* L = label(*ax, "<b><i>L</i></b>");
        REQUIRE(L != nullptr);
        CHECK(L->x == L0->x);
        CHECK(L->y == L0->y);
        // every label inside the view
        for (const auto* t : artists_of<plot::Text>(*ax)) {
            CHECK(t->coords == plot::Coords::axes);
            CHECK(t->x > 0.03);
            CHECK(t->x < 0.97);
            CHECK(t->y > 0.03);
            CHECK(t->y < 0.97);
        }
    }
    // ... and the (green) ω row line of axis 2 is the handle's ω1
    const auto lines = artists_of<plot::Line>(b.figure.panel(1, 0));
    CHECK(lines[1]->color == green);
}

TEST_CASE("attitude: no axis label lands on the spacecraft's bus, even for an arrow seen end on",
          "[report][attitude]") {
    // figures/attitude-spacecraft.yaml's flipping body: at 7T/8 its axis-1 arrow points
    // nearly at the camera, and its tip's image falls on the bus.
    report::test::TempDir dir;
    const auto e = report::test::experiment_from_text(dir, "bus", R"yaml(kind: attitude
trail: 1
bodies:
  - spacecraft:
      bus: {mass: 500, size: [1.2, 1.5, 1.8]}
      panels: {mass: 20, width: 1.0, length: 4.0, thickness: 0.03, offset: 3.0, axis: 2}
    omega: [0.002, 0.002, 0.5]
)yaml");
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    const AttitudeBody& body = spec.bodies.front();
    const detail::AttitudeSolution s(body);
    detail::ViewSettings v{spec.azimuth, spec.elevation, spec.trail, 1, {}};
    v.camera = detail::fit_camera(s, v, body.T);
    // The bus as the view draws it, in units of the body's size (s.unit metres).
    const auto bus = std::find_if(s.solids.begin(), s.solids.end(),
                                  [](const core::Solid& p) { return p.name == "bus"; });
    REQUIRE(bus != s.solids.end());
    constexpr int H = 1000;
    for (int k = 0; k < 32; ++k) {  // the figure's instants (2j + 1) T / 8 among them
        const double t = k * body.T / 32;
        const core::Matrix3 R = s.attitude.rotation(t);
        // The bus's image: the bounding box of its 8 corners, rotated and projected.
        double x0 = H, x1 = 0, y0 = H, y1 = 0;
        for (int c = 0; c < 8; ++c) {
            core::Vec3 p = bus->centre;
            for (int i = 0; i < 3; ++i)
                p[std::size_t(i)] += ((c >> i) & 1 ? 0.5 : -0.5) * bus->size[std::size_t(i)];
            const core::Vec3 q = core::multiply(R, p);
            const auto img = render3d::project(v.camera, H, H, {q[0], q[1], q[2]});
            x0 = std::min(x0, img.x), x1 = std::max(x1, img.x);
            y0 = std::min(y0, img.y), y1 = std::max(y1, img.y);
        }
        for (const detail::ViewLabel& l : detail::view_labels(s, R, v, paper_style)) {
            INFO("t = " << t << ": label " << l.markup << " at " << l.x << ", " << l.y);
            const double x = l.x * H, y = (1 - l.y) * H;
            CHECK(!(x > x0 && x < x1 && y > y0 && y < y1));
        }
    }
}

TEST_CASE("attitude: the T-handle's moments, period and flip against independent references",
          "[report][attitude]") {
    report::test::TempDir dir;
    const auto e = report::test::experiment_from_text(dir, "flip", flip);
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    const AttitudeResult result = result_of(e);
    const AttitudeBodyResult& body = result.bodies[0];
    const detail::AttitudeSolution& s = *body.solution;
    const core::Vec3 I = s.body.body.inertia;
    const core::Vec3 ref = t_handle_moments(0.1, 0.01, 0.1, 0.1, 0.01, 0.06);
    for (int i = 0; i < 3; ++i)
        CHECK(I[std::size_t(i)] == Approx(ref[std::size_t(i)]).epsilon(1e-14));
    CHECK(s.rank == std::array<int, 3>{2, 1, 3});
    const auto clock = report::test::clock_of({ref[0], ref[1], ref[2]}, {5, 0.01, 0.01});
    CHECK(s.body.T == Approx(clock.T).epsilon(1e-11));
    CHECK(std::abs(1 - clock.C3 / clock.C1) < 1e-4);  // near the separatrix
    CHECK(body.check.L_drift_exact < 1e-12);
    CHECK(body.check.L_drift_rk4 < 1e-10);
    // The drawn axes against RK4 (Euler's equations with the quaternion, from the same
    // start R(0)): the orientation agrees, and RK4 too keeps I ω along Z.
    const double T = clock.T;
    std::vector<double> t;
    for (const AttitudePanel& p : body.panels) t.push_back(p.t);
    const auto rk = core::rk4_attitude({I[0], I[1], I[2]}, {5, 0.01, 0.01}, t,
                                       core::default_rk4_step({I[0], I[1], I[2]}, {5, 0.01, 0.01}));
    std::vector<int> signs;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const core::Matrix3 R = core::rotation_matrix(rk.orientation[k]);
        const core::Matrix3& drawn = body.panels[k].R;
        for (int r = 0; r < 3; ++r) {
            const int a = r == 0 ? 1 : r == 1 ? 0 : 2;  // body axis of ranks 1, 2, 3
            for (int i = 0; i < 3; ++i)
                CHECK(drawn[std::size_t(i)][std::size_t(a)] ==
                      Approx(R[std::size_t(i)][std::size_t(a)]).margin(1e-8));
        }
        // axis 2 along L: +1 or -1 on the plateaus
        const double along = drawn[2][0];
        if (std::abs(along) > 0.99) signs.push_back(along > 0 ? 1 : -1);
    }
    INFO("T = " << T);
    // T/16, 15T/16 on the up plateau, 7T/16 and 9T/16 on the down one: the flip
    REQUIRE(signs.size() >= 4);
    CHECK(signs.front() == 1);
    CHECK(std::find(signs.begin(), signs.end(), -1) != signs.end());
    CHECK(signs.back() == 1);
    int changes = 0;
    for (std::size_t k = 1; k < signs.size(); ++k) changes += signs[k] != signs[k - 1];
    CHECK(changes == 2);
    // the metric: exact against RK4
    const std::vector<Metric> metrics = figure_metrics(e, spec, result);
    REQUIRE(metrics.size() == 1);
    CHECK(metrics[0].value == body.check.max_angle);
    CHECK(metrics[0].value < 1e-9);
    CHECK(metrics[0].passed());
    // NAME.json gives the same numbers
    const Json data = figure_data(e, spec, result);
    const Json& listed = items(member(data, "bodies"))[0];
    CHECK(numbers_of(member(listed, "moments")) == std::vector<double>{I[0], I[1], I[2]});
    CHECK(numbers_of(member(listed, "principal")) == std::vector<double>{2, 1, 3});
    CHECK(number(listed, "T") == s.body.T);
    CHECK(number(listed, "L_drift_exact") == body.check.L_drift_exact);
    const Json& f3 = items(member(listed, "frames"))[3];
    CHECK(number(f3, "t") == body.panels[3].t);
    CHECK(numbers_of(member(f3, "along_L"))[1] == body.panels[3].R[2][0]);
    CHECK(numbers_of(items(member(f3, "axes"))[1])[1] == body.panels[3].R[1][0]);
}

TEST_CASE("attitude: a rendered view has ink at the body's centre and background in its corners",
          "[report][attitude][render3d][3d]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "flip", flip));
    // The camera the views are drawn with (in units of the body's size), and the one
    // NAME.json gives in metres: the same camera.
    const AttitudeBodyResult body = result_of(e).bodies[0];
    const render3d::Camera& c = body.camera;
    const Json& cam = items(member(b.data, "cameras"))[0];
    const double unit = body.solution->unit;
    CHECK(numbers_of(member(cam, "eye")) ==
          std::vector<double>{c.eye.x * unit, c.eye.y * unit, c.eye.z * unit});
    CHECK(numbers_of(member(cam, "target")) ==
          std::vector<double>{c.target.x * unit, c.target.y * unit, c.target.z * unit});
    CHECK(c.up == render3d::Vec3{0, 0, 1});
    CHECK(number(cam, "fov_y_degrees") == c.fov_y_degrees);
    const int W = 240, H = 240;
    for (int i : {0, 3, 7}) {
        INFO("panel " << i);
        const auto sources = artists_of<plot::ImageSource>(b.figure.panel(0, i));
        REQUIRE(sources.size() == 1);
        const plot::Raster r = sources[0]->render(W, H);
        REQUIRE(r.width == W);
        REQUIRE(r.height == H);
        const render3d::ImagePoint p = render3d::project(c, W, H, {0, 0, 0});
        REQUIRE(p.in_view);
        CHECK((r.at(int(p.x), int(p.y)) >> 24) == 255);  // the body's centre of mass: opaque
        for (const auto& [x, y] : {std::pair{1, 1}, {W - 2, 1}, {1, H - 2}, {W - 2, H - 2}})
            CHECK((r.at(x, y) >> 24) == 0);  // transparent: the axes background shows
        // somewhere above the centre, the dark L shaft
        bool dark = false;
        for (int y = int(p.y) - 4; y > 10 && !dark; --y) {
            const std::uint32_t px = r.at(int(p.x), y);
            dark = (px >> 24) == 255 && ((px >> 16) & 0xff) < 80 && (px & 0xff) < 80;
        }
        CHECK(dark);
    }
}

TEST_CASE("attitude: the same experiment gives the same bytes twice", "[report][attitude][3d]") {
    report::test::TempDir dir;
    report::test::check_rebuilt_bytes(report::test::experiment_from_text(dir, "flip", flip));
}

TEST_CASE("attitude: bare moments are drawn as the box with those moments, symmetric tops",
          "[report][attitude]") {
    report::test::TempDir dir;
    const auto [e, b] =
        report::test::build(report::test::experiment_from_text(dir, "bodies", R"yaml(kind: attitude
frames: 3
omega_row: false
arrangement: columns
bodies:
  - {moments: [3, 2, 1.5], omega: [0.1, 1, 0.3]}
  - {box: [1, 1, 2], mass: 2, omega: [0.3, 0, 1]}
  - {moments: [8, 5, 3], omega: [1, 0.05, 0.6]}
)yaml"));
    REQUIRE(b.figure.rows == 1);
    REQUIRE(b.figure.cols == 9);
    const AttitudeResult r = result_of(e);
    REQUIRE(r.bodies.size() == 3);
    // The uniform box of unit mass: (b² + c²)/12 = I1 and cyclically.
    for (int k : {0, 2}) {
        const AttitudeBody& body = r.bodies[std::size_t(k)].solution->body;
        const core::Vec3& I = body.body.inertia;
        REQUIRE(body.body.solids.size() == 1);
        const core::Vec3& e3 = body.body.solids[0].size;
        for (int i = 0; i < 3; ++i) {
            const double p = e3[std::size_t((i + 1) % 3)], q = e3[std::size_t((i + 2) % 3)];
            CHECK((p * p + q * q) / 12 == Approx(I[std::size_t(i)]).epsilon(1e-14));
        }
    }
    // [8, 5, 3]: 5 + 3 = 8, a flat plate (zero edge along x)
    CHECK(r.bodies[2].solution->body.body.solids[0].size[0] == 0);
    CHECK(numbers_of(member(items(member(items(member(b.data, "bodies"))[2], "solids"))[0],
                            "size"))[0] == 0);
    // A square box is a symmetric top: drawn exactly, its period 2π/|Ω| with
    // Ω = (I - I_s) ω_s / I (L&L §33): I = 2 (1 + 4)/12, I_s = 2 (1 + 1)/12.
    const AttitudeBodyResult& top = r.bodies[1];
    CHECK(top.solution->body.symmetric_top);
    CHECK(dump(member(items(member(b.data, "bodies"))[1], "symmetric_top")) == "true");
    const double Ieq = 2 * 5.0 / 12, Is = 2 * 2.0 / 12;
    CHECK(top.solution->body.T ==
          Approx(2 * std::numbers::pi / ((Ieq - Is) * 1 / Ieq)).epsilon(1e-13));
    CHECK(top.check.L_drift_exact < 1e-12);
    for (const Metric& m : b.metrics) CHECK(m.passed());
}

TEST_CASE("attitude: animation frames show the body and ω(t) traced up to the frame's time",
          "[report][attitude][3d]") {
    report::test::TempDir dir;
    const auto e = report::test::experiment_from_text(dir, "clip", R"yaml(kind: attitude
bodies:
  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}
animation: [gif]
animation_frames: 5
animation_width: 320
animation_height: 180
)yaml");
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    const auto plan = animation(spec);
    REQUIRE(plan);
    CHECK(plan->frames == 5);
    CHECK(plan->width == 320);
    CHECK(plan->height == 180);
    CHECK(plan->formats == std::vector<AnimationFormat>{AnimationFormat::gif});
    const AttitudeResult result = result_of(e);
    REQUIRE(result.bodies[0].clip);
    const AttitudeClip& clip = *result.bodies[0].clip;
    REQUIRE(clip.t.size() == 5);
    const double T = spec.bodies[0].T;
    const auto frame = [&](int k) { return animation_frame(e, spec, result, paper_style, k); };
    for (int k : {0, 2, 4}) {
        INFO("frame " << k);
        CHECK(clip.t[std::size_t(k)] == Approx(k * T / 4).margin(1e-12));
        const plot::Figure f = frame(k);
        REQUIRE(f.rows == 1);
        REQUIRE(f.cols == 2);
        CHECK(artists_of<plot::ImageSource>(f.panel(0, 0)).size() == 1);
        const auto lines = artists_of<plot::Line>(f.panel(0, 1));
        REQUIRE(lines.size() == 3);
        CHECK(lines[0]->x.back() == clip.t[std::size_t(k)]);
        CHECK(*f.panel(0, 1).x.max == Approx(T));
        const plot::Raster r = plot::render_raster(f);
        CHECK(r.width == 320);
        CHECK(r.height == 180);
    }
    CHECK(plot::render_raster(frame(3)).pixels == plot::render_raster(frame(3)).pixels);
    // the figure built carries the same frames
    const Rendered built = build_experiment(e);
    REQUIRE(built.built.animation);
    CHECK(plot::render_raster(built.built.animation(3)).pixels ==
          plot::render_raster(frame(3)).pixels);
}

TEST_CASE("attitude: an animation frame names each body as the filmstrip does",
          "[report][attitude][animation]") {
    report::test::TempDir dir;
    const auto e = report::test::experiment_from_text(dir, "names", R"yaml(kind: attitude
bodies:
  - t_handle:
      handle: {mass: 0.1, radius: 0.01, length: 0.1}
      shaft: {mass: 0.1, radius: 0.01, length: 0.06}
    omega: [5, 0.01, 0.01]
  - {label: "a <b>", moments: [3, 2, 1], omega: [1, 0.5, -0.7]}
omega_row: false
animation: [gif]
animation_frames: 3
)yaml");
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    const AttitudeResult result = result_of(e);
    const plot::Figure strip = draw(e, spec, result, paper_style);
    const plot::Figure frame = animation_frame(e, spec, result, paper_style, 1);
    // the filmstrip: the name, then the period on a line of its own
    CHECK(strip.panel(0, 0).y.label.find("Body 1 (T-handle)\n") == 0);
    CHECK(strip.panel(1, 0).y.label.find("a &lt;b&gt;\n") == 0);
    // the frame: the same names, the shape as the filmstrip writes it
    CHECK(frame.panel(0, 0).y.label == "Body 1 (T-handle)");
    CHECK(frame.panel(1, 0).y.label == "a &lt;b&gt;");
}

TEST_CASE("attitude: the registry finds the animation capability and answers for every kind",
          "[report][attitude][animation]") {
    static_assert(Animates<AttitudeSpec>);
    static_assert(!Animates<WickSpec>);
    report::test::TempDir dir;
    auto e = report::test::experiment_from_text(dir, "clip", R"yaml(kind: attitude
bodies:
  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}
animation_frames: 7
animation_width: 161
)yaml");
    // none asked for: no plan, no files, no frames drawn
    CHECK_FALSE(animation_info(e));
    CHECK(animation_frame_count(e) == 0);
    CHECK(animation_names(e).empty());
    CHECK_FALSE(build_experiment(e).built.animation);
    // --format gif: the plan of the spec, the names in its order
    set_animation(e, {AnimationFormat::gif});
    REQUIRE(animation_info(e));
    CHECK(animation_info(e)->width == 161);
    CHECK(animation_frame_count(e) == 7);
    CHECK(animation_names(e) == std::vector<std::string>{"clip.gif"});
    CHECK(output_names(e, {}) ==
          std::vector<std::string>{"clip.png", "clip.pdf", "clip.json", "clip.gif"});
    // mp4 with an odd side: refused naming the file and the sides, the spec unchanged
    try {
        set_animation(e, {AnimationFormat::gif, AnimationFormat::mp4});
        FAIL("an odd mp4 side was accepted");
    } catch (const std::invalid_argument& x) {
        CHECK(std::string(x.what()) == "mp4 needs even animation sides, but " + e.file.string() +
                                           " asks for 161 x 540 pixels");
    }
    CHECK(animation_names(e) == std::vector<std::string>{"clip.gif"});
    // a kind that does not animate is left as it is
    auto wick = report::test::paper_experiment("figS1-wick");
    set_animation(wick, {AnimationFormat::gif});
    CHECK_FALSE(animation_info(wick));
    CHECK(animation_names(wick).empty());
    CHECK(output_names(wick, {}) ==
          std::vector<std::string>{"figS1-wick.png", "figS1-wick.pdf", "figS1-wick.json"});
}

TEST_CASE("animation: an MP4's sides must be even, a GIF's need not, one rule for every plan",
          "[report][attitude][animation]") {
    const auto odd = [](int w, int h, std::vector<AnimationFormat> f) {
        const OddSides o = odd_mp4_sides(AnimationPlan{w, h, 10, 30, std::move(f)});
        return std::pair{o.width, o.height};
    };
    CHECK(odd(161, 541, {AnimationFormat::gif}) == std::pair{false, false});
    CHECK(odd(161, 540, {AnimationFormat::gif, AnimationFormat::mp4}) == std::pair{true, false});
    CHECK(odd(160, 541, {AnimationFormat::mp4}) == std::pair{false, true});
    CHECK(odd(161, 541, {AnimationFormat::mp4, AnimationFormat::gif}) == std::pair{true, true});
    CHECK(odd(160, 540, {AnimationFormat::mp4}) == std::pair{false, false});
    CHECK_FALSE(odd_mp4_sides(AnimationPlan{160, 541, 10, 30, {AnimationFormat::gif}}).any());
    CHECK(odd_mp4_sides(AnimationPlan{160, 541, 10, 30, {AnimationFormat::mp4}}).any());
}

TEST_CASE("attitude: NAME.gif and NAME.mp4 decode with ffprobe, as asked, byte-identical on rerun",
          "[report][attitude][animation][3d][mp4]") {
    report::test::TempDir dir;
    const auto e = report::test::experiment_from_text(dir, "clip", R"yaml(kind: attitude
bodies:
  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}
animation: [mp4, gif]
animation_frames: 6
animation_fps: 12
animation_width: 160
animation_height: 96
)yaml");
    const Rendered r = build_experiment(e);
    const auto files = animation_outputs(r);
    REQUIRE(files.size() == 2);
    CHECK(files[0].name == "clip.mp4");
    CHECK(files[1].name == "clip.gif");
    const auto again = animation_outputs(build_experiment(e));
    REQUIRE(again.size() == 2);
    CHECK(again[0].bytes == files[0].bytes);
    CHECK(again[1].bytes == files[1].bytes);
    // frames drawn on one thread or on three, in whatever order they finish: the same bytes
    for (int workers : {1, 3}) {
        const auto on = animation_outputs(r, {}, workers);
        REQUIRE(on.size() == 2);
        CHECK(on[0].bytes == files[0].bytes);
        CHECK(on[1].bytes == files[1].bytes);
    }
    // the JSON lists them
    const auto& listed = items(member(member(r.built.data, "animation"), "files"));
    REQUIRE(listed.size() == 2);
    CHECK(text(listed[0], "name") == "clip.mp4");
    CHECK(number(listed[1], "frames") == 6);
    if (std::system("ffprobe -version > /dev/null 2>&1") != 0) {
        WARN("ffprobe (Debian ffmpeg) is not installed: the decode check is skipped");
        return;
    }
    for (const auto& f : files) {
        INFO(f.name);
        const auto path = dir.path() / f.name;
        std::ofstream(path, std::ios::binary) << f.bytes;
        const std::string out = (dir.path() / (f.name + ".txt")).string();
        const std::string cmd =
            "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
            "stream=width,height,nb_read_frames -of csv=p=0 '" +
            path.string() + "' > '" + out + "'";
        REQUIRE(std::system(cmd.c_str()) == 0);
        std::ifstream in(out);
        std::string line;
        std::getline(in, line);
        CHECK(line == "160,96,6");
    }
}

TEST_CASE("attitude: the view is drawn in units of the body's own size, exactly",
          "[report][attitude]") {
    // One box at three sizes 2^100 apart (moments 2^200 apart): the drawn solids, the
    // arrows and the camera are the same bits, only `unit` differs. In SI units the
    // small one's tube points lay within the renderer's 1e-12 of each other and the large
    // one's vertices overflowed its floats.
    std::vector<detail::AttitudeSolution> views;
    std::vector<AttitudeBody> bodies(3);
    for (int k = 0; k < 3; ++k) {
        const double scale = std::ldexp(1.0, 100 * (k - 1));
        AttitudeBody& b = bodies[std::size_t(k)];
        b.body = core::box_body(2, 0.3 * scale, 0.5 * scale, 0.7 * scale);
        b.omega0 = {0.1, 1, 0.05};
        b.T = core::TorqueFreeBody(b.body.inertia, b.omega0).T();
    }
    views.reserve(bodies.size());
    for (const AttitudeBody& b : bodies) views.emplace_back(b);
    for (int k = 0; k < 3; ++k) {
        const detail::AttitudeSolution& s = views[std::size_t(k)];
        CHECK(s.unit == std::ldexp(views[1].unit, 100 * (k - 1)));
        CHECK(s.solids.front().size == views[1].solids.front().size);
        CHECK(s.view_radius == views[1].view_radius);
        CHECK(s.arrow_length == views[1].arrow_length);
        detail::ViewSettings v{35, 20, 3, 1, {}};
        const render3d::Camera c = detail::fit_camera(s, v, bodies[std::size_t(k)].T);
        detail::ViewSettings v1{35, 20, 3, 1, {}};
        const render3d::Camera c1 = detail::fit_camera(views[1], v1, bodies[1].T);
        CHECK(c.eye.x == c1.eye.x);
        CHECK(c.eye.z == c1.eye.z);
        CHECK(c.z_near == c1.z_near);
    }
}

namespace {

// The faults of f; min_fill 0 leaves out `sparse` (an animation's curves grow from none).
std::vector<std::string> layout_faults(const plot::Figure& f, double min_fill = 0.2) {
    plot::LayoutCheckOptions options;
    options.min_fill = min_fill;
    std::vector<std::string> out;
    for (const plot::LayoutWarning& w : plot::check_layout(f, plot::compute_layout(f), options))
        out.push_back(w.message());
    return out;
}

const std::vector<std::string> axis_names{"axis 1 (major)", "axis 2 (intermediate)",
                                          "axis 3 (minor)"};

}  // namespace

TEST_CASE("attitude: the paper's attitude figures pass the layout check (no label on another)",
          "[report][attitude]") {
    for (const char* name : {"attitude-flip", "attitude-spacecraft"}) {
        INFO(name);
        const auto [e, b] = report::test::build(report::test::paper_experiment(name));
        CHECK(layout_faults(b.figure) == std::vector<std::string>{});
    }
}

TEST_CASE("attitude: the ω strips have a time axis, with units for a body of SI solids",
          "[report][attitude]") {
    report::test::TempDir dir;
    const auto [e, b] = report::test::build(report::test::experiment_from_text(dir, "flip", flip));
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    for (int i = 0; i < spec.frames; ++i) {
        INFO("strip " << i);
        const plot::Axes& w = b.figure.panel(1, i);
        CHECK(w.x.tick_labels_shown);  // each strip's own times
        CHECK(w.x.ticks.empty());      // automatic, not one unlabelled mark
    }
    CHECK(b.figure.panel(1, 0).x.label == "<i>t</i> (s)");
    CHECK(b.figure.panel(1, 0).y.label == "<i>ω</i> (rad/s)");
    CHECK(b.figure.panel(0, 0).y.label.find("<i>T</i> = 15.5") != std::string::npos);
    CHECK(b.figure.panel(0, 0).y.label.substr(b.figure.panel(0, 0).y.label.size() - 2) == " s");
    // Bare moments carry no unit: none is drawn.
    const auto [e2, b2] = report::test::build(report::test::experiment_from_text(
        dir, "bare", "kind: attitude\nbodies:\n  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}\n"));
    CHECK(b2.figure.panel(1, 0).x.label == "<i>t</i>");
    CHECK(b2.figure.panel(1, 0).y.label == "<i>ω</i>");
}

TEST_CASE("attitude: the filmstrip and the animation name each axis one way, by principal rank",
          "[report][attitude]") {
    const Experiment e = report::test::paper_experiment("attitude-flip");
    const auto& spec = std::get<AttitudeSpec>(e.spec);
    const AttitudeResult result = result_of(e);
    const plot::Figure strip = draw(e, spec, result, paper_style);
    const plot::Figure frame = animation_frame(e, spec, result, paper_style, 40);
    const auto names = [](const plot::Axes& ax) {
        std::vector<std::string> out;
        for (const auto& entry : plot::legend_entries(ax)) out.push_back(entry.label);
        return out;
    };
    const auto in_strip = names(strip.panel(0, spec.frames - 1));
    REQUIRE(in_strip.size() >= 3);
    CHECK(std::vector<std::string>(in_strip.begin(), in_strip.begin() + 3) == axis_names);
    CHECK(names(frame.panel(0, 1)) == axis_names);
    // The caption says which of the YAML's x, y, z each is (the T-handle: y, x, z).
    const std::string caption = e.figure.caption;
    for (const char* s : {"y is axis 1 (major)", "x axis 2 (intermediate)", "z axis 3 (minor)"})
        CHECK(caption.find(s) != std::string::npos);
}

TEST_CASE("attitude: an animation frame's ω panel is wide, its legend inside, its time clear",
          "[report][attitude]") {
    for (const char* name : {"attitude-flip", "attitude-spacecraft"}) {
        // As --format gif asks of an experiment without `animation` (the spacecraft).
        Experiment e = report::test::paper_experiment(name);
        set_animation(std::get<AttitudeSpec>(e.spec), {AnimationFormat::gif});
        const auto& spec = std::get<AttitudeSpec>(e.spec);
        const AttitudeResult result = result_of(e);
        for (int k : {0, 40, spec.animation_frames - 1}) {
            INFO(name << ", frame " << k);
            const plot::Figure f = animation_frame(e, spec, result, paper_style, k);
            const plot::FigureLayout layout = plot::compute_layout(f);
            // As wide as the view's cell: no legend beside it taking a quarter of the frame.
            CHECK(layout.panels[1].box.w > 0.38 * layout.width);
            CHECK(f.panel(0, 1).legend.position != plot::LegendPos::outside_right);
            // The time is the ω panel's title, the suptitle the figure's alone.
            CHECK(f.panel(0, 1).title.find("<i>t</i> = ") == 0);
            CHECK(f.suptitle.find("<i>t</i> = ") == std::string::npos);
            CHECK(layout_faults(f, 0) == std::vector<std::string>{});
        }
    }
}

namespace {

constexpr int view_px = 1000;  // the side of the square view the shares are measured in

// Whether every corner of every solid's box (in the view's units) lies inside the view
// under R and the camera.
bool body_inside(const detail::AttitudeSolution& s, const core::Matrix3& R,
                 const render3d::Camera& camera) {
    for (const core::Solid& solid : s.solids)
        for (int c = 0; c < 8; ++c) {
            core::Vec3 p = solid.centre;
            for (int i = 0; i < 3; ++i)
                p[std::size_t(i)] += ((c >> i) & 1 ? 0.5 : -0.5) * solid.size[std::size_t(i)];
            const core::Vec3 q = core::multiply(R, p);
            if (!render3d::project(camera, view_px, view_px, {q[0], q[1], q[2]}).in_view)
                return false;
        }
    return true;
}

// The share of the view's width the body's bounding sphere spans (its radius about the
// centre of mass, measured across the screen at the centre's depth).
double sphere_share(const detail::AttitudeSolution& s, const render3d::Camera& camera) {
    const render3d::Vec3 right =
        render3d::normalize(render3d::cross(camera.target - camera.eye, camera.up));
    const auto centre = render3d::project(camera, view_px, view_px, {0, 0, 0});
    const auto edge = render3d::project(camera, view_px, view_px, right * s.radius);
    return 2 * std::abs(edge.x - centre.x) / view_px;
}

}  // namespace

TEST_CASE("attitude: each body fills its 3D panels and never leaves them, in stills and frames",
          "[report][attitude]") {
    for (const char* name : {"attitude-flip", "attitude-spacecraft"}) {
        Experiment e = report::test::paper_experiment(name);
        set_animation(std::get<AttitudeSpec>(e.spec), {AnimationFormat::gif});
        const AttitudeResult result = result_of(e);
        for (std::size_t b = 0; b < result.bodies.size(); ++b) {
            INFO(name << ", body " << b);
            const AttitudeBodyResult& body = result.bodies[b];
            const detail::AttitudeSolution& s = *body.solution;
            CHECK(sphere_share(s, body.camera) >= 0.7);
            for (std::size_t i = 0; i < body.panels.size(); ++i) {
                INFO("panel " << i);
                CHECK(body_inside(s, body.panels[i].R, body.camera));
            }
            // The animation: framed alike, the body inside the view at every frame.
            REQUIRE(body.clip);
            CHECK(sphere_share(s, body.clip->camera) >= 0.7);
            std::vector<core::Matrix3> R(body.clip->t.size());
            s.attitude.rotations(body.clip->t, R);
            for (std::size_t k = 0; k < R.size(); ++k) {
                INFO("frame " << k);
                CHECK(body_inside(s, R[k], body.clip->camera));
            }
        }
    }
}
