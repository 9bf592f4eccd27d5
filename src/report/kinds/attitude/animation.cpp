// SPDX-License-Identifier: BSD-3-Clause
// The animations of an attitude experiment (issue 8, item 5), the kind's animation
// capability (kinds/animation.hpp): `animation_frames` frames over `animation_periods`
// periods of each body, t_k = k span / (frames - 1). Each frame is a plot::Figure of
// `animation_width` x `animation_height` pixels: per body, the 3D view on the left
// (view.hpp: the body at R(t_k), its axes, L fixed, the trail of one axis tip from 0 to
// t_k) and ω1, ω2, ω3(t) traced from 0 up to t_k on the right, over the whole span's axis
// so that the curve grows from frame to frame. A frame depends on k alone, so the
// pipeline draws them on several threads and encodes them in order.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "plot/layout.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/kinds/attitude/spec.hpp"
#include "report/kinds/attitude/view.hpp"

namespace quartic::report {
namespace detail {

AttitudeClip animation_clip(const AttitudeSpec& spec, const AttitudeSolution& s) {
    AttitudeClip clip;
    clip.span = spec.animation_periods * s.body.T;
    for (int k = 0; k < spec.animation_frames; ++k)
        clip.t.push_back(clip.span * k / (spec.animation_frames - 1));
    if (spec.trail > 0) {
        clip.trail_t = trail_times(s, clip.span);
        clip.trail = tip_path(s, spec.trail, clip.trail_t);
    }
    clip.line = omega_curve(s, core::linear_grid(0, clip.span, std::max(spec.samples, 2)));
    clip.top = 1.12 * std::max(largest_rate(clip.line), 1e-300);
    std::vector<core::Matrix3> R(clip.t.size());
    s.attitude.rotations(clip.t, R);
    clip.camera = fit_camera(s, view_settings(spec), R, clip.trail);
    return clip;
}

}  // namespace detail

namespace {

using detail::AttitudeSolution;

// Body b's view at t: the body at R(t) and the trail up to t.
void draw_frame_view(plot::Axes& ax, const AttitudeSpec& spec, const AttitudeBodyResult& body,
                     int b, double t, const plot::Style& style) {
    const AttitudeSolution& s = *body.solution;
    const AttitudeClip& clip = *body.clip;
    const detail::ViewSettings view = detail::view_settings(spec, clip.camera);
    const core::Matrix3 R = s.attitude.rotation(t);
    const std::vector<render3d::Vec3> trail =
        detail::trail_to(s, spec.trail, clip.trail_t, clip.trail, t, R);
    detail::draw_view(
        ax,
        std::make_shared<const render3d::Scene>(detail::attitude_scene(s, R, trail, view, style)),
        detail::view_labels(s, R, view, style), view.aspect, style, detail::frame_samples);
    ax.y.label = plot::escape_markup(detail::body_name(s.body, b));
}

// ω(t) from 0 up to t: at the line's times before t, then at t.
OmegaCurve traced_to(const AttitudeSolution& s, const OmegaCurve& line, double t) {
    std::vector<double> times;
    for (std::size_t i = 0; i < line.t.size() && line.t[i] < t; ++i) times.push_back(line.t[i]);
    times.push_back(t);
    return detail::omega_curve(s, std::move(times));
}

// Body b's ω panel at t: the lines traced so far, a marker at their ends, the first
// body's legend below them in room no curve enters (|ω_i| <= top), so that the panel keeps
// the frame's width; the frame's time, in periods, as its title.
void draw_frame_omega(plot::Axes& w, const AttitudeSpec& spec, const AttitudeBodyResult& body,
                      int b, double t, const std::string& time, const plot::Style& style) {
    const AttitudeSolution& s = *body.solution;
    const AttitudeClip& clip = *body.clip;
    const OmegaCurve traced = traced_to(s, clip.line, t);
    for (int r = 1; r <= 3; ++r) {
        const auto a = std::size_t(s.axis_of_rank[std::size_t(r - 1)]);
        const std::string label = detail::axis_name(r);
        auto& line = w.line(traced.t, traced.omega[a], b == 0 ? label : "");
        line.color = detail::rank_colour(r, style);
        auto& m = w.markers({t}, {traced.omega[a].back()}, b == 0 ? label : "");
        m.color = detail::rank_colour(r, style);
        m.size = 1.4 * style.lines.marker_size;
    }
    w.hline(0);
    w.x.min = 0;
    w.x.max = clip.span;
    w.x.margin = 0;
    w.y.min = -clip.top;  // for the first body, lowered by legend_room
    w.y.max = clip.top;
    w.x.label = detail::unit_label(plot::italic("t"), spec, "s");
    w.y.label = detail::unit_label(plot::italic("ω"), spec, "rad/s");
    w.title = time;
    w.legend.show = b == 0;
    w.legend.position = plot::LegendPos::lower_right;
}

// Room for the first body's legend below its curves: the axis lowered so that y = -top
// lies above the legend's box (its height from the frame's layout, which the y range does
// not change), so that no curve runs under it, whatever the frame's size and bodies.
void legend_room(plot::Figure& fig, double top) {
    const plot::FigureLayout layout = plot::compute_layout(fig);
    const plot::PanelLayout& pl = layout.panels.at(1);  // panel (0, 1)
    if (pl.legend.empty() || !(pl.box.h > 0)) return;
    const double g = std::min(0.6, (pl.legend.h + 6) / pl.box.h);  // its share, 6 pt clear
    fig.panel(0, 1).y.min = -top * (1 + g) / (1 - g);
}

}  // namespace

std::optional<AnimationPlan> animation(const AttitudeSpec& spec) {
    if (spec.animation.empty()) return std::nullopt;
    return AnimationPlan{spec.animation_width, spec.animation_height, spec.animation_frames,
                         spec.animation_fps, spec.animation};
}

// The registry refuses what no writer can take (MP4 with an odd side) for every kind.
void set_animation(AttitudeSpec& spec, const std::vector<AnimationFormat>& formats) {
    spec.animation = formats;
}

plot::Figure animation_frame(const Experiment& e, const AttitudeSpec& spec, const AttitudeResult& r,
                             const plot::Style& style, int k) {
    const int nb = int(r.bodies.size());
    // 8 inches wide whatever the pixel size, so that text keeps its proportion.
    const double dpi = spec.animation_width / 8.0;
    plot::Figure fig(nb, 2, 8, spec.animation_height / dpi);
    fig.dpi = dpi;
    fig.style = style;
    const double f = double(k) / (spec.animation_frames - 1) * spec.animation_periods;
    fig.suptitle = plot::escape_markup(e.figure.title.empty() ? e.name : e.figure.title);
    const std::string time = fmt::format("{} = {:.3f} {}", plot::italic("t"), f, plot::italic("T"));
    for (int b = 0; b < nb; ++b) {
        const AttitudeBodyResult& body = r.bodies[std::size_t(b)];
        const double t = body.clip->t[std::size_t(k)];
        draw_frame_view(fig.panel(b, 0), spec, body, b, t, style);
        draw_frame_omega(fig.panel(b, 1), spec, body, b, t, time, style);
    }
    legend_room(fig, r.bodies.front().clip->top);
    return fig;
}

}  // namespace quartic::report
