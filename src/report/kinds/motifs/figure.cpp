// SPDX-License-Identifier: BSD-3-Clause
// kind: motifs, drawn from compute.cpp's result: a row per motif (the pendulum's θ'/ω0,
// the double well's q), its three motions with RK4 dots, their lines on a log scale with
// their envelopes, and at the right the kernels at the separatrices in ω/Ω_L: on a linear
// axis (top) and on a log axis with the near-separatrix combs read against them (bottom).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/text.hpp"
#include "report/kinds/motifs/spec.hpp"

namespace quartic::report {
namespace {

using plot::italic;

// A symbol with an index, "Ω" with "L" below it, at the annotation size pt.
std::string sub(const std::string& base, const std::string& index, double pt) {
    return italic(base) + plot::sub(index, pt);
}

std::string omega_l(const plot::Style& style) { return sub("Ω", "L", style.font.annotation); }
std::string omega_0(const plot::Style& style) { return sub("ω", "0", style.font.annotation); }

// The scaled variables of a motif: ω0 for the pendulum, Ω_L for the quartic.
std::string scale_of(Motif m, const plot::Style& style) {
    return m == Motif::pendulum ? omega_0(style) : omega_l(style);
}

// "libration, e = 0.5" or "trapped, ε = −0.25": the regime in the paper's words.
std::string case_label(const MotifCase& c) {
    const bool pendulum = c.motif == Motif::pendulum;
    const std::string where = pendulum ? c.regime : c.dc_even ? "trapped" : "crossing";
    return fmt::format("{}, {} = {}", where, italic(pendulum ? "e" : "ε"),
                       detail::number_text(c.energy));
}

std::string parity_label(const MotifCase& c) {
    return c.dc_even ? "DC + even " + italic("n") : "odd " + italic("n");
}

void draw_motion(plot::Axes& ax, const std::vector<MotifCase>& row, const MotifsSpec& spec,
                 const plot::Style& style) {
    const Motif m = row.front().motif;
    ax.title = m == Motif::pendulum
                   ? "Pendulum " + italic("θ") + "″ + " + omega_0(style) + "² sin " + italic("θ") +
                         " = 0: " + italic("θ") + "′/" + omega_0(style)
                   : "Double well " + detail::archetype_text({1, -1}) + ": " + italic("q");
    for (std::size_t i = 0; i < row.size(); ++i)
        ax.line(row[i].t, row[i].q, case_label(row[i])).color = style.cycle[i];
    for (const MotifCase& c : row) {
        auto& dots = ax.markers(c.rk4_t, c.rk4_q, "RK4");
        dots.color = style.text;
        dots.size = 0.55 * style.lines.marker_size;
    }
    ax.hline(0);
    ax.x.label = scale_of(m, style) + " " + italic("t");
    ax.x.min = 0;
    ax.x.max = spec.window;
    ax.x.margin = 0;
    double lo = 0, hi = 0;
    for (const MotifCase& c : row) {
        lo = std::min(lo, *std::min_element(c.q.begin(), c.q.end()));
        hi = std::max(hi, *std::max_element(c.q.begin(), c.q.end()));
    }
    ax.y.min = lo - 0.05 * (hi - lo);
    ax.y.max = hi + 0.7 * (hi - lo);  // the legend above the curves
    ax.legend.position = plot::LegendPos::upper_center;
    ax.legend.columns = 2;
}

void draw_spectrum(plot::Axes& ax, const std::vector<MotifCase>& row, const MotifsSpec& spec,
                   const plot::Style& style) {
    const Motif m = row.front().motif;
    const std::string s = scale_of(m, style);
    const double pt = style.font.annotation;
    ax.title = "Lines of " + italic(m == Motif::pendulum ? "θ" : "q") +
               (m == Motif::pendulum ? "′" : "") + " at " + italic("n") + sub("Ω", "0", pt) +
               ", their envelopes dashed";
    double top = 0, bottom = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < row.size(); ++i) {
        const MotifCase& c = row[i];
        auto& env = ax.line(c.envelope_u, c.envelope_w);
        env.color = style.cycle[i];
        env.dash = plot::dash::dashed();
        env.width = 0.7 * style.lines.width;
        auto& dots = ax.markers(c.line_u, c.line_w, case_label(c) + ": " + parity_label(c));
        dots.color = style.cycle[i];
        dots.shape = i == 1 ? plot::MarkerShape::ring : plot::MarkerShape::circle;
        top = std::max(top, *std::max_element(c.line_w.begin(), c.line_w.end()));
        for (std::size_t j = 0; j < c.line_u.size(); ++j)
            if (c.line_u[j] <= spec.frequency_max) bottom = std::min(bottom, c.line_w[j]);
    }
    ax.y.scale = plot::Scale::log;
    ax.y.min = bottom / 3;
    ax.y.max = 3e3 * top;  // the legend above the lines
    ax.x.min = 0;
    ax.x.max = spec.frequency_max;
    ax.x.label = italic("ω") + "/" + s;
    ax.y.label = "weight";
    ax.legend.position = plot::LegendPos::upper_right;
}

// The kernels times ζ: the pendulum's and the double well's 1/cosh, the (−1, +1) 1/sinh.
void draw_kernels(plot::Axes& ax, const MotifsKernels& k, const plot::Style& style) {
    auto& p =
        ax.line(k.u, k.pendulum, "pendulum " + italic("θ") + "′: 1/cosh(π" + italic("u") + "/2)");
    p.color = style.cycle[0];
    p.width = 2.6 * style.lines.width;
    p.alpha = 0.45;
    auto& c = ax.line(
        k.u, k.quartic_cosh,
        detail::archetype_text({1, -1}) + " " + italic("q") + ": 1/cosh(π" + italic("u") + "/2)");
    c.color = style.text;
    c.dash = plot::dash::dashed();
    auto& s = ax.line(
        k.u, k.quartic_sinh,
        detail::archetype_text({-1, 1}) + " " + italic("q") + ": 1/sinh(π" + italic("u") + "/2)");
    s.color = style.cycle[3];
    ax.x.min = 0;
    ax.x.max = k.u.back();
    ax.x.label = italic("u") + " = " + italic("ω") + "/" + omega_l(style) + " (pendulum " +
                 italic("ω") + "/" + omega_0(style) + ")";
    ax.legend.position = plot::LegendPos::upper_right;
}

// The lines near the separatrix over their kernel's scale (4Ω0, 2Ω0/ζ), on the kernels.
void draw_readings(plot::Axes& ax, const MotifsResult& r, const plot::Style& style) {
    for (std::size_t m = 0; m < r.rows.size(); ++m) {
        const MotifCase& c = r.rows[m][1];
        auto& dots = ax.markers(c.line_u, c.reading_w,
                                (m == 0 ? "pendulum, " : "double well, ") + case_label(c));
        dots.color = style.cycle[m == 0 ? 0 : 1];
        dots.shape = m == 0 ? plot::MarkerShape::circle : plot::MarkerShape::ring;
        dots.size = 1.3 * style.lines.marker_size;
    }
}

}  // namespace

plot::Figure draw(const Experiment& e, const MotifsSpec& spec, const MotifsResult& r,
                  const plot::Style& style) {
    plot::Figure fig = detail::make_figure(e, style, 2, 3, 6);
    for (int row = 0; row < 2; ++row) {
        draw_motion(fig.panel(row, 0), r.rows[std::size_t(row)], spec, style);
        draw_spectrum(fig.panel(row, 1), r.rows[std::size_t(row)], spec, style);
    }
    plot::Axes& linear = fig.panel(0, 2);
    linear.title = "Kernels at the separatrices, times " + italic("ζ");
    draw_kernels(linear, r.kernels, style);
    linear.y.min = 0;
    linear.y.max = 1.6;
    plot::Axes& log = fig.panel(1, 2);
    log.title = "Near the separatrix the lines read the kernel";
    draw_kernels(log, r.kernels, style);
    draw_readings(log, r, style);
    log.y.scale = plot::Scale::log;
    log.y.min = 1e-4;
    log.y.max = 1e3;
    return fig;
}

}  // namespace quartic::report
