// SPDX-License-Identifier: BSD-3-Clause
// Spectral series (eq:spectral_osc, eq:proof_freq_sols) against RK4, one panel per case
// over `periods` periods, the area to zero shaded so that the DC term Ω0/ζ of the trapped
// (+1,-1) branch shows.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/motion.hpp"
#include "core/rk4.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/rk4_check.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/validation/spec.hpp"

namespace quartic::report {
namespace {

using detail::number_text;
using detail::symbol;

// The paper's canonical initial condition (Section 3): class 1 and the harmonic
// archetype (sqrt A1, 0), class 2 (0, sqrt(2E)); or the case's own state.
State start_of(const ValidationCase& c, const core::SpectralParams& p) {
    if (c.start) return *c.start;
    if (p.kind.spectral_class == 2) return {0, std::sqrt(2 * p.energy)};
    return {std::sqrt(p.A1), 0};
}

core::Motion motion_of(const ValidationCase& c) {
    return c.start ? core::Motion::from_state(c.quartic, c.start->x0, c.start->v0)
                   : core::Motion::canonical(c.quartic, c.energy);
}

// "(+1, −1): ε = −0.25", "c₄ = 0.5, c₂ = −1: E = 0.25", "(+1, −1): x₀ = 0.5, v₀ = 0";
// a case's label replaces it in the panel title.
std::string case_text(const ValidationCase& c, bool markup, double font_pt) {
    const std::string u = detail::potential_text(c.quartic, c.backbone, markup, font_pt);
    if (c.start)
        return fmt::format("{}: {} = {}, {} = {}", u, detail::indexed("x", 0, markup, font_pt),
                           number_text(c.start->x0), detail::indexed("v", 0, markup, font_pt),
                           number_text(c.start->v0));
    return fmt::format("{}: {} = {}", u, symbol(c.backbone ? "ε" : "E", markup),
                       number_text(c.energy, c.backbone));
}

// Ticks at the half periods when they are few, else at whole periods, in units of T
// (the x axis is t/T).
void period_ticks(plot::Axis& x, double periods) {
    const double step = periods <= 2 ? 0.5 : periods <= 8 ? 1 : std::ceil(periods / 8);
    for (double v = 0; v <= periods * (1 + 1e-12); v += step) {
        x.ticks.push_back(v);
        const std::string T = plot::italic("T");
        if (v == 0)
            x.tick_labels.push_back("0");
        else if (v == 0.5)
            x.tick_labels.push_back(T + "/2");
        else if (v == 1)
            x.tick_labels.push_back(T);
        else if (std::floor(v) == v)
            x.tick_labels.push_back(number_text(v) + T);
        else
            x.tick_labels.push_back(number_text(2 * v) + T + "/2");
    }
}

// The DC term Ω0/ζ of the k > 1 branch (eq:proof_freq_sols) as a dotted line, named
// above the lowest point of the curve, where the line runs clear of it (a short name:
// the curve rises to the line within a fraction of a period).
void mark_dc(plot::Axes& ax, const std::vector<double>& x, const std::vector<double>& q, double dc,
             double periods, const plot::Style& style) {
    auto& line = ax.line({0, periods}, {dc, dc});
    line.dash = plot::dash::dotted();
    line.role = "dc";
    line.color = style.text;
    line.width = 0.8 * style.lines.width;
    const auto low =
        dc > 0 ? std::min_element(q.begin(), q.end()) : std::max_element(q.begin(), q.end());
    auto& t = ax.text(x[std::size_t(low - q.begin())], dc, "DC");
    t.halign = plot::HAlign::center;
    t.valign = dc > 0 ? plot::VAlign::bottom : plot::VAlign::top;
}

ValidationOutcome compute_case(const ValidationCase& c, const ValidationSpec& spec) {
    const core::Motion m = motion_of(c);
    const core::SpectralParams& p = m.params();
    ValidationOutcome o;
    o.name = case_text(c, false, 0);
    o.start = start_of(c, p);
    o.time_shift = m.time_shift();
    o.sign = m.sign();
    o.params = p;
    if (m.series()) o.terms = m.series()->terms();
    o.dt = spec.dt.value_or(c.default_dt);
    const double T = p.T, span = spec.periods * T;
    const auto line_t = core::linear_grid(0, span, spec.samples);
    const auto marker_t = core::linear_grid(0, span, spec.markers);
    const auto position = [&m](double t) { return m.position(t); };
    const detail::Comparison cmp = detail::compare_with_rk4(
        c.quartic, o.start.x0, o.start.v0, detail::merged(line_t, marker_t), o.dt, position);
    const auto per_period = [T](std::vector<double> t) {
        for (double& v : t) v /= T;
        return t;
    };
    o.x = per_period(line_t);
    o.q = detail::sampled(line_t, position);
    const detail::Samples rk4 = detail::rk4_at(cmp, marker_t);
    o.rk4_x = per_period(rk4.t);
    o.rk4_q = rk4.x;
    if (p.dc != 0) o.dc = m.sign() * p.dc;
    o.rk4_samples = cmp.t.size();
    o.max_error = cmp.max_error;
    o.energy_drift = cmp.rk4.energy_drift;
    return o;
}

void draw_case(plot::Axes& ax, const ValidationCase& c, const ValidationOutcome& o,
               const ValidationSpec& spec, const plot::Style& style) {
    ax.title =
        c.label.empty() ? case_text(c, true, style.font.title) : plot::escape_markup(c.label);
    ax.area(o.x, o.q, 0).color = style.cycle[2];
    ax.line(o.x, o.q, "Spectral series").color = style.cycle[0];
    auto& dots = ax.markers(o.rk4_x, o.rk4_q, "RK4");
    dots.color = style.cycle[3];
    dots.size = 0.8 * style.lines.marker_size;
    if (o.dc != 0) mark_dc(ax, o.x, o.q, o.dc, spec.periods, style);
    ax.hline(0);
    ax.x.min = 0;
    ax.x.max = spec.periods;
    ax.x.margin = 0;
    period_ticks(ax.x, spec.periods);
}

Json case_json(const ValidationCase& c, const ValidationOutcome& o, double tolerance) {
    return Json::object({{"label", c.label},
                         {"case", o.name},
                         {"start", detail::state_json(o.start.x0, o.start.v0)},
                         {"time_shift", o.time_shift},
                         {"sign", o.sign},
                         {"params", spectral_params_json(o.params, o.terms)},
                         {"harmonics_used", o.terms.size()},
                         {"dt", o.dt},
                         {"rk4_samples", o.rk4_samples},
                         {"max_error", o.max_error},
                         {"energy_drift", o.energy_drift},
                         {"passed", o.max_error <= tolerance}});
}

}  // namespace

ValidationResult compute(const Experiment&, const ValidationSpec& spec) {
    ValidationResult r;
    for (const ValidationCase& c : spec.cases) r.cases.push_back(compute_case(c, spec));
    return r;
}

Json figure_data(const Experiment& e, const ValidationSpec& spec, const ValidationResult& r) {
    Json cases = Json::array();
    for (std::size_t i = 0; i < r.cases.size(); ++i)
        cases.push_back(case_json(spec.cases[i], r.cases[i], e.figure.tolerance));
    return detail::cases_data({{"periods", spec.periods}}, spec.samples, spec.markers,
                              e.figure.tolerance, std::move(cases));
}

std::vector<Metric> figure_metrics(const Experiment& e, const ValidationSpec&,
                                   const ValidationResult& r) {
    std::vector<Metric> metrics;
    for (const ValidationOutcome& o : r.cases)
        metrics.push_back(
            {o.name + ": spectral − RK4", o.max_error, e.figure.tolerance, o.energy_drift});
    return metrics;
}

plot::Figure draw(const Experiment& e, const ValidationSpec& spec, const ValidationResult& r,
                  const plot::Style& style) {
    const int n = int(spec.cases.size());
    const detail::Grid g = detail::grid_for(n, spec.columns);
    plot::Figure fig = detail::make_figure(e, style, g.rows, g.cols, n);
    fig.share_x = true;
    // Backbone time is τ (eq:unit_scaling); one label for the shared axis.
    const bool backbone = std::all_of(spec.cases.begin(), spec.cases.end(),
                                      [](const ValidationCase& c) { return c.backbone; });
    for (std::size_t i = 0; i < spec.cases.size(); ++i) {
        plot::Axes& ax = fig.panels[i];
        ax.x.label = symbol(backbone ? "τ" : "t", true);
        draw_case(ax, spec.cases[i], r.cases[i], spec, style);
        ax.legend.show = false;
    }
    // One legend for all panels, beside the first row (no panel has room inside).
    plot::Axes& last_in_row = fig.panel(0, g.cols - 1);
    last_in_row.legend.show = true;
    last_in_row.legend.position = plot::LegendPos::outside_right;
    return fig;
}

}  // namespace quartic::report
