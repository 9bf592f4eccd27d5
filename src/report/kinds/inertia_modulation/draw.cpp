// SPDX-License-Identifier: BSD-3-Clause
// kind: inertia_modulation, the drawing: a row per body, three panels. ω1, ω2, ω3(t) with
// each deployment shaded and the flips (sign changes of the rate about the intermediate
// axis of the moment) marked; δ(t) = 2 E I_mid / L² − 1 with the separatrix at 0 and the
// axis that carries the DC term written on each side; T(t), T/2 and the spacing of
// successive flips, with RK4's flip interval against T/2 after each segment.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/text.hpp"
#include "report/kinds/inertia_modulation/draw.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"
#include "report/kinds/inertia_modulation/view.hpp"

namespace quartic::report {
namespace detail {

plot::Color axis_colour(int axis, const plot::Style& style) {
    static const std::size_t cycle_index[] = {1, 2, 0};
    return style.cycle[cycle_index[axis - 1] % style.cycle.size()];
}

void shade_deployments(plot::Axes& ax, const ModulationRow& row, double lo, double hi,
                       const plot::Style& style) {
    for (const core::Deployment& d : row.schedule) {
        auto& a = ax.area({d.t0, d.t1}, {lo, lo});
        a.y2 = {hi, hi};
        a.color = style.text;
        a.alpha = 0.08;
        a.role = "deployment";
    }
    ax.y.min = lo;
    ax.y.max = hi;
}

}  // namespace detail

namespace {

using detail::axis_colour;
using detail::shade_deployments;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const char* const rank_name[] = {"major", "intermediate", "minor"};

void draw_rates(plot::Axes& ax, const ModulationRow& row, const ModulationRowResult& r,
                const plot::Style& style) {
    double top = 0;
    for (const core::Vec3& w : r.omega)
        for (double c : w) top = std::max(top, std::abs(c));
    shade_deployments(ax, row, -1.25 * top, 1.45 * top, style);
    for (int a = 1; a <= 3; ++a) {
        std::vector<double> y;
        for (const core::Vec3& w : r.omega) y.push_back(w[std::size_t(a - 1)]);
        auto& l = ax.line(r.t, y, detail::indexed("ω", a, true, style.font.legend));
        l.color = axis_colour(a, style);
        l.role = "omega";
    }
    auto& m = ax.markers(r.flips, std::vector<double>(r.flips.size(), 0.0), "flip");
    m.shape = plot::MarkerShape::diamond;
    m.color = style.text;
    m.size = 0.8 * style.lines.marker_size;
    m.role = "flip";
    ax.legend.position = plot::LegendPos::upper_right;
    ax.legend.columns = 4;
    ax.y.label = "<i>ω</i>";
}

// "DC on axis 3 (minor)" for the samples on one side of the separatrix, or the rank alone.
std::string side_text(const ModulationRowResult& r, bool below) {
    std::vector<int> axes;
    for (const core::InstantTaxonomy& x : r.taxonomy)
        if (x.dc_axis != 0 && (x.delta < 0) == below &&
            std::find(axes.begin(), axes.end(), x.dc_axis) == axes.end())
            axes.push_back(x.dc_axis);
    const std::string rank = below ? "major" : "minor";
    if (axes.empty()) return fmt::format("DC on the {} axis", rank);
    std::string names;
    for (std::size_t i = 0; i < axes.size(); ++i)
        names += (i ? ", then " : "") + fmt::format("axis {}", axes[i]);
    return fmt::format("DC on {} ({})", names, rank);
}

// "separatrix" on the dashed line δ = 0 at the right end, on the side the curve has
// left after the last segment (the moments are constant there, so is δ).
void label_separatrix(plot::Axes& ax, const ModulationRowResult& r, const plot::Style& style) {
    auto& s = ax.text(r.t.back(), 0, "separatrix ");
    s.halign = plot::HAlign::right;
    s.valign = r.taxonomy.back().delta < 0 ? plot::VAlign::bottom : plot::VAlign::top;
    s.size = 0.85 * style.font.annotation;
}

void draw_delta(plot::Axes& ax, const ModulationRow& row, const ModulationRowResult& r,
                const plot::Style& style) {
    double lo = 0, hi = 0;
    std::vector<double> d;
    for (const core::InstantTaxonomy& x : r.taxonomy) {
        d.push_back(x.delta);
        lo = std::min(lo, x.delta);
        hi = std::max(hi, x.delta);
    }
    const double span = std::max(hi - lo, 1e-3);
    shade_deployments(ax, row, lo - 0.35 * span, hi + 0.35 * span, style);
    auto& sep = ax.hline(0);
    sep.dash = plot::dash::dashed();
    auto& l = ax.line(r.t, d);
    l.color = style.cycle[0];
    l.role = "delta";
    auto& up = ax.text(0.02, 0.97, "<i>δ</i> &gt; 0: " + side_text(r, false), plot::Coords::axes);
    up.valign = plot::VAlign::top;
    auto& down = ax.text(0.02, 0.03, "<i>δ</i> &lt; 0: " + side_text(r, true), plot::Coords::axes);
    down.valign = plot::VAlign::bottom;
    label_separatrix(ax, r, style);
    ax.legend.show = false;
    ax.y.label = "<i>δ</i> = 2<i>E I</i>" + plot::sub("mid", style.font.label) + "/<i>L</i>² − 1";
}

// The spacing of successive flips, at the midpoint of each pair.
void draw_flip_spacing(plot::Axes& ax, const ModulationRowResult& r, const plot::Style& style) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i + 1 < r.flips.size(); ++i) {
        x.push_back((r.flips[i] + r.flips[i + 1]) / 2);
        y.push_back(r.flips[i + 1] - r.flips[i]);
    }
    auto& m = ax.markers(x, y, "spacing of successive flips");
    m.color = style.cycle[3 % style.cycle.size()];
    m.size = 0.8 * style.lines.marker_size;
    m.role = "flip spacing";
}

