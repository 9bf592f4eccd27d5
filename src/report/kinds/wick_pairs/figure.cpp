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

#include "core/elliptic.hpp"
#include "core/grid.hpp"
#include "core/motion.hpp"
#include "core/spectral.hpp"
#include "core/wick.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/wick_pairs/spec.hpp"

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

// ---- compute -------------------------------------------------------------------------

// The time at which the closed form reaches |Q| = level: τ* less the pole's 1/(ζ level)
// for an elliptic image, acosh or asinh for the harmonic one.
double closed_form_escape(const core::WickImage& w, double level) {
    if (std::isfinite(w.tau_star)) return w.tau_star;
    const double a = w.q0 > 0 ? w.q0 : w.v0 / w.real.Omega0;
    return (w.branch == WickBranch::bounce ? std::acosh(level / a) : std::asinh(level / a)) /
           w.real.Omega0;
}

// The times RK4 visits: the checked grid, |τ| <= 0.9 τ*, and the dots, denser toward the
// ends, τ = τ_end sin(πu/2) for u evenly spaced in [-1, 1], so that some land close to the
// pole.
std::vector<double> dot_times(const WickImageCheck& c, const WickPairsSpec& spec) {
    const double dot_end = std::isfinite(c.w.tau_star) ? 0.99 * c.w.tau_star : c.reach;
    std::vector<double> dots;
    if (spec.markers > 0)
        for (double u : core::linear_grid(-1, 1, spec.markers))
            dots.push_back(dot_end * std::sin(std::numbers::pi / 2 * u));
    return dots;
}

