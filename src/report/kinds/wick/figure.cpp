// SPDX-License-Identifier: BSD-3-Clause
// Fig. S1, the Wick rotation τ → iτ (Discussion): the real-time solutions of the harmonic
// archetype (0,+1), sqrt(ε) cos(Ω0 τ) and sqrt(ε) sin(Ω0 τ) (eq:simple_harmonic_sols),
// become the bounce sqrt(ε) cosh(Ω0 τ) at energy -ε and the transit sqrt(ε) sinh(Ω0 τ)
// at +ε of (0,-1) (eq:unbound_harmonic_sols), which meet in the separatrix at ε = 0,
// q ∝ cosh + sinh = e^{Ω0 τ}. RK4 on U = -x² checks both branches forward and backward.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "core/rk4.hpp"
#include "core/spectral.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/json.hpp"
#include "report/figures/rk4_check.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/kinds/wick/spec.hpp"

namespace quartic::report {
namespace {

using detail::number_text;

// RK4 step for (0,-1): |U''| = 2, so 1e-3 is 1.4e-3 of the e-folding time; the relative
// error of RK4 on x'' = 2x then stays near 1e-12 over |τ| <= 4.
constexpr double wick_rk4_step = 1e-3;

const std::string tau = plot::italic("τ");
// Ω₀ for text of font_pt points.
std::string omega0(double font_pt) { return detail::indexed("Ω", 0, true, font_pt); }

// "cos(Ω₀τ)" with the amplitude in front when it is not 1, for a legend entry.
std::string branch_text(double amplitude, const std::string& f, const plot::Style& style) {
    return fmt::format("{}{}({}{})", amplitude == 1 ? std::string() : number_text(amplitude) + " ",
                       f, omega0(style.font.legend), tau);
}

// A branch's closed form.
using Solution = std::function<double(double)>;

// The relative error |RK4 - q| / max(|q|, a) of a branch, a its amplitude sqrt(ε):
// relative to |q| where the branch has grown (|q| up to cosh(4√2) ≈ 143 a), and to the
// amplitude where the transit crosses zero.
constexpr double largest_checked = 1e150;

void check_branch(ImaginaryTimeBranch& c, const Solution& q, double amplitude,
                  const std::vector<double>& times, const std::vector<double>& marker_t,
                  const WickSpec& spec) {
    const core::Quartic inverted{0, -1};  // (0,-1): U = -x²
    // Only where the energy v²/2 - x² of the closed form is still a finite double.
    std::vector<double> checked;
    for (double t : times)
        if (std::abs(q(t)) <= largest_checked * amplitude) checked.push_back(t);
    const detail::Comparison cmp =
        detail::compare_with_rk4(inverted, c.x0, c.v0, checked, wick_rk4_step, q);
    for (std::size_t i = 0; i < cmp.t.size(); ++i) {
        const double scale = std::max(std::abs(cmp.reference[i]), amplitude);
        c.max_relative_error =
            std::max(c.max_relative_error, std::abs(cmp.rk4.x[i] - cmp.reference[i]) / scale);
    }
    c.rk4_samples = cmp.rk4.t.size();
    c.energy_drift = cmp.rk4.energy_drift;
    const detail::Samples dots = detail::rk4_at(cmp, marker_t);
    for (std::size_t i = 0; i < dots.t.size(); ++i)
        if (dots.x[i] >= spec.y_range.lo && dots.x[i] <= spec.y_range.hi) {
            c.dots_t.push_back(dots.t[i]);
            c.dots_q.push_back(dots.x[i]);
        }
}

void frame(plot::Axes& ax, const WickSpec& spec, const std::string& title) {
    ax.title = title;
    ax.x.min = spec.t_range.lo;
    ax.x.max = spec.t_range.hi;
    ax.y.min = spec.y_range.lo;
    ax.y.max = spec.y_range.hi;
    ax.x.label = "time " + tau;
    ax.y.label = "displacement " + plot::italic("q");
    ax.hline(0);
    ax.vline(0);
    ax.legend.position = plot::LegendPos::lower_right;
}

}  // namespace

WickResult compute(const Experiment&, const WickSpec& spec) {
    WickResult r;
    const double eps = spec.energy, a = std::sqrt(eps);
    // Ω0 = sqrt(2 c2) of (0,+1) (Discussion: Ω0 = √2).
    const double w = core::spectral_params(core::backbone_quartic({0, 1}), eps).Omega0;
    r.energy = eps;
    r.amplitude = a;
    r.Omega0 = w;
    r.t = core::linear_grid(spec.t_range.lo, spec.t_range.hi, spec.samples);
    const auto marker_t = core::linear_grid(spec.t_range.lo, spec.t_range.hi, spec.markers);
    const auto times = detail::merged(r.t, marker_t);
    const Solution cosh_q = [a, w](double s) { return a * std::cosh(w * s); };
    const Solution sinh_q = [a, w](double s) { return a * std::sinh(w * s); };
    r.cos_q = detail::sampled(r.t, [a, w](double s) { return a * std::cos(w * s); });
    r.sin_q = detail::sampled(r.t, [a, w](double s) { return a * std::sin(w * s); });
    r.cosh_q = detail::sampled(r.t, cosh_q);
    r.sinh_q = detail::sampled(r.t, sinh_q);
    r.separatrix_q = detail::sampled(r.t, [a, w](double s) { return a / 2 * std::exp(w * s); });
    r.branches.resize(2);
    r.branches[0].name = "bounce";
    r.branches[0].x0 = a;
    r.branches[0].energy = -eps;
    r.branches[1].name = "transit";
    r.branches[1].v0 = a * w;
    r.branches[1].energy = eps;
    check_branch(r.branches[0], cosh_q, a, times, marker_t, spec);
    check_branch(r.branches[1], sinh_q, a, times, marker_t, spec);
    return r;
}

Json figure_data(const Experiment&, const WickSpec& spec, const WickResult& r) {
    Json branches = Json::array();
    for (const ImaginaryTimeBranch& b : r.branches)
        branches.push_back(Json::object({{"branch", b.name},
                                         {"energy", b.energy},
                                         {"start", detail::state_json(b.x0, b.v0)},
                                         {"dt", wick_rk4_step},
                                         {"rk4_samples", b.rk4_samples},
                                         {"max_relative_error", b.max_relative_error},
                                         {"energy_drift", b.energy_drift}}));
    return Json::object(
        {{"energy", r.energy},
         {"amplitude", r.amplitude},
         {"Omega0", r.Omega0},
         {"real_time", "q = sqrt(epsilon) cos(Omega0 tau), sqrt(epsilon) sin(Omega0 tau); (0, +1)"},
         {"imaginary_time",
          "bounce sqrt(epsilon) cosh(Omega0 tau) at -epsilon, transit sqrt(epsilon) sinh(Omega0 "
          "tau) at +epsilon; (0, -1)"},
         {"separatrix", "sqrt(epsilon)/2 exp(Omega0 tau) at 0, the asymptote both branches share"},
         {"t_range", Json::array({spec.t_range.lo, spec.t_range.hi})},
         {"y_range", Json::array({spec.y_range.lo, spec.y_range.hi})},
         {"branches", std::move(branches)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const WickSpec&, const WickResult& r) {
    std::vector<Metric> metrics;
    for (const ImaginaryTimeBranch& b : r.branches)
        metrics.push_back({"(0, −1) " + b.name + ": RK4 − closed form, relative to max(|q|, √ε)",
                           b.max_relative_error, e.figure.tolerance, b.energy_drift});
    return metrics;
}

namespace {

const std::string inverted_text = fmt::format("(0, {}1)", plot::minus_sign);

void add_line(plot::Axes& ax, const std::vector<double>& t, const std::vector<double>& q,
              plot::Color c, bool dashed, const std::string& label) {
    auto& l = ax.line(t, q, label);
    l.color = c;
    if (dashed) l.dash = plot::dash::dashed();
}

// The real-time solutions of (0,+1) beside their imaginary-time continuations.
void draw_rotation(plot::Axes& left, const WickSpec& spec, const WickResult& r,
                   const plot::Style& style) {
    const double a = r.amplitude;
    const plot::Color blue = style.cycle[0], red = style.cycle[1];
    frame(left, spec, fmt::format("Real → Imaginary Time: (0, +1) → {}", inverted_text));
    add_line(left, r.t, r.cos_q, blue, true,
             fmt::format("even: {}, real time", branch_text(a, "cos", style)));
    add_line(left, r.t, r.cosh_q, blue, false,
             fmt::format("even: {}, imaginary time", branch_text(a, "cosh", style)));
    add_line(left, r.t, r.sin_q, red, true,
             fmt::format("odd: {}, real time", branch_text(a, "sin", style)));
    add_line(left, r.t, r.sinh_q, red, false,
             fmt::format("odd: {}, imaginary time", branch_text(a, "sinh", style)));
    auto& note = left.text(0.03, 0.97,
                           fmt::format("{} = √2, {} = {}", omega0(style.font.annotation),
                                       plot::italic("ε"), number_text(r.energy)),
                           plot::Coords::axes);
    note.valign = plot::VAlign::top;
}

// The bounce and transit of (0,-1), their separatrix and the RK4 dots on them.
void draw_imaginary(plot::Axes& right, const WickSpec& spec, const WickResult& r,
                    const plot::Style& style) {
    const double a = r.amplitude;
    frame(right, spec, "Imaginary Time: " + inverted_text);
    const std::string eps_is = plot::italic("ε") + " = ";
    add_line(right, r.t, r.cosh_q, style.cycle[0], false,
             fmt::format("even, bounce ({}{}): {}", eps_is, number_text(-r.energy),
                         branch_text(a, "cosh", style)));
    add_line(right, r.t, r.sinh_q, style.cycle[1], false,
             fmt::format("odd, transit ({}{}): {}", eps_is, number_text(r.energy),
                         branch_text(a, "sinh", style)));
    // A Unicode ₀ inside the superscript: a sub() span would nest a rise in a rise.
    const std::string exp_text =
        fmt::format("e{}", plot::sup(detail::indexed("Ω", 0, false, 0) + tau, style.font.legend));
    add_line(right, r.t, r.separatrix_q, style.cycle[2], false,
             fmt::format("separatrix ({}0): {}", eps_is,
                         a == 1 ? exp_text + "/2" : number_text(a / 2) + " " + exp_text));
    for (const ImaginaryTimeBranch& b : r.branches) {
        auto& dots = right.markers(b.dots_t, b.dots_q, "RK4 on " + inverted_text);
        dots.color = style.text;
        dots.size = 0.75 * style.lines.marker_size;
    }
}

}  // namespace

plot::Figure draw(const Experiment& e, const WickSpec& spec, const WickResult& r,
                  const plot::Style& style) {
    plot::Figure fig = detail::make_figure(e, style, 1, 2, 2);
    draw_rotation(fig.panel(0, 0), spec, r, style);
    draw_imaginary(fig.panel(0, 1), spec, r, style);
    return fig;
}

}  // namespace quartic::report
