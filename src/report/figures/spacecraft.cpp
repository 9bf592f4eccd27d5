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
#include "report/figures/builders.hpp"
#include "report/figures/common.hpp"
#include "report/figures/spacecraft_column.hpp"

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

void draw_lines(plot::Axes& ax, const SpacecraftSolution& s, const std::vector<int>& shown,
                bool labelled, const plot::Style& style) {
    const double w0 = s.body.Omega0();
    const auto rings = [&](std::vector<double> x, std::vector<double> h, const std::string& label,
                           const std::string& role) {
        auto& m = ax.markers(std::move(x), std::move(h), label);
        m.role = role;
        m.shape = plot::MarkerShape::ring;
        m.size = 1.5 * style.lines.marker_size;
        m.color = axis_colour(2, style);
    };
    for (int p : {1, 3, 2}) {
        std::vector<double> x, h;
        for (int n : allowed_harmonics(s, p, shown)) {
            x.push_back(n * w0);
            h.push_back(detail::drawn_weight(s, s.analytic, p, n));
        }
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

// ΔΩ/sinh(κΩ/Ω_L) through the intermediate axis, ΔΩ/cosh(κΩ/Ω_L) through each stable axis.
void draw_envelopes(plot::Axes& ax, const SpacecraftSolution& s, Interval range, bool labelled,
                    const plot::Style& style) {
    const auto f = core::linear_grid(range.lo, range.hi, 400);
    const auto kernel = [&](const char* name) {
        return labelled ? "Δ" + Omega + "/" + name + "(" + plot::italic("κΩ") + "/" + Omega +
                              plot::sub("L", style.font.legend) + ")"
                        : std::string();
    };
    for (int p : {2, 1, 3}) {
        auto& l = ax.line(
            f, detail::sampled(f, [&](double v) { return detail::drawn_envelope(s, p, v); }),
            kernel(p == 2 ? "sinh" : "cosh"));
        l.color = style.text;
        l.width = 0.8 * style.lines.width;
        l.dash = p == 2 ? plot::dash::dashed() : plot::dash::dash_dot();
    }
}

// RK4's Fourier amplitudes at every harmonic shown, whether the axis carries it or not:
// the forbidden ones lie far below the weight axis.
void draw_numerical(plot::Axes& ax, const SpacecraftSolution& s, const std::vector<int>& shown,
                    bool labelled, const plot::Style& style) {
    for (int p = 1; p <= 3; ++p) {
        std::vector<double> x, y;
        for (int n : shown) {
            x.push_back(n * s.body.Omega0());
            y.push_back(detail::drawn_weight(s, s.numerical.spectrum, p, n));
        }
        auto& dots = ax.markers(x, y, labelled ? "RK4 (Fourier)" : "");
        dots.color = style.text;
        dots.size = 0.55 * style.lines.marker_size;
    }
}

void draw_spectrum(plot::Axes& ax, const SpacecraftSolution& s, const SpacecraftSpec& spec,
                   bool labelled, const plot::Style& style) {
    const std::vector<int> shown = harmonics_in_range(s.body.Omega0(), spec.frequency_range);
    draw_lines(ax, s, shown, labelled, style);
    if (spec.envelopes) draw_envelopes(ax, s, spec.frequency_range, labelled, style);
    if (spec.numerical_spectrum) draw_numerical(ax, s, shown, labelled, style);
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

BuiltFigure build_figure(const Experiment& e, const SpacecraftSpec& spec,
                         const plot::Style& style) {
    const int cols = int(spec.columns.size()), rows = int(spec.rows.size());
    BuiltFigure out;
    out.figure = detail::make_figure(e, style, rows, cols, rows * cols);
    out.figure.share_y = same_amplitudes(spec);
    const auto row_of = [&](SpacecraftRow r) {
        const auto it = std::find(spec.rows.begin(), spec.rows.end(), r);
        return it == spec.rows.end() ? -1 : int(it - spec.rows.begin());
    };
    const int time_row = row_of(SpacecraftRow::time),
              spectrum_row = row_of(SpacecraftRow::spectrum);
    Json columns = Json::array();
    for (int c = 0; c < cols; ++c) {
        const SpacecraftColumn& col = spec.columns[std::size_t(c)];
        const SpacecraftSolution s = detail::solve_column(col, spec, significant_harmonics);
        TimeSamples t;
        if (time_row >= 0) {
            t = detail::time_samples(s, spec);
            plot::Axes& ax = out.figure.panel(time_row, c);
            draw_time(ax, t, s.body.T(), spec, c == cols - 1, style);
            if (c == 0) {
                ax.y.label = "Angular velocity";
                ax.x.label = "Time";
            }
        }
        if (spectrum_row >= 0) {
            plot::Axes& ax = out.figure.panel(spectrum_row, c);
            draw_spectrum(ax, s, spec, c == cols - 1, style);
            if (c == 0) {
                ax.y.label = "Spectral weight";
                ax.x.label = "Frequency " + Omega;
            }
        }
        out.figure.panel(0, c).title = column_title(col, true);
        for (int r = 0; r < rows; ++r) {  // one legend per row, beside its last column
            plot::Axes& ax = out.figure.panel(r, c);
            ax.legend.show = c == cols - 1;
            ax.legend.position = plot::LegendPos::outside_right;
        }
        const int n_shown = int(spec.frequency_range.hi / s.body.Omega0());
        columns.push_back(detail::column_json(s, t, n_shown, spec, e.figure.tolerance));
        for (Metric& m : column_metrics(s, time_row >= 0 ? &t : nullptr, spec, e.figure.tolerance))
            out.metrics.push_back(std::move(m));
    }
    Json row_names = Json::array();
    for (SpacecraftRow r : spec.rows) row_names.push_back(to_string(r));
    out.data = Json::object(
        {{"rows", std::move(row_names)},
         {"frequency_range", Json::array({spec.frequency_range.lo, spec.frequency_range.hi})},
         {"weight_range", Json::array({spec.weight_range.lo, spec.weight_range.hi})},
         {"dc_drawn_as", "c0 = 2 DC at frequency 0"},
         {"tolerance", e.figure.tolerance},
         {"relative_tolerance", spec.relative_tolerance},
         {"significant", significant_harmonics},
         {"columns", std::move(columns)}});
    return out;
}

}  // namespace quartic::report