WickImageCheck check_image(const core::WickImage& w, const WickPairsSpec& spec, double y_top) {
    WickImageCheck c{w, {}, 0, closed_form_escape(w, spec.escape_level), 0, {}, {}, {}, {}};
    const bool finite = std::isfinite(w.tau_star);
    // Elliptic images: the axis runs 15% past τ*; harmonic ones to where |Q| = y_top.
    c.reach = finite ? 1.15 * w.tau_star : 1.05 * closed_form_escape(w, y_top);
    const double compared = compared_to * (finite ? w.tau_star : c.escape);
    const auto checked = core::linear_grid(-compared, compared, spec.samples);
    const std::vector<double> dots = dot_times(c, spec);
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

// The closed forms over the first image's axis, broken at the pole (NaN past 1.5 y_top).
void sample_images(std::vector<WickImageCheck>& checks, double y_top) {
    const double reach = checks.front().reach;
    for (WickImageCheck& c : checks) {
        const core::WickImage& w = c.w;
        c.t = core::linear_grid(-reach, reach, 2 * int(checks.size()) * 400);
        c.q = detail::sampled(c.t, [&](double s) { return w.value(s); });
        for (double& v : c.q)
            if (!(std::abs(v) <= 1.5 * y_top)) v = nan;
    }
}

// q(t) over one period T (the trapped branch repeats after T/2, eq:jacobi_sols).
void sample_real(WickPairsRowResult& out, const core::WickImage& w, const WickPairsSpec& spec) {
    const core::SpectralParams& p = w.real;
    out.real_t = core::linear_grid(0, p.T, spec.samples);
    const auto& t = out.real_t;
    if (p.kind.regime == core::Regime::harmonic) {
        const double a = w.q0, w0 = p.Omega0;
        out.real.push_back(
            {"cos", detail::sampled(t, [&](double s) { return a * std::cos(w0 * s); })});
        out.real.push_back(
            {"sin", detail::sampled(t, [&](double s) { return a * std::sin(w0 * s); })});
        return;
    }
    const core::Motion m = core::Motion::canonical(p.quartic, p.energy);
    const char* f = p.kind.spectral_class == 2               ? "sn"
                    : p.kind.regime == core::Regime::even_dc ? "dn"
                                                             : "cn";
    out.real.push_back({f, detail::sampled(t, [&](double s) { return m.position(s); })});
}

// The real-time spectrum (c0 = 2 DC at ω = 0) and the line (4Ω0/ζ) e^{-ω τ*}.
void sample_spectrum(WickPairsRowResult& out, const core::WickImage& w, const WickPairsSpec& spec) {
    const core::SpectralParams& p = w.real;
    if (p.dc != 0) {
        out.frequency.push_back(0);
        out.weight.push_back(2 * std::abs(p.dc));
    }
    for (const core::Harmonic& hm : core::harmonics(p, spec.spectrum_floor)) {
        out.frequency.push_back(hm.n * p.Omega0);
        out.weight.push_back(std::abs(hm.coefficient));
    }
    out.w_max = std::max(out.frequency.back(), 2 * p.Omega0) + p.Omega0;
    if (!std::isfinite(w.tau_star)) return;
    out.envelope_f = core::linear_grid(0, out.w_max, 200);
    const double A = 4 * p.Omega0 / p.zeta;
    out.envelope =
        detail::sampled(out.envelope_f, [&](double v) { return A * std::exp(-v * w.tau_star); });
}

WickPairsRowResult compute_row(const WickPairsRow& row, const WickPairsSpec& spec) {
    const WickRegime& r = wick_regime(row.regime);
    const core::Quartic u = core::backbone_quartic(r.archetype);
    std::vector<core::WickImage> images{core::wick_image(u, row.epsilon)};
    if (r.archetype.sigma == 0)
        images.push_back(core::wick_image(u, row.epsilon, WickBranch::transit));
    const core::WickImage& w = images.front();
    WickPairsRowResult out;
    // The image box: to 4 |Q(0.9 τ*)| for an elliptic image (Q ≈ 1/(ζ(τ* - τ)) reaches it
    // near 0.975 τ*), 30 amplitudes for cosh/sinh.
    out.y_top = std::isfinite(w.tau_star) ? 4 * std::abs(w.value(compared_to * w.tau_star))
                                          : 30 * std::max(w.q0, images.back().v0 / w.real.Omega0);
    for (const auto& img : images) out.images.push_back(check_image(img, spec, out.y_top));
    sample_images(out.images, out.y_top);
    out.decay = core::spectral_decay_rate(w.real);
    sample_real(out, w, spec);
    sample_spectrum(out, w, spec);
    return out;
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

WickSweepPoint sweep_point(const WickRegime& r, double eps, const WickPairsSpec& spec) {
    const core::WickImage w = core::wick_image(core::backbone_quartic(r.archetype), eps);
    const core::DecayReading d = core::spectral_decay_rate(w.real);
    const core::WickTrajectory tr = core::rk4_wick_image(w, {}, spec.escape_level);
    return {eps, w.real.kappa, d.rate * w.real.Omega_L / w.real.Omega0,
            tr.escape_time * w.real.Omega_L, d.strict};
}

// ---- data and metrics ----------------------------------------------------------------

std::string branch_name(WickBranch b) { return b == WickBranch::bounce ? "bounce" : "transit"; }

Json archetype_json(core::Archetype a) {
    return Json::object({{"sigma", a.sigma}, {"gamma", a.gamma}});
}

Json image_json(const WickImageCheck& c, double level) {
    const core::WickImage& w = c.w;
    return Json::object({
        {"branch", branch_name(w.branch)},
        {"archetype", archetype_json(core::archetype_of(w.image))},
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

Json row_json(const WickPairsRow& row, const WickPairsRowResult& rr, double level) {
    const core::WickImage& w = rr.images.front().w;
    const core::SpectralParams& p = w.real;
    const core::DecayReading& d = rr.decay;
    Json image_list = Json::array();
    for (const WickImageCheck& c : rr.images) image_list.push_back(image_json(c, level));
    return Json::object({
        {"label", row.label},
        {"regime", row.regime},
        {"archetype", archetype_json(wick_regime(row.regime).archetype)},
        {"epsilon", row.epsilon},
        {"k", p.k},
        {"Omega_L", p.Omega_L},
        {"T", p.T},
        {"Omega0", p.Omega0},
        {"kappa", p.kappa},
        {"tau_star", w.tau_star},
        {"tau_star_rk4", rr.images.front().rk4.escape_time},
        {"decay_rate", d.rate},
        {"decay_rate_harmonics",
         std::isfinite(d.rate) ? Json::array({d.n_first, d.n_last}) : Json::array()},
        {"decay_rate_strict", d.strict},
        {"Omega0_tau_star", p.Omega0 * w.tau_star},
        {"images", std::move(image_list)},
    });
}

// A row's name in metrics, the regime in the paper's words as the summary's key names it:
// "label: (+1, +1) single well, ε = ...".
std::string row_name(const WickPairsRow& row) {
    const WickRegime& regime = wick_regime(row.regime);
    return fmt::format("{}{} {}, ε = {}", row.label.empty() ? "" : row.label + ": ",
                       archetype_text(regime.archetype), regime.words, number_text(row.epsilon));
}

void row_metrics(std::vector<Metric>& out, const WickPairsRow& row, const WickPairsRowResult& rr,
                 double tolerance) {
    const std::string plain = row_name(row);
    for (const WickImageCheck& c : rr.images) {
        const std::string b = branch_name(c.w.branch);
        out.push_back({plain + ": " + b + ", RK4 − closed form up to 0.9 τ*, relative",
                       c.max_relative_error, tolerance, c.rk4.energy_drift});
        const double esc = std::abs(c.rk4.escape_time - c.escape) / c.escape;
        out.push_back({plain + ": " + b + ", RK4 escape time − " +
                           (std::isfinite(c.w.tau_star) ? "τ*" : "closed form") + ", relative",
                       esc, escape_tolerance, 0});
    }
    const core::WickImage& w = rr.images.front().w;
    const double predicted = w.real.Omega0 * w.tau_star;
    if (std::isfinite(w.tau_star))
        out.push_back({plain + ": decay rate read off − Ω0 τ*, relative",
                       std::abs(rr.decay.rate - predicted) / predicted, decay_tolerance, 0});
}

// ---- draw ----------------------------------------------------------------------------

const std::string tau = plot::italic("τ");
std::string sub(const std::string& base, const std::string& index, double pt) {
    return plot::italic(base) + plot::sub(index, pt);
}
std::string short_number(double x) { return plot::with_minus_signs(fmt::format("{:.4g}", x)); }
std::string eps_text(double eps) { return plot::italic("ε") + " = " + number_text(eps); }

// Left: the real-time motion, headroom above it for the clock and the legend.
void draw_real(plot::Axes& ax, const WickPairsRowResult& rr, const plot::Style& style,
               const std::string& head) {
    const core::WickImage& w = rr.images.front().w;
    const core::SpectralParams& p = w.real;
    const double pt = style.font.annotation;
    const bool harmonic = p.kind.regime == core::Regime::harmonic;
    for (std::size_t i = 0; i < rr.real.size(); ++i)
        ax.line(rr.real_t, rr.real[i].q, rr.real[i].name).color =
            style.cycle[harmonic                         ? i
                        : w.branch == WickBranch::bounce ? 0
                                                         : 1];
    ax.title = head + ": real time";
    ax.x.label = "time " + plot::italic("t");
    ax.y.label = plot::italic("q");
    ax.x.min = 0;
    ax.x.max = p.T;
    double lo = 0, hi = 0;
    for (const WickRealCurve& c : rr.real)
        for (double y : c.q) {
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
    ax.y.min = lo - 0.12 * (hi - lo);
    ax.y.max = hi + 0.55 * (hi - lo);
    ax.hline(0);
    // cos returns to its top at t = T under the legend: the pair's legend takes one row.
    ax.legend.position = plot::LegendPos::upper_right;
    ax.legend.columns = harmonic ? 2 : 1;
    auto& clock = ax.text(0.03, 0.96,
                          fmt::format("{} = {}, {} = {}", plot::italic("T"), short_number(p.T),
                                      sub("Ω", "0", pt), short_number(p.Omega0)),
                          plot::Coords::axes);
    clock.valign = plot::VAlign::top;
}

// The name of an image's closed form: cosh, sinh (harmonic), dc, nc (bounce), sc.
std::string image_function(const core::WickImage& w) {
    const bool bounce = w.branch == WickBranch::bounce;
    if (w.real.kind.regime == core::Regime::harmonic) return bounce ? "cosh" : "sinh";
    return bounce ? (w.real.kind.regime == core::Regime::even_dc ? "dc" : "nc") : "sc";
}

// The image(s), closed form and RK4 dots.
void draw_image_curves(plot::Axes& ax, const std::vector<WickImageCheck>& checks,
                       const plot::Style& style) {
    for (const WickImageCheck& c : checks) {
        const auto& w = c.w;
        const bool bounce = w.branch == WickBranch::bounce;
        auto& l = ax.line(
            c.t, c.q,
            fmt::format("{} {} on {}, {}", branch_name(w.branch), image_function(w),
                        archetype_text(core::archetype_of(w.image)), eps_text(w.image_energy)));
        l.color = style.cycle[bounce ? 0 : 1];
        auto& m = ax.markers(c.dots_t, c.dots_q, checks.size() == 1 || !bounce ? "RK4" : "");
        m.color = style.text;
        m.size = 0.75 * style.lines.marker_size;
    }
}

// The asymptotes at ±τ*, named in the legend (τ* = κ/Ω_L); the harmonic images have none
// (τ* = ∞, said in the title: no place inside the box is clear of both curves and τ = 0).
void draw_image_note(plot::Axes& ax, const core::WickImage& w0, const plot::Style& style) {
    const double pt = style.font.annotation;
    if (!std::isfinite(w0.tau_star)) {
        ax.title += fmt::format(", {}* = ∞", tau);
        return;
    }
    for (double s : {-w0.tau_star, w0.tau_star}) {
        auto& v = ax.vline(s);
        v.dash = plot::dash::dashed();
        v.color = style.text;
    }
    // A legend entry without data: the reference lines carry none.
    const std::vector<double> none{nan};
    auto& key = ax.line(none, none,
                        fmt::format("±{}* = {}/{} = {}", tau, plot::italic("κ"), sub("Ω", "L", pt),
                                    short_number(w0.tau_star)));
    key.color = style.text;
    key.dash = plot::dash::dashed();
}

// Middle: the image(s), closed form and RK4, the asymptotes at ±τ*.
void draw_image(plot::Axes& ax, const WickPairsRowResult& rr, const plot::Style& style,
                const std::string& head) {
    const std::vector<WickImageCheck>& checks = rr.images;
    const core::WickImage& w0 = checks.front().w;
    const double reach = checks.front().reach, y_top = rr.y_top;
    const bool both = checks.size() > 1 || w0.branch == WickBranch::transit;
    draw_image_curves(ax, checks, style);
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
    // The legend of a transit or the harmonic pair sits below its right half (lower right),
    // in room added there.
    ax.y.min = both ? -1.7 * y_top : 0;
    ax.y.max = y_top;
    ax.vline(0);
    if (both) ax.hline(0);
    // Where the curves leave room: above the bounce's U, below the right half of the
    // transit and of the harmonic pair.
    ax.legend.position = checks.size() > 1 || w0.branch == WickBranch::transit
                             ? plot::LegendPos::lower_right
                             : plot::LegendPos::upper_center;
    draw_image_note(ax, w0, style);
}

// The one line of the harmonic archetype (eq:simple_harmonic_sols): a stem at ω = Ω0
// (n = 1) with its weight on top, and the axis ticked in multiples of Ω0. A bar as wide as
// the others' would span a tick interval and read as a band of frequencies.
void draw_single_line(plot::Axes& ax, const WickPairsRowResult& rr, const std::string& label,
                      plot::Color color, const plot::Style& style) {
    const double f = rr.frequency.front(), h = rr.weight.front(), pt = style.font.annotation;
    auto& stem = ax.line({f, f}, {*ax.y.min, h}, label);
    stem.color = color;
    stem.width = 2 * style.lines.width;
    stem.role = "spectral line";
    ax.markers({f}, {h}, label).color = color;
    for (int n = 0; n * f < rr.w_max; ++n) {  // no label at the box's edge
        ax.x.ticks.push_back(n * f);
        ax.x.tick_labels.push_back(n == 0   ? "0"
                                   : n == 1 ? sub("Ω", "0", pt)
                                            : fmt::format("{}{}", n, sub("Ω", "0", pt)));
    }
}

// Right: the real-time spectrum against (4Ω0/ζ) e^{-ω τ*}.
void draw_spectrum(plot::Axes& ax, const WickPairsRowResult& rr, const WickPairsSpec& spec,
                   const plot::Style& style) {
    const core::WickImage& w = rr.images.front().w;
    const core::SpectralParams& p = w.real;
    const double pt = style.font.annotation;
    const bool sine = core::harmonic_kind(p) == core::Kind::sin;
    const std::string name = sine ? "|" + sub("s", "n", pt) + "|" : "|" + sub("c", "n", pt) + "|";
    const double hmax = *std::max_element(rr.weight.begin(), rr.weight.end());
    const bool finite = std::isfinite(w.tau_star);
    ax.title = "real-time spectrum";
    ax.x.label = "frequency " + plot::italic("ω") + " = " + plot::italic("n") + sub("Ω", "0", pt);
    ax.y.label = "weight";
    ax.y.scale = plot::Scale::log;
    ax.x.min = -p.Omega0;
    ax.x.max = rr.w_max;
    ax.y.min = spec.spectrum_floor * hmax / 3;
    ax.y.max = 3e4 * hmax;  // the legend above the line (4Ω0/ζ) e^{-ωτ*} <= 2.2 hmax
    ax.legend.position = plot::LegendPos::upper_right;
    const plot::Color color = style.cycle[sine ? 1 : 0];
    if (!finite) {
        draw_single_line(
            ax, rr, fmt::format("{}: one line, at {} = 1; {}* = ∞", name, plot::italic("n"), tau),
            color, style);
        return;
    }
    auto& bars = ax.bars(rr.frequency, rr.weight, 0.6 * p.Omega0,
                         fmt::format("{}: {} per {} read off", name, short_number(rr.decay.rate),
                                     plot::italic("n")));
    bars.color = color;
    bars.alpha = 0.6;
    auto& l = ax.line(rr.envelope_f, rr.envelope,
                      fmt::format("(4{}/{}) e{}, {}{}* = {}", sub("Ω", "0", pt), plot::italic("ζ"),
                                  plot::sup(plot::minus_sign + plot::italic("ω") + tau + "*", pt),
                                  sub("Ω", "0", pt), tau, short_number(p.Omega0 * w.tau_star)));
    l.color = style.text;
    l.dash = plot::dash::dashed();
}

// The summary's points: every regime's sweep, Ω_L τ* against κ, with the paper's name of
// the regime; returns the largest value.
double draw_sweep(plot::Axes& ax, const WickPairsResult& r, const plot::Style& style) {
    double top = 0;
    int colour = 0;
    for (const WickSweep& s : r.sweep) {
        std::vector<double> x, y;
        for (const WickSweepPoint& p : s.points) {
            x.push_back(p.kappa_spectrum);
            y.push_back(p.omega_tau_rk4);
            top = std::max({top, p.kappa_spectrum, p.omega_tau_rk4});
        }
        auto& m = ax.markers(
            x, y, fmt::format("{} {}", archetype_text(s.regime->archetype), s.regime->words));
        m.color = style.cycle[std::size_t(colour++) % style.cycle.size()];
        m.shape = colour % 2 ? plot::MarkerShape::circle : plot::MarkerShape::ring;
    }
    return top;
}

// The diagonal over [lo, hi] and both axes on that range, labelled.
void summary_axes(plot::Axes& ax, double lo, double hi, const plot::Style& style) {
    const double pt = style.font.annotation;
    auto& diag = ax.line({lo, hi}, {lo, hi}, "diagonal");
    diag.color = style.text;
    diag.dash = plot::dash::dashed();
    diag.width = 0.8 * style.lines.width;
    ax.x.min = ax.y.min = lo;
    ax.x.max = ax.y.max = hi;
    ax.x.label = plot::italic("κ") + " (spectrum: rate × " + sub("Ω", "L", pt) + "/" +
                 sub("Ω", "0", pt) + ")";
    ax.y.label = sub("Ω", "L", pt) + tau + "* (RK4 escape)";
    ax.legend.show = false;  // drawn beside it, in the key panel
}

// Where the sweeps crowd: the separatrices (κ → π/2) and the pure quartic, whose κ =
// K'(1/√2) is the same at every energy.
constexpr double zoom_lo = 1.54, zoom_hi = 1.96;

// The summary: every regime's sweep on the diagonal, the crowded square outlined.
void draw_summary(plot::Axes& ax, const WickPairsResult& r, const plot::Style& style) {
    const double top = 1.08 * draw_sweep(ax, r, style);
    summary_axes(ax, 0, top, style);
    auto& box = ax.line({zoom_lo, zoom_hi, zoom_hi, zoom_lo, zoom_lo},
                        {zoom_lo, zoom_lo, zoom_hi, zoom_hi, zoom_lo});
    box.color = style.text;
    box.width = 0.6 * style.lines.width;
    box.role = "zoom";
    ax.title = "summary: every regime";
}

// The outlined square, enlarged: the points near π/2 and K'(1/√2) apart, both named.
void draw_zoom(plot::Axes& ax, const WickPairsResult& r, const plot::Style& style) {
    draw_sweep(ax, r, style);
    summary_axes(ax, zoom_lo, zoom_hi, style);
    ax.title = fmt::format("summary, {} from {} to {}", plot::italic("κ"), number_text(zoom_lo),
                           number_text(zoom_hi));
    const double pt = style.font.annotation, quartic = core::complete_K_prime(0.5);
    // Beside the points, below the diagonal: right of π/2, under K'(1/√2).
    auto& sep = ax.text(std::numbers::pi / 2 + 0.05, std::numbers::pi / 2,
                        fmt::format("← separatrices: {} → π/2", plot::italic("κ")));
    sep.valign = plot::VAlign::center;
    sep.size = pt;
    auto& pure = ax.text(quartic + 0.016, quartic - 0.054,
                         fmt::format("pure quartic,\nany {}: K′(1/√2)", plot::italic("ε")));
    pure.halign = plot::HAlign::center;
    pure.valign = plot::VAlign::top;
    pure.size = pt;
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

}  // namespace

WickPairsResult compute(const Experiment&, const WickPairsSpec& spec) {
    WickPairsResult out;
    for (const WickPairsRow& row : spec.rows) out.rows.push_back(compute_row(row, spec));
    for (const WickRegime& r : wick_regimes()) {
        if (r.archetype.sigma == 0) continue;  // τ* = ∞
        WickSweep s{&r, {}};
        for (double eps : sweep_energies(r, spec.sweep)) {
            const WickSweepPoint& p = s.points.emplace_back(sweep_point(r, eps, spec));
            out.worst = std::max(out.worst,
                                 std::abs(p.omega_tau_rk4 - p.kappa_spectrum) / p.kappa_spectrum);
        }
        out.sweep.push_back(std::move(s));
    }
    return out;
}

Json figure_data(const Experiment& e, const WickPairsSpec& spec, const WickPairsResult& r) {
    Json rows = Json::array();
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        rows.push_back(row_json(spec.rows[i], r.rows[i], spec.escape_level));
    Json sweep = Json::array();
    for (const WickSweep& s : r.sweep)
        for (const WickSweepPoint& p : s.points)
            sweep.push_back(Json::object({{"regime", std::string(s.regime->name)},
                                          {"epsilon", p.epsilon},
                                          {"kappa", p.kappa},
                                          {"kappa_spectrum", p.kappa_spectrum},
                                          {"kappa_spectrum_strict", p.strict},
                                          {"Omega_L_tau_star_rk4", p.omega_tau_rk4}}));
    return Json::object({{"samples", spec.samples},
                         {"markers", spec.markers},
                         {"escape_level", spec.escape_level},
                         {"spectrum_floor", spec.spectrum_floor},
                         {"tolerance", e.figure.tolerance},
                         {"escape_tolerance", escape_tolerance},
                         {"decay_tolerance", decay_tolerance},
                         {"rows", std::move(rows)},
                         {"sweep", std::move(sweep)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const WickPairsSpec& spec,
                                   const WickPairsResult& r) {
    std::vector<Metric> out;
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        row_metrics(out, spec.rows[i], r.rows[i], e.figure.tolerance);
    out.push_back({"summary: Ω_L τ* (RK4 escape) − κ (spectrum), relative, worst of the sweep",
                   r.worst, escape_tolerance, 0});
    return out;
}

plot::Figure draw(const Experiment& e, const WickPairsSpec& spec, const WickPairsResult& r,
                  const plot::Style& style) {
    const int n = int(spec.rows.size());
    plot::Figure fig = detail::make_figure(e, style, n + 1, 3, 3 * (n + 1));
    for (int i = 0; i < n; ++i) {
        const WickPairsRow& row = spec.rows[std::size_t(i)];
        const WickPairsRowResult& rr = r.rows[std::size_t(i)];
        const std::string head =
            fmt::format("{}{}, {}", row.label.empty() ? "" : plot::escape_markup(row.label) + ": ",
                        archetype_text(wick_regime(row.regime).archetype), eps_text(row.epsilon));
        draw_real(fig.panel(i, 0), rr, style, head);
        draw_image(fig.panel(i, 1), rr, style, head);
        draw_spectrum(fig.panel(i, 2), rr, spec, style);
    }
    // The last row: the summary, the square where its points crowd, and their key.
    draw_summary(fig.panel(n, 0), r, style);
    draw_zoom(fig.panel(n, 1), r, style);
    draw_key(fig.panel(n, 2), fig.panel(n, 0));
    return fig;
}

}  // namespace quartic::report
