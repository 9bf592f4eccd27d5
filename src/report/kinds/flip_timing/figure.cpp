// SPDX-License-Identifier: BSD-3-Clause
// The timing of the Dzhanibekov flip (sec:spacecraft, "The intermediate component has no
// DC bias") against the distance δ = 1 − C3/C1 to the separatrix, on a log axis: the flip
// interval T/2 (eq:Dzhanibekov_period), with its separatrix asymptote
// 2 ln(4/√δ)/√C1 (K(k) ≈ ln(4/k'), DLMF 19.12.1), and the plateau fraction of the
// intermediate rate; spectral lines, RK4 dots (core/flip_timing.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "core/flip_timing.hpp"
#include "core/harmonic_map.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/flip_timing/spec.hpp"

namespace quartic::report {
namespace {

// Spectral points per RK4 point on the line (the series is cheap; RK4 is not).
constexpr int line_density = 8;

const std::string delta = plot::italic("δ");

using Curves = FlipTimingCurves;

Curves curves_of(const std::vector<core::FlipTimingPoint>& pts, bool rk4) {
    Curves c;
    for (const core::FlipTimingPoint& p : pts) {
        c.distance.push_back(p.distance);
        c.flip.push_back(rk4 ? p.rk4.flip_interval : p.spectral.flip_interval);
        c.plateau.push_back(rk4 ? p.rk4.plateau_fraction : p.spectral.plateau_fraction);
    }
    return c;
}

void frame(plot::Axes& ax, const FlipTimingSpec& spec) {
    ax.x.scale = plot::Scale::log;
    ax.x.min = spec.distance_range.lo;
    ax.x.max = spec.distance_range.hi;
    ax.x.label = "distance to the separatrix " + delta + " = 1 " + plot::minus_sign + " " +
                 plot::italic("C") + "₃/" + plot::italic("C") + "₁";
    ax.legend.position = plot::LegendPos::upper_right;
}

void draw_curves(plot::Axes& ax, const std::vector<double>& x, const std::vector<double>& line,
                 const Curves* rk4, const std::vector<double>& dots, const plot::Style& style) {
    ax.line(x, line, "spectral").color = style.cycle[0];
    if (!rk4) return;
    auto& m = ax.markers(rk4->distance, dots, "RK4");
    m.color = style.cycle[3];
}

// 2 ln(4/√δ)/√C1, the flip interval's logarithmic growth towards the separatrix.
void draw_asymptote(plot::Axes& ax, const std::vector<double>& x, const std::vector<double>& y,
                    const plot::Style& style) {
    auto& l = ax.line(x, y, "2 ln(4/√" + delta + ")/√" + plot::italic("C") + "₁");
    l.color = style.text;
    l.width = 0.8 * style.lines.width;
    l.dash = plot::dash::dashed();
}

void rk4_errors(FlipTimingResult& r) {
    for (const core::FlipTimingPoint& p : r.points) {
        r.max_relative_flip_error = std::max(
            r.max_relative_flip_error,
            std::abs(p.rk4.flip_interval - p.spectral.flip_interval) / p.spectral.flip_interval);
        r.max_plateau_error = std::max(
            r.max_plateau_error, std::abs(p.rk4.plateau_fraction - p.spectral.plateau_fraction));
        r.energy_drift = std::max(r.energy_drift, p.rk4.energy_drift);
    }
}

Json points_json(const std::vector<core::FlipTimingPoint>& pts, bool rk4) {
    Json out = Json::array();
    for (const core::FlipTimingPoint& p : pts) {
        Json o = Json::object({{"distance", p.distance},
                               {"T", p.T},
                               {"flip_interval", p.spectral.flip_interval},
                               {"plateau_fraction", p.spectral.plateau_fraction}});
        if (rk4)
            o.set("rk4", Json::object({{"flip_interval", p.rk4.flip_interval},
                                       {"plateau_fraction", p.rk4.plateau_fraction},
                                       {"dt", p.rk4.dt},
                                       {"energy_drift", p.rk4.energy_drift},
                                       {"zero_crossings", p.rk4.zero_crossings}}));
        out.push_back(std::move(o));
    }
    return out;
}

Json line_json(const Curves& c) {
    Json d = Json::array(), f = Json::array(), p = Json::array();
    for (std::size_t i = 0; i < c.distance.size(); ++i) {
        d.push_back(c.distance[i]);
        f.push_back(c.flip[i]);
        p.push_back(c.plateau[i]);
    }
    return Json::object({{"distance", std::move(d)},
                         {"flip_interval", std::move(f)},
                         {"plateau_fraction", std::move(p)}});
}

}  // namespace

FlipTimingResult compute(const Experiment&, const FlipTimingSpec& spec) {
    core::FlipTimingOptions options;
    options.C1 = spec.C1;
    options.moments = spec.moments;
    options.level = spec.level;
    const Interval range = spec.distance_range;
    FlipTimingResult r;
    r.line = curves_of(
        core::flip_timing_curve(
            core::log_grid(range.lo, range.hi, line_density * (spec.samples - 1) + 1), options),
        false);
    const double C1 = spec.C1;
    r.asymptote = detail::sampled(
        r.line.distance, [C1](double d) { return 2 * std::log(4 / std::sqrt(d)) / std::sqrt(C1); });
    options.steps_per_period = spec.rk4 ? spec.rk4_steps : 0;
    r.points = core::flip_timing_curve(core::log_grid(range.lo, range.hi, spec.samples), options);
    r.rk4 = curves_of(r.points, true);
    if (spec.rk4) rk4_errors(r);
    return r;
}

Json figure_data(const Experiment&, const FlipTimingSpec& spec, const FlipTimingResult& r) {
    Json data =
        Json::object({{"C1", spec.C1},
                      {"moments", Json::array({spec.moments[0], spec.moments[1], spec.moments[2]})},
                      {"plateau_level", spec.level},
                      {"rk4_steps", spec.rk4 ? spec.rk4_steps : 0},
                      {"points", points_json(r.points, spec.rk4)},
                      {"spectral_line", line_json(r.line)}});
    if (spec.rk4) {
        data.set("max_relative_flip_error", r.max_relative_flip_error);
        data.set("max_plateau_error", r.max_plateau_error);
    }
    return data;
}

std::vector<Metric> figure_metrics(const Experiment& e, const FlipTimingSpec& spec,
                                   const FlipTimingResult& r) {
    if (!spec.rk4) return {};
    return {{"flip interval T/2: RK4 vs spectral, max relative", r.max_relative_flip_error,
             e.figure.tolerance, r.energy_drift},
            {"plateau fraction: RK4 − spectral, max", r.max_plateau_error, e.figure.tolerance,
             r.energy_drift}};
}

plot::Figure draw(const Experiment& e, const FlipTimingSpec& spec, const FlipTimingResult& r,
                  const plot::Style& style) {
    const Curves* dots = spec.rk4 ? &r.rk4 : nullptr;
    plot::Figure fig = detail::make_figure(e, style, 1, 2, 2);
    plot::Axes& left = fig.panel(0, 0);
    frame(left, spec);
    left.title = "Flip interval";
    left.y.label = "flip interval " + plot::italic("T") + "/2";
    draw_asymptote(left, r.line.distance, r.asymptote, style);
    draw_curves(left, r.line.distance, r.line.flip, dots, r.rk4.flip, style);

    plot::Axes& right = fig.panel(0, 1);
    frame(right, spec);
    right.title = "Plateau of the intermediate rate";
    right.y.label =
        fmt::format("fraction of the period with |{}₂| ≥ {} max|{}₂|", plot::italic("ω"),
                    detail::number_text(spec.level), plot::italic("ω"));
    right.y.min = 0;
    right.y.max = 1;
    draw_curves(right, r.line.distance, r.line.plateau, dots, r.rk4.plateau, style);
    return fig;
}

}  // namespace quartic::report
