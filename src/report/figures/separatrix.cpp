// The separatrices as the continuum limit (eq:spectral_sep): the Fourier integral of the
// density C(Ω) or S(Ω) against the closed forms sqrt(A1) sech(Ω_L t) and
// sqrt(A1) tanh(Ω_L t) (eq:proof_sep_transform) and against RK4 started on the closed
// form at t = 0.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rk4.hpp"
#include "core/separatrix.hpp"
#include "core/spectral.hpp"
#include "plot/markup.hpp"
#include "report/figures/builders.hpp"
#include "report/figures/common.hpp"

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

struct CaseOutcome {
    std::vector<Metric> metrics;
    Json json;
};

CaseOutcome draw_case(plot::Axes& ax, const SeparatrixCase& c, const SeparatrixSpec& spec,
                      double tolerance, const plot::Style& style) {
    const double E = core::separatrix_energy(c.quartic);
    const core::SpectralParams p = core::spectral_params(c.quartic, E);
    const auto closed = [&p](double t) { return core::separatrix_closed_form(p, t); };
    // The closed form's state at t = 0: (sqrt A1, 0) for sech, (0, sqrt(A1) Ω_L) for tanh.
    const double x0 = closed(0), v0 = core::separatrix_closed_form_derivative(p, 0);
    const double dt = spec.dt.value_or(c.default_dt);

    const auto line_t = core::linear_grid(0, spec.t_end, spec.samples);
    const auto marker_t = core::linear_grid(0, spec.t_end, spec.markers);
    core::ContinuumIntegral integral(p);
    const auto q_integral =
        detail::sampled(line_t, [&integral](double t) { return integral.value(t); });
    const auto q_closed = detail::sampled(line_t, closed);
    const double integral_error = detail::max_abs_difference(q_integral, q_closed);
    const detail::Comparison rk4 =
        detail::compare_with_rk4(c.quartic, x0, v0, detail::merged(line_t, marker_t), dt, closed);

    ax.title =
        c.label.empty() ? case_text(c, E, true, style.font.title) : plot::escape_markup(c.label);
    ax.area(line_t, q_integral, 0).color = style.cycle[2];
    auto& spectral = ax.line(line_t, q_integral, "Spectral");
    spectral.color = style.cycle[0];
    spectral.width = 1.6 * style.lines.width;  // under the thin dashed closed form
    auto& cf = ax.line(line_t, q_closed, "Closed form");
    cf.color = style.text;
    cf.width = 0.55 * style.lines.width;
    cf.dash = plot::dash::dashed();
    const detail::Samples numerical = detail::rk4_at(rk4, marker_t);
    auto& dots = ax.markers(numerical.t, numerical.x, "Numerical");
    dots.color = style.cycle[3];
    dots.size = 0.8 * style.lines.marker_size;
    ax.hline(0);
    ax.x.min = 0;
    ax.x.max = spec.t_end;
    // The range of the separatrix itself: RK4 dots that have left it are clipped.
    const auto [lo, hi] = std::minmax_element(q_closed.begin(), q_closed.end());
    ax.y.min = std::min(0.0, *lo);
    ax.y.max = std::max(0.0, *hi) + 0.08 * (std::max(0.0, *hi) - std::min(0.0, *lo));

    // The metric's name without the "Separatrix: " of the title (the table names the figure).
    const std::string name = case_text(c, E, false, 0).substr(std::string("Separatrix: ").size());
    CaseOutcome out;
    out.metrics.push_back(
        {name + ": continuum integral − closed form", integral_error, tolerance, 0});
    out.metrics.push_back(
        {name + ": RK4 − closed form", rk4.max_error, tolerance, rk4.rk4.energy_drift});
    out.json = Json::object({{"label", c.label},
                             {"case", name},
                             {"energy", E},
                             {"start", detail::state_json(x0, v0)},
                             {"params", spectral_params_json(p, {})},
                             {"dt", dt},
                             {"rk4_compensated", rk4.rk4.compensated},
                             {"rk4_samples", rk4.t.size()},
                             {"integral_max_error", integral_error},
                             {"rk4_max_error", rk4.max_error},
                             {"rk4_departs_after", departure(rk4, tolerance)},
                             {"rk4_runaway_after", rk4.runaway_after},
                             {"energy_drift", rk4.rk4.energy_drift}});
    return out;
}

}  // namespace

BuiltFigure build_figure(const Experiment& e, const SeparatrixSpec& spec,
                         const plot::Style& style) {
    const int n = int(spec.cases.size());
    BuiltFigure out;
    out.figure = detail::make_figure(e, style, n, 1, n);
    out.figure.share_x = true;
    const bool backbone = std::all_of(spec.cases.begin(), spec.cases.end(),
                                      [](const SeparatrixCase& c) { return c.backbone; });
    Json cases = Json::array();
    for (int i = 0; i < n; ++i) {
        out.figure.panels[std::size_t(i)].x.label = symbol(backbone ? "τ" : "t", true);
        CaseOutcome r = draw_case(out.figure.panels[std::size_t(i)], spec.cases[std::size_t(i)],
                                  spec, e.figure.tolerance, style);
        out.figure.panels[std::size_t(i)].legend.show = i == 0;
        for (Metric& m : r.metrics) out.metrics.push_back(std::move(m));
        cases.push_back(std::move(r.json));
    }
    out.data = detail::cases_data({{"t_end", spec.t_end}}, spec.samples, spec.markers,
                                  e.figure.tolerance, std::move(cases));
    return out;
}

}  // namespace quartic::report