// The note of one segment: RK4's interval against T/2, or why there is none.
std::string segment_note(const ModulationSegment& g, double level, const plot::Style& style) {
    const std::string Lmid = "|<i>L</i>" + plot::sub("mid", style.font.annotation) + "|/|<i>L</i>|";
    if (!std::isfinite(g.flip_interval_exact))
        return fmt::format("after t = {:g}: no flips, max {} = {:.2f} &lt; {:.2f}", g.deployment.t1,
                           Lmid, g.flip_amplitude, level);
    const std::string rk4 = std::isfinite(g.flip_interval_rk4)
                                ? fmt::format("{:.6g}", g.flip_interval_rk4)
                                : std::string("too few flips");
    return fmt::format("after t = {:g}: RK4 {}, <i>T</i>/2 = {:.6g}", g.deployment.t1, rk4,
                       g.flip_interval_exact);
}

// After each segment: T/2 of the shape there, dashed to the next segment, and RK4's
// measured interval against it, written in the lower right corner.
void draw_segment_intervals(plot::Axes& ax, const InertiaModulationSpec& spec,
                            const ModulationRow& row, const ModulationRowResult& r,
                            const plot::Style& style) {
    std::string notes;
    bool first = true;
    for (std::size_t s = 0; s < r.segments.size(); ++s) {
        const ModulationSegment& g = r.segments[s];
        notes += (notes.empty() ? "" : "\n") + segment_note(g, spec.flip_level, style);
        if (!std::isfinite(g.flip_interval_exact)) continue;
        const double until = s + 1 < row.schedule.size() ? row.schedule[s + 1].t0 : row.t_end;
        auto& l = ax.line({g.deployment.t1, until}, {g.flip_interval_exact, g.flip_interval_exact},
                          first ? "<i>T</i>/2 after a segment" : "");
        first = false;
        l.color = style.text;
        l.dash = plot::dash::dashed();
        l.role = "half period after";
    }
    auto& t = ax.text(0.98, 0.04, notes, plot::Coords::axes);
    t.halign = plot::HAlign::right;
    t.valign = plot::VAlign::bottom;
    t.size = 0.85 * style.font.annotation;
}

// T and T/2 at every sample (NaN at the separatrix), and the range they and the flip
// spacing take, a spike at a crossing of the separatrix cut at three times the ends' T.
struct Periods {
    std::vector<double> T, half;
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
};
Periods periods_of(const ModulationRowResult& r) {
    Periods p;
    const double cap = 3 * std::max(r.taxonomy.front().T, r.taxonomy.back().T);
    for (const core::InstantTaxonomy& x : r.taxonomy) {
        const bool finite = std::isfinite(x.T);
        p.T.push_back(finite ? x.T : nan);
        p.half.push_back(finite ? x.T / 2 : nan);
        if (finite) {
            p.lo = std::min(p.lo, x.T / 2);
            p.hi = std::max(p.hi, std::isfinite(cap) ? std::min(x.T, cap) : x.T);
        }
    }
    for (std::size_t i = 0; i + 1 < r.flips.size(); ++i) {
        p.lo = std::min(p.lo, r.flips[i + 1] - r.flips[i]);
        p.hi = std::max(p.hi, r.flips[i + 1] - r.flips[i]);
    }
    if (!(p.hi > 0)) p.lo = p.hi = 1;
    return p;
}

