// SPDX-License-Identifier: BSD-3-Clause
// The Wick rotation t → iτ across the taxonomy (docs/design.md §2, "Wick rotation to
// imaginary time"): per row, the real-time motion over one period (clock), its
// imaginary-time image, a bounce or a transit on the image archetype, running away at
// τ* = κ/Ω_L (parity), and the real-time spectrum whose envelope e^{-nΩ0 τ*} is the
// distance to that singularity (continuum: at a separatrix κ → π/2 and τ* stays finite).
// The last panel sets Ω_L τ* measured by the RK4 escape against κ read off the spectrum.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "core/motion.hpp"
#include "core/spectral.hpp"
#include "core/wick.hpp"
#include "plot/markup.hpp"
#include "report/figures/builders.hpp"
#include "report/figures/common.hpp"
#include "report/kinds/wick_pairs.hpp"

namespace quartic::report {
namespace {

using core::WickBranch;
using detail::archetype_text;
using detail::number_text;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The RK4 image is compared with its closed form up to this fraction of τ*, where |Q| is
// a few times its start (near the pole the comparison measures the rounding of τ, not
// RK4: d ln Q/d ln τ ≈ τ/(τ* - τ)).
constexpr double compared_to = 0.9;
// Tolerances of the two checks that do not depend on the RK4 step (the figure's
// `tolerance` applies to RK4 against the closed form): the escape time against τ* (|Q| =
// 1e8 lies 1/(ζ 1e8) short of the pole) and the decay rate read off against Ω0 τ*.
constexpr double escape_tolerance = 1e-4;
constexpr double decay_tolerance = 1e-6;

const std::string tau = plot::italic("τ");
std::string sub(const std::string& base, const std::string& index, double pt) {
    return plot::italic(base) + plot::sub(index, pt);
}
std::string short_number(double x) { return plot::with_minus_signs(fmt::format("{:.4g}", x)); }
std::string eps_text(double eps) { return plot::italic("ε") + " = " + number_text(eps); }
std::string branch_name(WickBranch b) { return b == WickBranch::bounce ? "bounce" : "transit"; }

// The closed form and its RK4 reference for one image.
struct ImageCheck {
    core::WickImage w;
    core::WickTrajectory rk4;
    double max_relative_error = 0;  // |RK4 - closed form| / max(|Q|, scale), |τ| <= 0.9 τ*
    double escape = 0;              // the time the closed form reaches the escape level
    double reach = 0;               // the half width of the image panel's time axis
    std::vector<double> dots_t, dots_q;
};

// The time at which the closed form reaches |Q| = level: τ* less the pole's 1/(ζ level)
// for an elliptic image, acosh or asinh for the harmonic one.
double closed_form_escape(const core::WickImage& w, double level) {
    if (std::isfinite(w.tau_star)) return w.tau_star;
    const double a = w.q0 > 0 ? w.q0 : w.v0 / w.real.Omega0;
    return (w.branch == WickBranch::bounce ? std::acosh(level / a) : std::asinh(level / a)) /
           w.real.Omega0;
}

ImageCheck check_image(const core::WickImage& w, const WickPairsSpec& spec, double y_top) {
    ImageCheck c{w, {}, 0, closed_form_escape(w, spec.escape_level), 0, {}, {}};
    const bool finite = std::isfinite(w.tau_star);
    // Elliptic images: the axis runs 15% past τ*; harmonic ones to where |Q| = y_top.
    c.reach = finite ? 1.15 * w.tau_star : 1.05 * closed_form_escape(w, y_top);
    const double compared = compared_to * (finite ? w.tau_star : c.escape);
    const auto checked = core::linear_grid(-compared, compared, spec.samples);
    // Dots denser toward the ends, τ = τ_end sin(πu/2) for u evenly spaced in [-1, 1], so
    // that some land close to the pole.
    const double dot_end = finite ? 0.99 * w.tau_star : c.reach;
    std::vector<double> dots;
    if (spec.markers > 0)
        for (double u : core::linear_grid(-1, 1, spec.markers))
            dots.push_back(dot_end * std::sin(std::numbers::pi / 2 * u));
    const auto times = detail::merged(checked, dots);
    c.rk4 = core::rk4_wick_image(w, times, spec.escape_level);
    const double scale = std::max(w.q0, w.v0 * compared);
    for (std::size_t i = 0; i < c.rk4.t.size(); ++i) {
        const double t = c.rk4.t[i];
        if (std::abs(t) <= compared) {
            const double q = w.value(t);
            c.max_relative_error = std::max(
                c.max_relative_error, std::abs(c.rk4.q[i] - q) / std::max(std::abs(q), scale));
        }
        const bool dot = std::binary_search(dots.begin(), dots.end(), t);
        if (dot && std::abs(c.rk4.q[i]) <= y_top) {
            c.dots_t.push_back(t);
            c.dots_q.push_back(c.rk4.q[i]);
        }
    }
    return c;
}

// Left: q(t) over one period T (the trapped branch repeats after T/2, eq:jacobi_sols).
void draw_real(plot::Axes& ax, const core::WickImage& w, const std::vector<core::WickImage>& all,
               const WickPairsSpec& spec, const plot::Style& style, const std::string& head) {
    const core::SpectralParams& p = w.real;
    const auto t = core::linear_grid(0, p.T, spec.samples);
    const double pt = style.font.annotation;
    if (p.kind.regime == core::Regime::harmonic) {
        const double a = w.q0, w0 = p.Omega0;
        ax.line(t, detail::sampled(t, [&](double s) { return a * std::cos(w0 * s); }), "cos")
            .color = style.cycle[0];
        ax.line(t, detail::sampled(t, [&](double s) { return a * std::sin(w0 * s); }), "sin")
            .color = style.cycle[1];
    } else {
        const core::Motion m = core::Motion::canonical(p.quartic, p.energy);
        const char* f = p.kind.spectral_class == 2               ? "sn"
                        : p.kind.regime == core::Regime::even_dc ? "dn"
                                                                 : "cn";
        ax.line(t, detail::sampled(t, [&](double s) { return m.position(s); }), f).color =
            style.cycle[all.front().branch == WickBranch::bounce ? 0 : 1];
    }
    ax.title = head + ": real time";
    ax.x.label = "time " + plot::italic("t");
    ax.y.label = plot::italic("q");
    ax.x.min = 0;
    ax.x.max = p.T;
    // Headroom above the motion for the clock and the legend.
    double lo = 0, hi = 0;
    for (const auto& a : ax.artists)
        if (const auto* l = std::get_if<plot::Line>(&a))
            for (double y : l->y) {
                lo = std::min(lo, y);
                hi = std::max(hi, y);
            }
    ax.y.min = lo - 0.12 * (hi - lo);
    ax.y.max = hi + 0.55 * (hi - lo);
    ax.hline(0);
    ax.legend.position = plot::LegendPos::upper_right;
    auto& clock = ax.text(0.03, 0.96,
                          fmt::format("{} = {}, {} = {}", plot::italic("T"), short_number(p.T),
                                      sub("Ω", "0", pt), short_number(p.Omega0)),
                          plot::Coords::axes);
    clock.valign = plot::VAlign::top;
}

// Middle: the image(s), closed form and RK4, the asymptotes at ±τ*.
void draw_image(plot::Axes& ax, const std::vector<ImageCheck>& checks, double y_top,
                const plot::Style& style, const std::string& head) {
    const core::WickImage& w0 = checks.front().w;
    const double reach = checks.front().reach;
    const bool both = checks.size() > 1 || w0.branch == WickBranch::transit;
    const double pt = style.font.annotation;
    for (const ImageCheck& c : checks) {
        const auto& w = c.w;
        const auto t = core::linear_grid(-reach, reach, 2 * int(checks.size()) * 400);
        std::vector<double> q = detail::sampled(t, [&](double s) { return w.value(s); });
        for (double& v : q)
            if (!(std::abs(v) <= 1.5 * y_top)) v = nan;  // break the curve at the pole
        const bool bounce = w.branch == WickBranch::bounce;
        const std::string f =
            w.real.kind.regime == core::Regime::harmonic
                ? (bounce ? "cosh" : "sinh")
                : (bounce ? (w.real.kind.regime == core::Regime::even_dc ? "dc" : "nc") : "sc");
        auto& l = ax.line(
            t, q,
            fmt::format("{} {} on {}, {}", branch_name(w.branch), f,
                        archetype_text(core::archetype_of(w.image)), eps_text(w.image_energy)));
        l.color = style.cycle[bounce ? 0 : 1];
        auto& m = ax.markers(c.dots_t, c.dots_q, checks.size() == 1 || !bounce ? "RK4" : "");
        m.color = style.text;
        m.size = 0.75 * style.lines.marker_size;
    }
    ax.title = head + ": imaginary time";
    ax.x.label = "imaginary time " + tau;
    ax.y.label = both ? plot::italic("q") + "(i" + tau + "), " + plot::minus_sign + "i" +
                            plot::italic("q") + "(i" + tau + ")"
                      : plot::italic("Q") + " = " + plot::italic("q") + "(i" + tau + ")";
    if (w0.branch == WickBranch::transit && checks.size() == 1)
        ax.y.label = plot::italic("P") + " = " + plot::minus_sign + "i" + plot::italic("q") + "(i" +
                     tau + ")";
    ax.x.min = -reach;
    ax.x.max = reach;
    // The harmonic pair's legend sits below its sinh (lower right), in room added there.
    ax.y.min = checks.size() > 1 ? -1.7 * y_top : both ? -y_top : 0;
    ax.y.max = y_top;
    ax.vline(0);
    if (both) ax.hline(0);
    // Where the curves leave room: above the bounce's U, left of the transit's rising
    // branch, below the harmonic pair's right half.
    ax.legend.position = checks.size() > 1                  ? plot::LegendPos::lower_right
                         : w0.branch == WickBranch::transit ? plot::LegendPos::upper_left
                                                            : plot::LegendPos::upper_center;
    std::string note;
    if (std::isfinite(w0.tau_star)) {
        for (double s : {-w0.tau_star, w0.tau_star}) {
            auto& v = ax.vline(s);
            v.dash = plot::dash::dashed();
            v.color = style.text;
        }
        note = fmt::format("{}* = {}/{} = {}", tau, plot::italic("κ"), sub("Ω", "L", pt),
                           short_number(w0.tau_star));
        // On two lines, inside the box where no curve runs: inside the bounce's U at mid
        // height, left of its wall (Q(0.85 τ*) is below a fifth of the box) and right of
        // τ = 0; below the transit's right branch.
        note = fmt::format("{}* = {}/{}\n= {}", tau, plot::italic("κ"), sub("Ω", "L", pt),
                           short_number(w0.tau_star));
        auto& label = both ? ax.text(0.97 * w0.tau_star, -0.55 * y_top, note)
                           : ax.text(0.85 * w0.tau_star, 0.55 * y_top, note);
        label.halign = plot::HAlign::right;
        label.valign = plot::VAlign::center;
        label.size = pt;
    } else {
        // Above both harmonic images near τ = 0 (cosh and sinh stay below a fifth of the box
        // for |Ω0 τ| < 2).
        auto& label = ax.text(0.5, 0.96, fmt::format("{}* = ∞: exponential runaway", tau),
                              plot::Coords::axes);
        label.halign = plot::HAlign::center;
        label.valign = plot::VAlign::top;
        label.size = pt;
    }
}

// Right: the real-time spectrum against (4Ω0/ζ) e^{-ω τ*}.
void draw_spectrum(plot::Axes& ax, const core::WickImage& w, const core::DecayReading& d,
                   const WickPairsSpec& spec, const plot::Style& style) {
    const core::SpectralParams& p = w.real;
    const double pt = style.font.annotation;
    const auto hs = core::harmonics(p, spec.spectrum_floor);
    std::vector<double> x, h;
    if (p.dc != 0) {  // c0 = 2 DC at ω = 0
        x.push_back(0);
        h.push_back(2 * std::abs(p.dc));
    }
    for (const core::Harmonic& hm : hs) {
        x.push_back(hm.n * p.Omega0);
        h.push_back(std::abs(hm.coefficient));
    }
    const bool sine = core::harmonic_kind(p) == core::Kind::sin;
    const std::string name = sine ? "|" + sub("s", "n", pt) + "|" : "|" + sub("c", "n", pt) + "|";
    const double hmax = *std::max_element(h.begin(), h.end());
    const double w_max = std::max(x.back(), 2 * p.Omega0) + p.Omega0;
    const bool finite = std::isfinite(w.tau_star);
    const std::string bar_label = finite ? fmt::format("{}: {} per {} read off", name,
                                                       short_number(d.rate), plot::italic("n"))
                                         : fmt::format("{}: one line, {}* = ∞", name, tau);
    auto& bars = ax.bars(x, h, 0.6 * p.Omega0, bar_label);
    bars.color = style.cycle[sine ? 1 : 0];
    bars.alpha = 0.6;
    ax.title = "real-time spectrum";
    ax.x.label = "frequency " + plot::italic("ω") + " = " + plot::italic("n") + sub("Ω", "0", pt);
    ax.y.label = "weight";
    ax.y.scale = plot::Scale::log;
    ax.x.min = -p.Omega0;
    ax.x.max = w_max;
    ax.y.min = spec.spectrum_floor * hmax / 3;
    ax.y.max = 3e4 * hmax;  // the legend above the line (4Ω0/ζ) e^{-ωτ*} <= 2.2 hmax
    ax.legend.position = plot::LegendPos::upper_right;
    if (finite) {
        const auto f = core::linear_grid(0, w_max, 200);
        const double A = 4 * p.Omega0 / p.zeta;
        auto& l =
            ax.line(f, detail::sampled(f, [&](double v) { return A * std::exp(-v * w.tau_star); }),
                    fmt::format("(4{}/{}) e{}, {}{}* = {}", sub("Ω", "0", pt), plot::italic("ζ"),
                                plot::sup(plot::minus_sign + plot::italic("ω") + tau + "*", pt),
                                sub("Ω", "0", pt), tau, short_number(p.Omega0 * w.tau_star)));
        l.color = style.text;
        l.dash = plot::dash::dashed();
    }
}

// The energies of the summary sweep: logarithmic in the distance to the regime's
// separatrix (or from its equilibrium), from 1e-6 to most of the range.
std::vector<double> sweep_energies(const WickRegime& r, int n) {
    std::vector<double> out;
    const auto log_grid = [n](double a, double b) { return core::log_grid(a, b, n); };
    if (r.name == "double_well_inside")
        for (double d : log_grid(1e-6, 0.499)) out.push_back(-d);
    else if (r.name == "barrier_well")
        for (double d : log_grid(1e-6, 0.499)) out.push_back(0.5 - d);
    else if (r.name == "double_well_over")
        out = log_grid(1e-6, 100);
    else
        out = log_grid(1e-3, 100);
    return out;
}

struct SweepPoint {
    std::string regime;
    double epsilon = 0, kappa = 0, kappa_spectrum = 0, omega_tau_rk4 = 0;
    bool strict = true;
};

void draw_summary(plot::Axes& ax, const WickPairsSpec& spec, const plot::Style& style,
                  std::vector<SweepPoint>& points) {
    const double pt = style.font.annotation;
    double top = 0;
    int colour = 0;
    for (const WickRegime& r : wick_regimes()) {
        if (r.archetype.sigma == 0) continue;  // τ* = ∞
        std::vector<double> x, y;
        for (double eps : sweep_energies(r, spec.sweep)) {
            const core::WickImage w = core::wick_image(core::backbone_quartic(r.archetype), eps);
            const core::DecayReading d = core::spectral_decay_rate(w.real);
            const core::WickTrajectory tr = core::rk4_wick_image(w, {}, spec.escape_level);
            SweepPoint s{std::string(r.name),
                         eps,
                         w.real.kappa,
                         d.rate * w.real.Omega_L / w.real.Omega0,
                         tr.escape_time * w.real.Omega_L,
                         d.strict};
            x.push_back(s.kappa_spectrum);
            y.push_back(s.omega_tau_rk4);
            top = std::max({top, s.kappa_spectrum, s.omega_tau_rk4});
            points.push_back(s);
        }
        auto& m = ax.markers(x, y, fmt::format("{} {}", archetype_text(r.archetype), r.name));
        m.color = style.cycle[std::size_t(colour++) % style.cycle.size()];
        m.shape = colour % 2 ? plot::MarkerShape::circle : plot::MarkerShape::ring;
    }
    top *= 1.08;
    auto& diag = ax.line({0, top}, {0, top}, "diagonal");
    diag.color = style.text;
    diag.dash = plot::dash::dashed();
    diag.width = 0.8 * style.lines.width;
    ax.x.min = 0;
    ax.x.max = top;
    ax.y.min = 0;
    ax.y.max = top;
    ax.title = "summary: every regime";
    ax.x.label = plot::italic("κ") + " (spectrum: rate × " + sub("Ω", "L", pt) + "/" +
                 sub("Ω", "0", pt) + ")";
    ax.y.label = sub("Ω", "L", pt) + tau + "* (RK4 escape)";
    ax.legend.show = false;  // drawn beside it, in the key panel
    auto& note = ax.text(std::numbers::pi / 2, std::numbers::pi / 2 - 0.12 * top,
                         fmt::format("separatrices: {} = π/2", plot::italic("κ")));
    note.valign = plot::VAlign::top;
    note.size = pt;
}

// The summary's key, in the cell right of it: every marker set and line of `summary`, with
// its label, drawn without data so that no entry covers a point.
void draw_key(plot::Axes& key, const plot::Axes& summary) {
    const std::vector<double> none{nan};
    for (const plot::Artist& a : summary.artists) {
        if (const auto* m = std::get_if<plot::Markers>(&a)) {
            auto& k = key.markers(none, none, m->label);
            k.color = m->color;
            k.shape = m->shape;
        } else if (const auto* l = std::get_if<plot::Line>(&a)) {
            auto& k = key.line(none, none, l->label);
            k.color = l->color;
            k.dash = l->dash;
            k.width = l->width;
        }
    }
    key.decorations = false;
    key.grid = false;
    key.x.min = 0;
    key.x.max = 1;
    key.y.min = 0;
    key.y.max = 1;
    key.legend.position = plot::LegendPos::center_left;
}

Json image_json(const ImageCheck& c, double level) {
    const core::WickImage& w = c.w;
    const core::Archetype a = core::archetype_of(w.image);
    return Json::object({
        {"branch", branch_name(w.branch)},
        {"archetype", Json::object({{"sigma", a.sigma}, {"gamma", a.gamma}})},
        {"energy", w.image_energy},
        {"start", detail::state_json(w.q0, w.v0)},
        {"tau_star", w.tau_star},
        {"tau_star_rk4", c.rk4.escape_time},
        {"escape_level", level},
        {"escape_time_closed_form", std::isfinite(w.tau_star) ? Json() : Json(c.escape)},
        {"rk4", Json::object({{"samples", c.rk4.t.size()},
                              {"steps", c.rk4.steps},
                              {"step_factor", c.rk4.step_factor},
                              {"compared_to_fraction", compared_to},
                              {"max_relative_error", c.max_relative_error},
                              {"energy_drift", c.rk4.energy_drift}})},
    });
}

}  // namespace

BuiltFigure build_figure(const Experiment& e, const WickPairsSpec& spec, const plot::Style& style) {
    const int n = int(spec.rows.size());
    BuiltFigure out;
    out.figure = detail::make_figure(e, style, n + 1, 3, 3 * (n + 1));
    Json rows = Json::array();
    for (int i = 0; i < n; ++i) {
        const WickPairsRow& row = spec.rows[std::size_t(i)];
        const WickRegime& r = wick_regime(row.regime);
        const core::Quartic u = core::backbone_quartic(r.archetype);
        std::vector<core::WickImage> images{core::wick_image(u, row.epsilon)};
        if (r.archetype.sigma == 0)
            images.push_back(core::wick_image(u, row.epsilon, WickBranch::transit));
        const core::WickImage& w = images.front();
        // The image box: to 4 |Q(0.9 τ*)| for an elliptic image (Q ≈ 1/(ζ(τ* - τ)) reaches it
        // near 0.975 τ*), 30 amplitudes for cosh/sinh.
        const double y_top = std::isfinite(w.tau_star)
                                 ? 4 * std::abs(w.value(compared_to * w.tau_star))
                                 : 30 * std::max(w.q0, images.back().v0 / w.real.Omega0);
        std::vector<ImageCheck> checks;
        for (const auto& img : images) checks.push_back(check_image(img, spec, y_top));
        const core::DecayReading d = core::spectral_decay_rate(w.real);
        const std::string head =
            fmt::format("{}{}, {}", row.label.empty() ? "" : plot::escape_markup(row.label) + ": ",
                        archetype_text(r.archetype), eps_text(row.epsilon));
        draw_real(out.figure.panel(i, 0), w, images, spec, style, head);
        draw_image(out.figure.panel(i, 1), checks, y_top, style, head);
        draw_spectrum(out.figure.panel(i, 2), w, d, spec, style);

        const std::string plain =
            fmt::format("{}{} {}, ε = {}", row.label.empty() ? "" : row.label + ": ", row.regime,
                        archetype_text(r.archetype), number_text(row.epsilon));
        Json image_list = Json::array();
        for (const ImageCheck& c : checks) {
            const std::string b = branch_name(c.w.branch);
            out.metrics.push_back({plain + ": " + b + ", RK4 − closed form up to 0.9 τ*, relative",
                                   c.max_relative_error, e.figure.tolerance, c.rk4.energy_drift});
            const double esc = std::abs(c.rk4.escape_time - c.escape) / c.escape;
            out.metrics.push_back({plain + ": " + b + ", RK4 escape time − " +
                                       (std::isfinite(c.w.tau_star) ? "τ*" : "closed form") +
                                       ", relative",
                                   esc, escape_tolerance, 0});
            image_list.push_back(image_json(c, spec.escape_level));
        }
        const double predicted = w.real.Omega0 * w.tau_star;
        if (std::isfinite(w.tau_star))
            out.metrics.push_back({plain + ": decay rate read off − Ω0 τ*, relative",
                                   std::abs(d.rate - predicted) / predicted, decay_tolerance, 0});
        const core::SpectralParams& p = w.real;
        rows.push_back(Json::object({
            {"label", row.label},
            {"regime", row.regime},
            {"archetype",
             Json::object({{"sigma", r.archetype.sigma}, {"gamma", r.archetype.gamma}})},
            {"epsilon", row.epsilon},
            {"k", p.k},
            {"Omega_L", p.Omega_L},
            {"T", p.T},
            {"Omega0", p.Omega0},
            {"kappa", p.kappa},
            {"tau_star", w.tau_star},
            {"tau_star_rk4", checks.front().rk4.escape_time},
            {"decay_rate", d.rate},
            {"decay_rate_harmonics",
             std::isfinite(d.rate) ? Json::array({d.n_first, d.n_last}) : Json::array()},
            {"decay_rate_strict", d.strict},
            {"Omega0_tau_star", predicted},
            {"images", std::move(image_list)},
        }));
    }
    // The summary in the middle of the last row.
    out.figure.panel(n, 0).visible = false;
    std::vector<SweepPoint> points;
    draw_summary(out.figure.panel(n, 1), spec, style, points);
    draw_key(out.figure.panel(n, 2), out.figure.panel(n, 1));
    Json sweep = Json::array();
    double worst = 0;
    for (const SweepPoint& s : points) {
        worst = std::max(worst, std::abs(s.omega_tau_rk4 - s.kappa_spectrum) / s.kappa_spectrum);
        sweep.push_back(Json::object({{"regime", s.regime},
                                      {"epsilon", s.epsilon},
                                      {"kappa", s.kappa},
                                      {"kappa_spectrum", s.kappa_spectrum},
                                      {"kappa_spectrum_strict", s.strict},
                                      {"Omega_L_tau_star_rk4", s.omega_tau_rk4}}));
    }
    out.metrics.push_back(
        {"summary: Ω_L τ* (RK4 escape) − κ (spectrum), relative, worst of the sweep", worst,
         escape_tolerance, 0});
    out.data = Json::object({{"samples", spec.samples},
                             {"markers", spec.markers},
                             {"escape_level", spec.escape_level},
                             {"spectrum_floor", spec.spectrum_floor},
                             {"tolerance", e.figure.tolerance},
                             {"escape_tolerance", escape_tolerance},
                             {"decay_tolerance", decay_tolerance},
                             {"rows", std::move(rows)},
                             {"sweep", std::move(sweep)}});
    return out;
}

}  // namespace quartic::report
