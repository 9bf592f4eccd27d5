// SPDX-License-Identifier: BSD-3-Clause
// kind attitude (docs/design.md §2, "Attitude of a torque-free body"): a filmstrip of each
// torque-free body at N instants t_i = (i + ½) span / N across `periods` periods, one 3D
// panel per instant with the time under it. Each panel shows the body drawn from its
// shape's solids rotated by the exact attitude R(t) (Landau & Lifshitz §37, from the
// spectral ω), its principal axes as arrows in Fig. 2's colours (red, green, blue: major,
// intermediate, minor), the angular momentum L fixed in space along the inertial Z axis
// (up on screen), and a faint trail of one axis tip from t = 0; the labels are drawn by
// Pango at the projected positions. Optionally a row of ω1, ω2, ω3(t) under the
// filmstrip, the span cut into one piece per panel, with a marker at each panel's time.
// Near the separatrix the intermediate (green) axis lies along +L and -L on alternate
// plateaus: the Dzhanibekov flip every half period.
//
// The exact attitude is checked against RK4 (Euler's equations with the orientation
// quaternion, core::rk4_attitude): the angle of R_exactᵀ R_rk4, the metric, and the drift
// of L in the inertial frame along both paths.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "core/attitude.hpp"
#include "core/grid.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/json.hpp"
#include "report/kinds/attitude/spec.hpp"
#include "report/kinds/attitude/view.hpp"
#include "report/kinds/registry.hpp"

