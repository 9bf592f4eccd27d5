// SPDX-License-Identifier: BSD-3-Clause
// The separatrices as the continuum limit (eq:spectral_sep): the Fourier integral of the
// density C(Ω) or S(Ω) against the closed forms sqrt(A1) sech(Ω_L t) and
// sqrt(A1) tanh(Ω_L t) (eq:proof_sep_transform) and against RK4 started on the closed
// form at t = 0.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/rk4.hpp"
#include "core/separatrix.hpp"
#include "core/spectral.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/rk4_check.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/separatrix/spec.hpp"

namespace quartic::report {
namespace {

using detail::symbol;

// "Separatrix: (σ, γ) = (+1, −1), ε = 0" or "Separatrix: c₄ = 1, c₂ = −2, E = 0".
std::string case_text(const SeparatrixCase& c, double energy, bool markup, double font_pt) {
    const std::string u = detail::potential_text(c.quartic, c.backbone, markup, font_pt);
    const std::string head =
        c.backbone ? fmt::format("({}, {}) = {}", symbol("σ", markup), symbol("γ", markup), u) : u;
    std::string value = detail::number_text(energy);
    if (c.backbone && energy == 0.5) value = "½";
    return "Separatrix: " + head + ", " + symbol(c.backbone ? "ε" : "E", markup) + " = " + value;
}

// The first time at which RK4 is further than `tolerance` from the closed form (round-off
// at the barrier top grows like e^{Ω_L t} until the motion leaves the separatrix); NaN
// when it stays within.
double departure(const detail::Comparison& c, double tolerance) {
    for (std::size_t i = 0; i < c.t.size(); ++i)
        if (std::abs(c.rk4.x[i] - c.reference[i]) > tolerance) return c.t[i];
    return std::isfinite(c.runaway_after) ? c.runaway_after : std::nan("");
}

SeparatrixOutcome compute_case(const SeparatrixCase& c, const SeparatrixSpec& spec,
                               const std::vector<double>& line_t, double tolerance) {
    SeparatrixOutcome o;
    o.energy = core::separatrix_energy(c.quartic);
    const core::SpectralParams p = core::spectral_params(c.quartic, o.energy);
    o.params = p;
    const auto closed = [&p](double t) { return core::separatrix_closed_form(p, t); };
    // The closed form's state at t = 0: (sqrt A1, 0) for sech, (0, sqrt(A1) Ω_L) for tanh.
    o.x0 = closed(0);
    o.v0 = core::separatrix_closed_form_derivative(p, 0);
    o.dt = spec.dt.value_or(c.default_dt);
    const auto marker_t = core::linear_grid(0, spec.t_end, spec.markers);
    core::ContinuumIntegral integral(p);
    o.q_integral = detail::sampled(line_t, [&integral](double t) { return integral.value(t); });
    o.q_closed = detail::sampled(line_t, closed);
    o.integral_error = detail::max_abs_difference(o.q_integral, o.q_closed);
    const detail::Comparison rk4 = detail::compare_with_rk4(
        c.quartic, o.x0, o.v0, detail::merged(line_t, marker_t), o.dt, closed);
    const detail::Samples numerical = detail::rk4_at(rk4, marker_t);
    o.rk4_t = numerical.t;
    o.rk4_x = numerical.x;
    o.rk4_compensated = rk4.rk4.compensated;
    o.rk4_samples = rk4.t.size();
    o.rk4_max_error = rk4.max_error;
    o.rk4_departs_after = departure(rk4, tolerance);
    o.rk4_runaway_after = rk4.runaway_after;
    o.energy_drift = rk4.rk4.energy_drift;
    // The name without the "Separatrix: " of the title (the table names the figure).
    o.name = case_text(c, o.energy, false, 0).substr(std::string("Separatrix: ").size());
    return o;
}

void draw_case(plot::Axes& ax, const SeparatrixCase& c, const SeparatrixOutcome& o,
               const std::vector<double>& line_t, const SeparatrixSpec& spec,
               const plot::Style& style) {
    ax.title = c.label.empty() ? case_text(c, o.energy, true, style.font.title)
                               : plot::escape_markup(c.label);
    ax.area(line_t, o.q_integral, 0).color = style.cycle[2];
    auto& spectral = ax.line(line_t, o.q_integral, "Spectral");
    spectral.color = style.cycle[0];
    spectral.width = 1.6 * style.lines.width;  // under the thin dashed closed form
    auto& cf = ax.line(line_t, o.q_closed, "Closed form");
    cf.color = style.text;
    cf.width = 0.55 * style.lines.width;
    cf.dash = plot::dash::dashed();
    auto& dots = ax.markers(o.rk4_t, o.rk4_x, "RK4");
    dots.color = style.cycle[3];
    dots.size = 0.8 * style.lines.marker_size;
    ax.hline(0);
    ax.x.min = 0;
    ax.x.max = spec.t_end;
    // The range of the separatrix itself: RK4 dots that have left it are clipped.
    const auto [lo, hi] = std::minmax_element(o.q_closed.begin(), o.q_closed.end());
    ax.y.min = std::min(0.0, *lo);
    ax.y.max = std::max(0.0, *hi) + 0.08 * (std::max(0.0, *hi) - std::min(0.0, *lo));
}

Json case_json(const SeparatrixCase& c, const SeparatrixOutcome& o) {
    return Json::object({{"label", c.label},
                         {"case", o.name},
                         {"energy", o.energy},
                         {"start", detail::state_json(o.x0, o.v0)},
                         {"params", spectral_params_json(o.params, {})},
                         {"dt", o.dt},
                         {"rk4_compensated", o.rk4_compensated},
                         {"rk4_samples", o.rk4_samples},
                         {"integral_max_error", o.integral_error},
                         {"rk4_max_error", o.rk4_max_error},
                         {"rk4_departs_after", o.rk4_departs_after},
                         {"rk4_runaway_after", o.rk4_runaway_after},
                         {"energy_drift", o.energy_drift}});
}

}  // namespace

SeparatrixResult compute(const Experiment& e, const SeparatrixSpec& spec) {
    SeparatrixResult r;
    r.t = core::linear_grid(0, spec.t_end, spec.samples);
    for (const SeparatrixCase& c : spec.cases)
        r.cases.push_back(compute_case(c, spec, r.t, e.figure.tolerance));
    return r;
}

Json figure_data(const Experiment& e, const SeparatrixSpec& spec, const SeparatrixResult& r) {
    Json cases = Json::array();
    for (std::size_t i = 0; i < r.cases.size(); ++i)
        cases.push_back(case_json(spec.cases[i], r.cases[i]));
    return detail::cases_data({{"t_end", spec.t_end}}, spec.samples, spec.markers,
                              e.figure.tolerance, std::move(cases));
}

std::vector<Metric> figure_metrics(const Experiment& e, const SeparatrixSpec&,
                                   const SeparatrixResult& r) {
    const double tolerance = e.figure.tolerance;
    std::vector<Metric> metrics;
    for (const SeparatrixOutcome& o : r.cases) {
        metrics.push_back(
            {o.name + ": continuum integral − closed form", o.integral_error, tolerance, 0});
        metrics.push_back(
            {o.name + ": RK4 − closed form", o.rk4_max_error, tolerance, o.energy_drift});
    }
    return metrics;
}

plot::Figure draw(const Experiment& e, const SeparatrixSpec& spec, const SeparatrixResult& r,
                  const plot::Style& style) {
    const int n = int(spec.cases.size());
    plot::Figure fig = detail::make_figure(e, style, n, 1, n);
    fig.share_x = true;
    const bool backbone = std::all_of(spec.cases.begin(), spec.cases.end(),
                                      [](const SeparatrixCase& c) { return c.backbone; });
    for (std::size_t i = 0; i < spec.cases.size(); ++i) {
        plot::Axes& ax = fig.panels[i];
        ax.x.label = symbol(backbone ? "τ" : "t", true);
        draw_case(ax, spec.cases[i], r.cases[i], r.t, spec, style);
        ax.legend.show = i == 0;
    }
    return fig;
}

}  // namespace quartic::report
