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
#include "report/figures/builders.hpp"
#include "report/figures/common.hpp"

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

struct Branch {
    std::string name;       // JSON and metric name
    double x0 = 0, v0 = 0;  // state at τ = 0 of (0,-1)
    double energy = 0;
    std::function<double(double)> q;
};

// The relative error |RK4 - q| / max(|q|, a) of a branch, a its amplitude sqrt(ε):
// relative to |q| where the branch has grown (|q| up to cosh(4√2) ≈ 143 a), and to the
// amplitude where the transit crosses zero.
constexpr double largest_checked = 1e150;

struct BranchCheck {
    double max_relative_error = 0;
    core::Trajectory1D rk4;
    std::vector<double> dots_t, dots_q;  // the RK4 dots inside the box
};

BranchCheck check_branch(const Branch& b, double amplitude, const std::vector<double>& times,
                         const std::vector<double>& marker_t, const WickSpec& spec) {
    const core::Quartic inverted{0, -1};  // (0,-1): U = -x²
    BranchCheck c;
    // Only where the energy v²/2 - x² of the closed form is still a finite double.
    std::vector<double> checked;
    for (double t : times)
        if (std::abs(b.q(t)) <= largest_checked * amplitude) checked.push_back(t);
    const detail::Comparison cmp =
        detail::compare_with_rk4(inverted, b.x0, b.v0, checked, wick_rk4_step, b.q);
    for (std::size_t i = 0; i < cmp.t.size(); ++i) {
        const double scale = std::max(std::abs(cmp.reference[i]), amplitude);
        c.max_relative_error =
            std::max(c.max_relative_error, std::abs(cmp.rk4.x[i] - cmp.reference[i]) / scale);
    }
    c.rk4 = cmp.rk4;
    const detail::Samples dots = detail::rk4_at(cmp, marker_t);
    for (std::size_t i = 0; i < dots.t.size(); ++i)
        if (dots.x[i] >= spec.y_range.lo && dots.x[i] <= spec.y_range.hi) {
            c.dots_t.push_back(dots.t[i]);
            c.dots_q.push_back(dots.x[i]);
        }
    return c;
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

BuiltFigure build_figure(const Experiment& e, const WickSpec& spec, const plot::Style& style) {
    const double eps = spec.energy;
    const double a = std::sqrt(eps);
    // Ω0 = sqrt(2 c2) of (0,+1) (Discussion: Ω0 = √2).
    const double w = core::spectral_params(core::backbone_quartic({0, 1}), eps).Omega0;
    const auto t = core::linear_grid(spec.t_range.lo, spec.t_range.hi, spec.samples);
    const auto marker_t = core::linear_grid(spec.t_range.lo, spec.t_range.hi, spec.markers);
    const auto times = detail::merged(t, marker_t);
    const auto cos_q = [a, w](double s) { return a * std::cos(w * s); };
    const auto sin_q = [a, w](double s) { return a * std::sin(w * s); };
    const auto cosh_q = [a, w](double s) { return a * std::cosh(w * s); };
    const auto sinh_q = [a, w](double s) { return a * std::sinh(w * s); };
    const auto sep_q = [a, w](double s) { return a / 2 * std::exp(w * s); };
    const plot::Color blue = style.cycle[0], red = style.cycle[1], green = style.cycle[2];

    BuiltFigure out;
    out.figure = detail::make_figure(e, style, 1, 2, 2);
    plot::Figure& fig = out.figure;

    plot::Axes& left = fig.panel(0, 0);
    const std::string inverted = fmt::format("(0, {}1)", plot::minus_sign);
    frame(left, spec, fmt::format("Real → Imaginary Time: (0, +1) → {}", inverted));
    const auto add = [&t](plot::Axes& ax, const std::function<double(double)>& f, plot::Color c,
                          bool dashed, const std::string& label) {
        auto& l = ax.line(t, detail::sampled(t, f), label);
        l.color = c;
        if (dashed) l.dash = plot::dash::dashed();
    };
    add(left, cos_q, blue, true, fmt::format("even: {}, real time", branch_text(a, "cos", style)));
    add(left, cosh_q, blue, false,
        fmt::format("even: {}, imaginary time", branch_text(a, "cosh", style)));
    add(left, sin_q, red, true, fmt::format("odd: {}, real time", branch_text(a, "sin", style)));
    add(left, sinh_q, red, false,
        fmt::format("odd: {}, imaginary time", branch_text(a, "sinh", style)));
    auto& note = left.text(0.03, 0.97,
                           fmt::format("{} = √2, {} = {}", omega0(style.font.annotation),
                                       plot::italic("ε"), number_text(eps)),
                           plot::Coords::axes);
    note.valign = plot::VAlign::top;

    plot::Axes& right = fig.panel(0, 1);
    frame(right, spec, "Imaginary Time: " + inverted);
    const std::string eps_is = plot::italic("ε") + " = ";
    add(right, cosh_q, blue, false,
        fmt::format("even, bounce ({}{}): {}", eps_is, number_text(-eps),
                    branch_text(a, "cosh", style)));
    add(right, sinh_q, red, false,
        fmt::format("odd, transit ({}{}): {}", eps_is, number_text(eps),
                    branch_text(a, "sinh", style)));
    // A Unicode ₀ inside the superscript: a sub() span would nest a rise in a rise.
    const std::string exp_text =
        fmt::format("e{}", plot::sup(detail::indexed("Ω", 0, false, 0) + tau, style.font.legend));
    add(right, sep_q, green, false,
        fmt::format("separatrix ({}0): {}", eps_is,
                    a == 1 ? exp_text + "/2" : number_text(a / 2) + " " + exp_text));

    const Branch bounce{"bounce", a, 0, -eps, cosh_q};
    const Branch transit{"transit", 0, a * w, eps, sinh_q};
    Json branches = Json::array();
    for (const Branch* b : {&bounce, &transit}) {
        const BranchCheck c = check_branch(*b, a, times, marker_t, spec);
        auto& dots = right.markers(c.dots_t, c.dots_q, "RK4 on " + inverted);
        dots.color = style.text;
        dots.size = 0.75 * style.lines.marker_size;
        out.metrics.push_back(
            {"(0, −1) " + b->name + ": RK4 − closed form, relative to max(|q|, √ε)",
             c.max_relative_error, e.figure.tolerance, c.rk4.energy_drift});
        branches.push_back(Json::object({{"branch", b->name},
                                         {"energy", b->energy},
                                         {"start", detail::state_json(b->x0, b->v0)},
                                         {"dt", wick_rk4_step},
                                         {"rk4_samples", c.rk4.t.size()},
                                         {"max_relative_error", c.max_relative_error},
                                         {"energy_drift", c.rk4.energy_drift}}));
    }
    out.data = Json::object(
        {{"energy", eps},
         {"amplitude", a},
         {"Omega0", w},
         {"real_time", "q = sqrt(epsilon) cos(Omega0 tau), sqrt(epsilon) sin(Omega0 tau); (0, +1)"},
         {"imaginary_time",
          "bounce sqrt(epsilon) cosh(Omega0 tau) at -epsilon, transit sqrt(epsilon) sinh(Omega0 "
          "tau) at +epsilon; (0, -1)"},
         {"separatrix", "sqrt(epsilon)/2 exp(Omega0 tau) at 0, the asymptote both branches share"},
         {"t_range", Json::array({spec.t_range.lo, spec.t_range.hi})},
         {"y_range", Json::array({spec.y_range.lo, spec.y_range.hi})},
         {"branches", std::move(branches)}});
    return out;
}

}  // namespace quartic::report