void draw_period(plot::Axes& ax, const InertiaModulationSpec& spec, const ModulationRow& row,
                 const ModulationRowResult& r, const plot::Style& style) {
    const Periods p = periods_of(r);
    ax.y.scale = plot::Scale::log;
    shade_deployments(ax, row, p.lo / 4, p.hi * 8, style);
    auto& l = ax.line(r.t, p.T, "<i>T</i>(<i>t</i>)");
    l.color = style.cycle[0];
    l.role = "period";
    auto& h = ax.line(r.t, p.half, "<i>T</i>(<i>t</i>)/2");
    h.color = style.cycle[0];
    h.alpha = 0.5;
    h.role = "half period";
    draw_flip_spacing(ax, r, style);
    draw_segment_intervals(ax, spec, row, r, style);
    ax.legend.position = plot::LegendPos::upper_right;
    ax.legend.columns = 2;
    ax.y.label = "<i>T</i>, flip interval";
}

// "DC on axis 1 → axis 3" from before the first segment to after the last.
std::string handover_title(const ModulationRowResult& r) {
    auto branch = [](const core::InstantTaxonomy& x) {
        return x.dc_axis == 0 ? std::string("the separatrix") : fmt::format("axis {}", x.dc_axis);
    };
    const std::string a = branch(r.segments.front().before), b = branch(r.segments.back().after);
    return a == b ? fmt::format("<i>δ</i>(<i>t</i>): DC on {} throughout", a)
                  : fmt::format("<i>δ</i>(<i>t</i>): DC on {} → {}", a, b);
}

// The row's filmstrip: a view at each of its instants, the time under it.
void draw_filmstrip(plot::Figure& fig, int grid_row, const ModulationRow& row,
                    const ModulationRowResult& r, const plot::Style& style) {
    for (int c = 0; c < views_per_row; ++c) {
        const std::size_t i = r.view_samples[std::size_t(c)];
        plot::Axes& ax = fig.panel(grid_row, c);
        detail::draw_modulation_view(ax, row, r, i, style, detail::still_samples);
        const double p = row.shape().parameter(r.t[i]);
        ax.x.label = fmt::format("<i>t</i> = {:.4g}, <i>p</i> = {:.3g}", r.t[i], p);
        if (c == 0) ax.y.label = "body, <b><i>L</i></b> up";
    }
}

}  // namespace

plot::Figure draw(const Experiment& e, const InertiaModulationSpec& spec,
                  const InertiaModulationResult& r, const plot::Style& style) {
    const int rows = int(spec.rows.size()), per = spec.filmstrip ? 2 : 1;
    plot::Figure fig = detail::make_figure(e, style, rows * per, 3, rows * per * 3);
    for (int i = 0; i < rows; ++i) {
        const ModulationRow& row = spec.rows[std::size_t(i)];
        const ModulationRowResult& x = r.rows[std::size_t(i)];
        plot::Axes& w = fig.panel(i * per, 0);
        w.title = row.label.empty() ? fmt::format("Row {}", i + 1) : row.label;
        draw_rates(w, row, x, style);
        plot::Axes& d = fig.panel(i * per, 1);
        d.title = handover_title(x);
        draw_delta(d, row, x, style);
        plot::Axes& p = fig.panel(i * per, 2);
        p.title = "clock <i>T</i>(<i>t</i>) and flip interval";
        draw_period(p, spec, row, x, style);
        p.legend.show = i == 0;  // the same entries in every row
        w.legend.show = i == 0;
        for (plot::Axes* a : {&w, &d, &p}) {
            a->x.min = 0;
            a->x.max = row.t_end;
            a->x.margin = 0;
            if (i + 1 == rows || spec.filmstrip) a->x.label = "<i>t</i>";
        }
        if (spec.filmstrip) draw_filmstrip(fig, i * per + 1, row, x, style);
    }
    return fig;
}

}  // namespace quartic::report