namespace quartic::report {
namespace {

using detail::AttitudeSolution;
using detail::ViewSettings;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// "t = 3T/16" for t = (2i + 1) periods T / (2N) with whole periods, else "t = 0.19T".
std::string time_text(int i, int n, double periods, bool markup) {
    const std::string t = markup ? plot::italic("t") : "t", T = markup ? plot::italic("T") : "T";
    if (periods == std::floor(periods) && periods <= 1000) {
        long num = (2 * i + 1) * long(periods), den = 2L * n;
        const long g = std::gcd(num, den);
        num /= g;
        den /= g;
        const std::string head = num == 1 ? T : fmt::format("{}{}", num, T);
        return den == 1 ? fmt::format("{} = {}", t, head) : fmt::format("{} = {}/{}", t, head, den);
    }
    return fmt::format("{} = {:.3g}{}", t, (2 * i + 1) * periods / (2.0 * n), T);
}

// The frame instants of a body: the middles of N equal steps of the span.
std::vector<double> frame_times(const AttitudeSpec& spec, double T) {
    std::vector<double> t;
    for (int i = 0; i < spec.frames; ++i) t.push_back((i + 0.5) * spec.periods * T / spec.frames);
    return t;
}

// The panel of body b: row 0 its views, row 1 its ω pieces; column i its instant.
plot::Axes& panel_of(plot::Figure& fig, const AttitudeSpec& spec, int b, int row, int i) {
    const int rows_per = filmstrip_grid(spec).rows_per;
    return spec.arrangement == AttitudeArrangement::rows ? fig.panel(b * rows_per + row, i)
                                                         : fig.panel(row, b * spec.frames + i);
}

// ---- compute ----

double inertial_L_drift(const AttitudeSolution& s, const std::vector<double>& times) {
    const core::Vec3& I = s.body.body.inertia;
    const double L = s.attitude.angular_momentum();
    double worst = 0;
    std::vector<core::Matrix3> R(times.size());
    s.attitude.rotations(times, R);
    for (std::size_t k = 0; k < times.size(); ++k) {
        const core::Vec3 w = s.attitude.body().omega(times[k]);
        const core::Vec3 Lb{I[0] * w[0], I[1] * w[1], I[2] * w[2]};
        const core::Vec3 Li = core::multiply(R[k], Lb);
        worst = std::max(worst, std::hypot(Li[0], Li[1], Li[2] - L) / L);
    }
    return worst;
}

// RK4 against the exact attitude over the span, at the frames and 65 equal steps; the
// drift of L along the exact path also at the trail's times.
AttitudeCheck check_against_rk4(const AttitudeSolution& s, const AttitudeSpec& spec,
                                const std::vector<double>& frames,
                                const std::vector<double>& trail) {
    const AttitudeBody& b = s.body;
    const double span = spec.periods * b.T;
    std::vector<double> t = frames;
    for (int i = 0; i <= 64; ++i) t.push_back(span * i / 64);
    t = detail::merged(t, {});
    AttitudeCheck c;
    c.dt = spec.dt.value_or(core::default_attitude_step(b.body.inertia, b.omega0, b.T, span));
    const core::AttitudeTrajectory rk = core::rk4_attitude(b.body.inertia, b.omega0, t, c.dt);
    c.samples = t.size();
    const core::Vec3& I = b.body.inertia;
    const auto energy = [&](const core::Vec3& w) {
        return (I[0] * w[0] * w[0] + I[1] * w[1] * w[1] + I[2] * w[2] * w[2]) / 2;
    };
    const double E0 = energy(b.omega0);
    for (std::size_t k = 0; k < t.size(); ++k) {
        c.max_angle =
            std::max(c.max_angle, core::rotation_angle(s.attitude.rotation(rk.t[k]),
                                                       core::rotation_matrix(rk.orientation[k])));
        c.energy_drift = std::max(c.energy_drift, std::abs(energy(rk.omega[k]) - E0) / E0);
    }
    c.L_drift_rk4 = rk.momentum_drift;
    c.norm_drift = rk.norm_drift;
    std::vector<double> exact = detail::merged(trail, t);
    c.L_drift_exact = inertial_L_drift(s, exact);
    return c;
}

// One panel's piece of the ω row: the span's step around frame i, t_i among its times.
OmegaCurve omega_piece(const AttitudeSolution& s, const AttitudeSpec& spec, int i, double t_i) {
    const double step = spec.periods * s.body.T / spec.frames;
    const int n = std::max(2, spec.samples / spec.frames);
    return detail::omega_curve(
        s, detail::merged(core::linear_grid(i * step, (i + 1) * step, n), {t_i}));
}

AttitudeBodyResult compute_body(const AttitudeSpec& spec, const AttitudeBody& body) {
    AttitudeBodyResult out;
    const auto solution = std::make_shared<const AttitudeSolution>(body);
    const AttitudeSolution& s = *solution;
    out.solution = solution;
    const double span = spec.periods * body.T;
    const std::vector<double> t = frame_times(spec, body.T);
    std::vector<core::Matrix3> R(t.size());
    s.attitude.rotations(t, R);
    // The trail from t = 0 to the last panel; each panel takes its start up to t_i.
    out.trail_t = detail::trail_times(s, t.back());
    if (spec.trail > 0) out.trail = detail::tip_path(s, spec.trail, out.trail_t);
    out.camera = detail::fit_camera(s, detail::view_settings(spec), R, out.trail);
    // The largest |ω_i| over the span, from the series on a grid.
    const double rate =
        detail::largest_rate(detail::omega_curve(s, core::linear_grid(0, span, 512)));
    out.top = 1.12 * std::max(rate, 1e-300);
    for (std::size_t i = 0; i < t.size(); ++i) {
        AttitudePanel p{t[i], R[i], s.attitude.body().omega(t[i]), {}};
        if (spec.omega_row) p.piece = omega_piece(s, spec, int(i), t[i]);
        out.panels.push_back(std::move(p));
    }
    out.check = check_against_rk4(s, spec, t, out.trail_t);
    if (!spec.animation.empty()) out.clip = detail::animation_clip(spec, s);
    return out;
}

// ---- the data ----

Json solids_json(const core::ShapeBody& body) {
    Json out = Json::array();
    for (const core::Solid& s : body.solids)
        out.push_back(Json::object({{"name", s.name},
                                    {"kind", std::string(core::to_string(s.kind))},
                                    {"mass", s.mass},
                                    {"centre", detail::vec_json(s.centre)},
                                    {"size", detail::vec_json(s.size)}}));
    return out;
}

Json shape_json(const AttitudeBody& b) {
    const auto cylinder = [](const core::CylinderSpec& c) {
        return Json::object({{"mass", c.mass}, {"radius", c.radius}, {"length", c.length}});
    };
    switch (b.shape) {
    case AttitudeShape::moments:
        return Json::object({{"drawn_as", "the uniform box of unit mass with these moments"}});
    case AttitudeShape::box:
        return Json::object({{"box", detail::vec_json(b.box)}, {"mass", b.mass}});
    case AttitudeShape::t_handle:
        return Json::object({{"handle", cylinder(b.handle)}, {"shaft", cylinder(b.shaft)}});
    case AttitudeShape::spacecraft:
        return Json::object(
            {{"bus", Json::object({{"mass", b.bus.mass}, {"size", detail::vec_json(b.bus.size)}})},
             {"panels", Json::object({{"mass", b.panels.mass},
                                      {"width", b.panels.width},
                                      {"length", b.panels.length},
                                      {"thickness", b.panels.thickness},
                                      {"offset", b.panels.offset},
                                      {"axis", b.panels.axis + 1}})}});
    }
    return Json();
}

Json frame_json(const AttitudeSolution& s, const AttitudePanel& p, double T) {
    Json axes = Json::array(), along = Json::array();
    for (int r = 1; r <= 3; ++r) {
        const auto a = std::size_t(s.axis_of_rank[std::size_t(r - 1)]);
        axes.push_back(Json::array({p.R[0][a], p.R[1][a], p.R[2][a]}));
        along.push_back(p.R[2][a]);
    }
    return Json::object({{"t", p.t},
                         {"t_over_T", p.t / T},
                         {"omega", detail::vec_json(p.omega)},
                         {"axes", std::move(axes)},
                         {"along_L", std::move(along)}});
}

Json body_json(const AttitudeBodyResult& r) {
    const AttitudeSolution& s = *r.solution;
    const AttitudeBody& b = s.body;
    const core::TorqueFreeBody& body = s.attitude.body();
    const AttitudeCheck& c = r.check;
    Json principal = Json::array(), frames = Json::array();
    for (int a = 0; a < 3; ++a) principal.push_back(s.rank[std::size_t(a)]);
    for (const AttitudePanel& p : r.panels) frames.push_back(frame_json(s, p, b.T));
    return Json::object({{"label", b.label},
                         {"shape", std::string(to_string(b.shape))},
                         {"parameters", shape_json(b)},
                         {"mass", b.body.mass},
                         {"moments", detail::vec_json(b.body.inertia)},
                         {"principal", std::move(principal)},
                         {"solids", solids_json(b.body)},
                         {"omega0", detail::vec_json(b.omega0)},
                         {"E", body.E()},
                         {"L", s.attitude.angular_momentum()},
                         {"C1", body.C1()},
                         {"C3", body.C3()},
                         {"T", b.T},
                         {"Omega0", body.Omega0()},
                         {"branch", std::string(core::to_string(b.branch))},
                         {"symmetric_top", b.symmetric_top},
                         {"reference_axis", s.attitude.reference_axis()},
                         {"L_drift_exact", c.L_drift_exact},
                         {"L_drift_rk4", c.L_drift_rk4},
                         {"rk4", Json::object({{"dt", c.dt},
                                               {"samples", c.samples},
                                               {"max_angle", c.max_angle},
                                               {"energy_drift", c.energy_drift},
                                               {"norm_drift", c.norm_drift}})},
                         {"frames", std::move(frames)}});
}

// In metres: the view's units times the body's unit (exact).
Json camera_json(const ViewSettings& v, double unit) {
    const render3d::Camera& c = v.camera;
    const render3d::Vec3 eye = c.eye * unit, target = c.target * unit;
    return Json::object({{"azimuth", v.azimuth},
                         {"elevation", v.elevation},
                         {"fov_y_degrees", c.fov_y_degrees},
                         {"eye", Json::array({eye.x, eye.y, eye.z})},
                         {"target", Json::array({target.x, target.y, target.z})},
                         {"aspect", v.aspect}});
}

// The animations of the plan (animation(spec); animation.cpp draws them), the files
// named as the pipeline names them: null for none. The files are made in memory with the
// figure's and written together (an MP4 the build's video module cannot encode fails the
// run, video/README.md), so a JSON written beside them says `written`: true.
Json animation_json(const Experiment& e, const AttitudeSpec& spec) {
    const std::optional<AnimationPlan> plan = animation(spec);
    if (!plan) return Json();
    const std::vector<std::string> names = animation_names(e);
    Json files = Json::array();
    for (std::size_t i = 0; i < plan->formats.size(); ++i)
        files.push_back(Json::object({{"name", names.at(i)},
                                      {"format", std::string(to_string(plan->formats[i]))},
                                      {"frames", plan->frames},
                                      {"fps", plan->fps},
                                      {"width", plan->width},
                                      {"height", plan->height}}));
    return Json::object(
        {{"periods", spec.animation_periods}, {"written", true}, {"files", std::move(files)}});
}

// ---- the drawing ----

// One panel's piece of the ω row: three lines, a marker at t_i, the step's range on a
// time axis of its own.
void draw_omega_piece(plot::Axes& ax, const AttitudeSolution& s, const AttitudeSpec& spec, int i,
                      const AttitudePanel& p, double top, const plot::Style& style) {
    const double step = spec.periods * s.body.T / spec.frames;
    for (int r = 1; r <= 3; ++r) {
        const auto a = std::size_t(s.axis_of_rank[std::size_t(r - 1)]);
        auto& line = ax.line(p.piece.t, p.piece.omega[a]);
        line.color = detail::rank_colour(r, style);
        line.width = 0.9 * style.lines.width;
        auto& m = ax.markers({p.t}, {p.omega[a]});
        m.color = detail::rank_colour(r, style);
        m.size = 1.2 * style.lines.marker_size;
    }
    ax.hline(0);
    auto& v = ax.vline(p.t);
    v.dash = plot::dash::dotted();
    ax.x.min = i * step;
    ax.x.max = (i + 1) * step;
    ax.x.margin = 0;
    ax.y.min = -top;
    ax.y.max = top;
    ax.grid = false;
    ax.legend.show = false;
    if (i != 0) ax.y.tick_labels_shown = false;
}

// The legend of the colours, beside the top-right view: the arrows and the ω lines of an
// axis share its colour.
void add_legend(plot::Axes& ax, const AttitudeSpec& spec, const plot::Style& style) {
    for (int r = 1; r <= 3; ++r)
        ax.line({nan}, {nan}, detail::axis_name(r)).color = detail::rank_colour(r, style);
    ax.line({nan}, {nan}, plot::italic("L") + " (fixed in space)").color = style.text;
    if (spec.trail > 0) {
        auto& l = ax.line({nan}, {nan}, fmt::format("trail of the axis-{} tip", spec.trail));
        const plot::Color c = detail::rank_colour(spec.trail, style);  // as the tube: 35% colour
        l.color = plot::Color{0.35 * c.r + 0.65, 0.35 * c.g + 0.65, 0.35 * c.b + 0.65, 1};
        l.width = 2.5 * style.lines.width;
    }
    ax.legend.show = true;
    ax.legend.position = plot::LegendPos::outside_right;
}

// Body b's filmstrip: a view per panel, the time under it, its piece of the ω row.
void draw_body(plot::Figure& fig, const AttitudeSpec& spec, const AttitudeBodyResult& r, int b,
               const plot::Style& style) {
    const AttitudeSolution& s = *r.solution;
    const ViewSettings view = detail::view_settings(spec, r.camera);
    const int n = spec.frames;
    for (int i = 0; i < n; ++i) {
        const AttitudePanel& p = r.panels[std::size_t(i)];
        const std::vector<render3d::Vec3> trail =
            detail::trail_to(s, spec.trail, r.trail_t, r.trail, p.t, p.R);
        auto scene = std::make_shared<const render3d::Scene>(
            detail::attitude_scene(s, p.R, trail, view, style));
        plot::Axes& ax = panel_of(fig, spec, b, 0, i);
        detail::draw_view(ax, std::move(scene), detail::view_labels(s, p.R, view, style),
                          view.aspect, style);
        ax.x.label = time_text(i, n, spec.periods, true);
        if (i == 0) ax.y.label = detail::body_title(s.body, b, true);
        if (spec.omega_row) {
            plot::Axes& w = panel_of(fig, spec, b, 1, i);
            draw_omega_piece(w, s, spec, i, p, r.top, style);
            if (i == 0) {
                w.y.label = detail::unit_label(plot::italic("ω"), spec, "rad/s");
                w.x.label = detail::unit_label(plot::italic("t"), spec, "s");
            }
        }
    }
}

}  // namespace

AttitudeResult compute(const Experiment&, const AttitudeSpec& spec) {
    AttitudeResult r;
    for (const AttitudeBody& body : spec.bodies) r.bodies.push_back(compute_body(spec, body));
    return r;
}

Json figure_data(const Experiment& e, const AttitudeSpec& spec, const AttitudeResult& r) {
    Json bodies = Json::array(), cameras = Json::array();
    for (const AttitudeBodyResult& b : r.bodies) {
        bodies.push_back(body_json(b));
        cameras.push_back(camera_json(detail::view_settings(spec, b.camera), b.solution->unit));
    }
    return Json::object({{"frames", spec.frames},
                         {"periods", spec.periods},
                         {"frame_times", "t_i = (i + 1/2) periods T / frames"},
                         {"trail", spec.trail},
                         {"omega_row", spec.omega_row},
                         {"arrangement", std::string(to_string(spec.arrangement))},
                         {"tolerance", e.figure.tolerance},
                         {"cameras", std::move(cameras)},
                         {"bodies", std::move(bodies)},
                         {"animation", animation_json(e, spec)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const AttitudeSpec& spec,
                                   const AttitudeResult& r) {
    std::vector<Metric> out;
    for (std::size_t b = 0; b < r.bodies.size(); ++b) {
        const AttitudeCheck& c = r.bodies[b].check;
        const std::string name = detail::body_title(spec.bodies[b], int(b), false);
        out.push_back({name + ": exact vs RK4 attitude, angle of R_exactᵀ R_rk4 (rad)", c.max_angle,
                       e.figure.tolerance, c.energy_drift});
    }
    return out;
}

plot::Figure draw(const Experiment& e, const AttitudeSpec& spec, const AttitudeResult& r,
                  const plot::Style& style) {
    const int nb = int(r.bodies.size()), n = spec.frames;
    const bool by_rows = spec.arrangement == AttitudeArrangement::rows;
    const FilmstripGrid grid = filmstrip_grid(spec);
    plot::Figure fig = detail::make_figure(e, style, grid.rows, grid.cols, grid.rows * grid.cols);
    for (int b = 0; b < nb; ++b) draw_body(fig, spec, r.bodies[std::size_t(b)], b, style);
    add_legend(panel_of(fig, spec, by_rows ? 0 : nb - 1, 0, n - 1), spec, style);
    return fig;
}

}  // namespace quartic::report
