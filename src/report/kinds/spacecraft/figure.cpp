// SPDX-License-Identifier: BSD-3-Clause
// Fig. 2 (sec:spacecraft): torque-free rotation about the principal axes, one column per
// body. Time row: the rates of the major, intermediate and minor axes (red, green, blue,
// the paper's colours) over one period from the canonical phase, RK4 as lines and the
// spectral series (eq:spectral_osc for the axis quartics of eq:proof_space_class) as
// dots, with the half period marked. Spectrum row: the coefficients of the parity
// channels at nΩ0 on a log axis, bars for the stable axes 1 and 3 (the DC term as the
// paper's c0 = 2·DC at frequency 0), rings for the intermediate axis, the continuum
// kernels 1/sinh and 1/cosh through them (eq:spectral_sep times ΔΩ = 2Ω0) and RK4's
// Fourier coefficients over them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/spacecraft/spec.hpp"

namespace quartic::report {
namespace {

using detail::SpacecraftSolution;
using detail::TimeSamples;

// The relative size below which a harmonic is not checked relatively (SCHEMA.md).
constexpr double significant_harmonics = 1e-6;

const std::string Omega = plot::italic("Ω");
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// "Axis 1 (major)", ... for principal axes 1, 2, 3.
std::string axis_label(int p) {
    static const char* role[] = {"major", "intermediate", "minor"};
    return fmt::format("Axis {} ({})", p, role[p - 1]);
}

// The paper's colours: red, green, blue for the major, intermediate, minor axis.
plot::Color axis_colour(int p, const plot::Style& style) {
    return p == 1 ? style.cycle[1] : p == 2 ? style.cycle[2] : style.cycle[0];
}

// A tick value with at most 4 significant digits and a real minus sign.
std::string tick_text(double v) {
    return plot::with_minus_signs(fmt::format("{:.4g}", std::abs(v) < 1e-12 ? 0.0 : v));
}

std::string column_title(const SpacecraftColumn& c, bool markup) {
    if (!c.label.empty()) return markup ? plot::escape_markup(c.label) : c.label;
    const auto T = detail::symbol("T", markup), C = detail::symbol("C", markup);
    if (c.normalized)
        return fmt::format("{}₁ = {}, {} = {}", C, detail::number_text(c.C1), T,
                           detail::number_text(c.T));
    const auto I = detail::symbol("I", markup), w = detail::symbol("ω", markup);
    return fmt::format("{} = ({}, {}, {}), {}(0) = ({}, {}, {})", I, tick_text(c.inertia[0]),
                       tick_text(c.inertia[1]), tick_text(c.inertia[2]), w, tick_text(c.omega0[0]),
                       tick_text(c.omega0[1]), tick_text(c.omega0[2]));
}

// Ticks at 0, T/2, T, ... (every half period up to two periods, then whole periods, at
// most 8), labelled with their values; the half periods marked by vertical lines.
void time_axis(plot::Axes& ax, double T, double periods) {
    const double step = periods <= 2 ? T / 2 : std::ceil(periods / 8) * T;
    for (int i = 0; i * step <= periods * T * (1 + 1e-12); ++i) {
        ax.x.ticks.push_back(i * step);
        ax.x.tick_labels.push_back(tick_text(i * step));
    }
    for (int m = 0; (m + 0.5) * T < periods * T; ++m) ax.vline((m + 0.5) * T);
    ax.x.min = 0;
    ax.x.max = periods * T;
    ax.x.margin = 0;
}

double largest_value(const TimeSamples& t) {
    double m = 0;
    for (const auto& v : t.rk4)
        for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

void draw_time(plot::Axes& ax, const TimeSamples& t, double T, const SpacecraftSpec& spec,
               bool labelled, const plot::Style& style) {
    for (int p = 1; p <= 3; ++p) {
        const std::string label = labelled ? axis_label(p) : "";
        auto& line = ax.line(t.line_t, t.rk4[std::size_t(p - 1)], label);
        line.color = axis_colour(p, style);
        auto& dots = ax.markers(t.dot_t, t.series[std::size_t(p - 1)], label);
        dots.color = axis_colour(p, style);
        dots.size = 0.8 * style.lines.marker_size;
    }
    if (labelled) {  // what the lines and the dots are, in the legend only
        ax.line({nan}, {nan}, "RK4").color = style.text;
        auto& dot = ax.markers({nan}, {nan}, "spectral series");
        dot.color = style.text;
        dot.size = 0.8 * style.lines.marker_size;
    }
    ax.hline(0);
    time_axis(ax, T, spec.periods);
    const double top = 1.2 * std::max(largest_value(t), 1e-300);
    ax.y.min = -top;
    ax.y.max = top;
}

// ---- compute: the spectrum panel -----------------------------------------------------

// The harmonics n >= 0 of the frequency range, and a half spacing beyond its ends (bars
// are Ω0 wide at most).
std::vector<int> harmonics_in_range(double Omega0, Interval range) {
    std::vector<int> n;
    for (int i = std::max(0, int(std::ceil(range.lo / Omega0 - 0.5)));
         i * Omega0 <= range.hi + Omega0 / 2; ++i)
        n.push_back(i);
    return n;
}

// The lines principal axis p carries (eq:proof_space_class): its DC term and harmonics.
std::vector<int> allowed_harmonics(const SpacecraftSolution& s, int p,
                                   const std::vector<int>& shown) {
    const core::BodyAxis& a = s.body.axes()[std::size_t(s.user_axis[std::size_t(p - 1)])];
    std::vector<int> n;
    for (int i : shown) {
        const bool carried = i == 0
                                 ? a.dc != 0
                                 : std::any_of(a.harmonics.begin(), a.harmonics.end(),
                                               [i](const core::Harmonic& h) { return h.n == i; });
        if (carried) n.push_back(i);
    }
    return n;
}

// The analytic lines, the kernels ΔΩ/sinh(κΩ/Ω_L) (intermediate axis) and
// ΔΩ/cosh(κΩ/Ω_L) (stable axes), and RK4's Fourier amplitudes at every harmonic shown,
// whether the axis carries it or not: the forbidden ones lie far below the weight axis.
SpacecraftSpectrum spectrum_panel(const SpacecraftSolution& s, const SpacecraftSpec& spec) {
    SpacecraftSpectrum out;
    const double w0 = s.body.Omega0();
    out.shown = harmonics_in_range(w0, spec.frequency_range);
    for (int p = 1; p <= 3; ++p) {
        const auto i = std::size_t(p - 1);
        for (int n : allowed_harmonics(s, p, out.shown)) {
            out.line_frequency[i].push_back(n * w0);
            out.line_weight[i].push_back(detail::drawn_weight(s, s.analytic, p, n));
        }
    }
    if (spec.envelopes) {
        out.envelope_frequency =
            core::linear_grid(spec.frequency_range.lo, spec.frequency_range.hi, 400);
        for (int p = 1; p <= 3; ++p)
            out.envelope[std::size_t(p - 1)] = detail::sampled(
                out.envelope_frequency, [&](double v) { return detail::drawn_envelope(s, p, v); });
    }
    if (spec.numerical_spectrum) {
        for (int n : out.shown) out.numerical_frequency.push_back(n * w0);
        for (int p = 1; p <= 3; ++p)
            for (int n : out.shown)
                out.numerical_weight[std::size_t(p - 1)].push_back(
                    detail::drawn_weight(s, s.numerical.spectrum, p, n));
    }
    return out;
}

// ---- draw ----------------------------------------------------------------------------

void draw_lines(plot::Axes& ax, const SpacecraftSpectrum& sp, double w0, bool labelled,
                const plot::Style& style) {
    const auto rings = [&](std::vector<double> x, std::vector<double> h, const std::string& label,
                           const std::string& role) {
        auto& m = ax.markers(std::move(x), std::move(h), label);
        m.role = role;
        m.shape = plot::MarkerShape::ring;
        m.size = 1.5 * style.lines.marker_size;
        m.color = axis_colour(2, style);
    };
    for (int p : {1, 3, 2}) {
        const auto& x = sp.line_frequency[std::size_t(p - 1)];
        const auto& h = sp.line_weight[std::size_t(p - 1)];
        // The rings go over the bars of the odd stable axis (same harmonics); an empty
        // ring after the bars of axis 1 puts the legend in the order 1, 2, 3.
        if (p == 2) {
            rings(x, h, "", "spectral lines axis 2");
            continue;
        }
        auto& bars = ax.bars(x, h, 0.7 * w0, labelled ? axis_label(p) : "");
        bars.color = axis_colour(p, style);
        bars.role = fmt::format("spectral lines axis {}", p);
        bars.alpha = 0.45;
        if (p == 1 && labelled) rings({nan}, {nan}, axis_label(2), "legend sample");
    }
}

void draw_envelopes(plot::Axes& ax, const SpacecraftSpectrum& sp, bool labelled,
                    const plot::Style& style) {
    const auto kernel = [&](const char* name) {
        return labelled ? "Δ" + Omega + "/" + name + "(" + plot::italic("κΩ") + "/" + Omega +
                              plot::sub("L", style.font.legend) + ")"
                        : std::string();
    };
    for (int p : {2, 1, 3}) {
        auto& l = ax.line(sp.envelope_frequency, sp.envelope[std::size_t(p - 1)],
                          kernel(p == 2 ? "sinh" : "cosh"));
        l.color = style.text;
        l.width = 0.8 * style.lines.width;
        l.dash = p == 2 ? plot::dash::dashed() : plot::dash::dash_dot();
    }
}

void draw_numerical(plot::Axes& ax, const SpacecraftSpectrum& sp, bool labelled,
                    const plot::Style& style) {
    for (int p = 1; p <= 3; ++p) {
        auto& dots = ax.markers(sp.numerical_frequency, sp.numerical_weight[std::size_t(p - 1)],
                                labelled ? "RK4 (Fourier)" : "");
        dots.color = style.text;
        dots.size = 0.55 * style.lines.marker_size;
    }
}

void draw_spectrum(plot::Axes& ax, const SpacecraftColumnResult& c, const SpacecraftSpec& spec,
                   bool labelled, const plot::Style& style) {
    draw_lines(ax, c.spectrum, c.solution.body.Omega0(), labelled, style);
    if (spec.envelopes) draw_envelopes(ax, c.spectrum, labelled, style);
    if (spec.numerical_spectrum) draw_numerical(ax, c.spectrum, labelled, style);
    ax.x.min = spec.frequency_range.lo;
    ax.x.max = spec.frequency_range.hi;
    ax.y.scale = plot::Scale::log;
    ax.y.min = spec.weight_range.lo;
    ax.y.max = spec.weight_range.hi;
}

std::vector<Metric> column_metrics(const SpacecraftSolution& s, const TimeSamples* t,
                                   const SpacecraftSpec& spec, double tolerance) {
    const std::string title = column_title(*s.column, false);
    const double drift = s.numerical.energy_drift;
    std::vector<Metric> m{
        {title + ": coefficients, |analytic − RK4| / largest", s.max_error(), tolerance, drift},
        {title + ": coefficients above 1e-6 of the largest, relative", s.max_relative(),
         spec.relative_tolerance, drift}};
    if (t)
        m.push_back(
            {title + ": ω(t), |series − RK4| / max|ω|", t->max_error, tolerance, t->energy_drift});
    return m;
}

// One scale for the time row when every column draws the same normalized amplitude.
bool same_amplitudes(const SpacecraftSpec& spec) {
    return std::all_of(spec.columns.begin(), spec.columns.end(), [&](const SpacecraftColumn& c) {
        return c.normalized && c.C1 == spec.columns.front().C1;
    });
}

}  // namespace

SpacecraftResult compute(const Experiment&, const SpacecraftSpec& spec) {
    SpacecraftResult out;
    const auto row_of = [&](SpacecraftRow r) {
        const auto it = std::find(spec.rows.begin(), spec.rows.end(), r);
        return it == spec.rows.end() ? -1 : int(it - spec.rows.begin());
    };
    out.time_row = row_of(SpacecraftRow::time);
    out.spectrum_row = row_of(SpacecraftRow::spectrum);
    for (const SpacecraftColumn& col : spec.columns) {
        SpacecraftColumnResult& c = out.columns.emplace_back(
            SpacecraftColumnResult{detail::solve_column(col, spec, significant_harmonics), {}, {}});
        if (out.time_row >= 0) c.time = detail::time_samples(c.solution, spec);
        if (out.spectrum_row >= 0) c.spectrum = spectrum_panel(c.solution, spec);
    }
    return out;
}

Json figure_data(const Experiment& e, const SpacecraftSpec& spec, const SpacecraftResult& r) {
    Json columns = Json::array();
    for (const SpacecraftColumnResult& c : r.columns) {
        const int n_shown = int(spec.frequency_range.hi / c.solution.body.Omega0());
        columns.push_back(
            detail::column_json(c.solution, c.time, n_shown, spec, e.figure.tolerance));
    }
    Json row_names = Json::array();
    for (SpacecraftRow row : spec.rows) row_names.push_back(to_string(row));
    return Json::object(
        {{"rows", std::move(row_names)},
         {"frequency_range", Json::array({spec.frequency_range.lo, spec.frequency_range.hi})},
         {"weight_range", Json::array({spec.weight_range.lo, spec.weight_range.hi})},
         {"dc_drawn_as", "c0 = 2 DC at frequency 0"},
         {"tolerance", e.figure.tolerance},
         {"relative_tolerance", spec.relative_tolerance},
         {"significant", significant_harmonics},
         {"columns", std::move(columns)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const SpacecraftSpec& spec,
                                   const SpacecraftResult& r) {
    std::vector<Metric> out;
    for (const SpacecraftColumnResult& c : r.columns)
        for (Metric& m : column_metrics(c.solution, r.time_row >= 0 ? &c.time : nullptr, spec,
                                        e.figure.tolerance))
            out.push_back(std::move(m));
    return out;
}

plot::Figure draw(const Experiment& e, const SpacecraftSpec& spec, const SpacecraftResult& r,
                  const plot::Style& style) {
    const int cols = int(spec.columns.size()), rows = int(spec.rows.size());
    plot::Figure fig = detail::make_figure(e, style, rows, cols, rows * cols);
    fig.share_y = same_amplitudes(spec);
    for (int c = 0; c < cols; ++c) {
        const SpacecraftColumnResult& col = r.columns[std::size_t(c)];
        const bool last = c == cols - 1;
        if (r.time_row >= 0) {
            plot::Axes& ax = fig.panel(r.time_row, c);
            draw_time(ax, col.time, col.solution.body.T(), spec, last, style);
            if (c == 0) {
                ax.y.label = "Angular velocity";
                ax.x.label = "Time";
            }
        }
        if (r.spectrum_row >= 0) {
            plot::Axes& ax = fig.panel(r.spectrum_row, c);
            draw_spectrum(ax, col, spec, last, style);
            if (c == 0) {
                ax.y.label = "Spectral weight";
                ax.x.label = "Frequency " + Omega;
            }
        }
        fig.panel(0, c).title = column_title(*col.solution.column, true);
        for (int row = 0; row < rows; ++row) {  // one legend per row, beside its last column
            plot::Axes& ax = fig.panel(row, c);
            ax.legend.show = last;
            ax.legend.position = plot::LegendPos::outside_right;
        }
    }
    return fig;
}

}  // namespace quartic::report
