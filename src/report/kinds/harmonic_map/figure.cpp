// SPDX-License-Identifier: BSD-3-Clause
// The harmonic map (Campbell diagram) of sec:spacecraft, "Parity selection gives
// engineering leverage": over a family of bodies, the lines nΩ0 each body axis may carry
// in its parity channel (eq:proof_space_class: odd sine on the intermediate axis, odd
// cosine on a stable axis with k < 1, even cosine + DC with k > 1), shaded by their
// spectral weight and hidden below the threshold; the structural modes; the crossings
// core::harmonic_map finds; and the separatrix, where every line falls to zero frequency
// and the DC branch moves from one stable axis to the other. One panel per body axis:
// the odd lines of the intermediate axis and of the odd stable axis lie on the same
// curves nΩ0 and would hide each other in one panel.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "core/harmonic_map.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/harmonic_map/spec.hpp"

namespace quartic::report {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const std::string Omega0 = plot::italic("Ω") + "₀";

struct ChannelLook {
    plot::Color color;
    std::vector<double> dash;
};

ChannelLook look_of(core::Channel c, const plot::Style& style) {
    switch (c) {
    case core::Channel::odd_sine: return {style.cycle[2], plot::dash::dashed()};
    case core::Channel::odd_cosine: return {style.cycle[0], plot::dash::solid()};
    case core::Channel::even_cosine: break;
    }
    return {style.cycle[3], plot::dash::solid()};
}

constexpr core::Channel all_channels[] = {core::Channel::odd_sine, core::Channel::odd_cosine,
                                          core::Channel::even_cosine};

// Three shades of weight relative to the body's largest coefficient: at least 0.1, at
// least 0.01, and down to the threshold.
int weight_level(double relative) { return relative >= 0.1 ? 0 : relative >= 0.01 ? 1 : 2; }
constexpr double level_alpha[] = {1.0, 0.6, 0.3};
constexpr double level_width[] = {1.6, 1.1, 0.8};

using LinePoint = HarmonicLinePoint;

// The members drawn: the grid's, the crossings', and a geometric refinement towards each
// separatrix, where Ω0 falls to zero like 1/ln|p - p_s| (eq:Dzhanibekov_period).
std::vector<double> drawing_grid(const std::vector<double>& grid, const core::HarmonicMap& map) {
    std::vector<double> extra;
    const double lo = grid.front(), hi = grid.back(), span = hi - lo;
    for (double s : map.separatrix)
        for (int j = 2; j <= 14; ++j)
            for (double side : {-1.0, 1.0}) {
                const double p = s + side * span * std::pow(10.0, -j);
                if (p > lo && p < hi) extra.push_back(p);
            }
    for (const core::Crossing& c : map.crossings) extra.push_back(c.parameter);
    return detail::merged(grid, extra);
}

struct Sample {
    double p = 0;
    bool separatrix = false;
    core::MapMember member;
};

std::vector<Sample> samples_of(const core::BodyFamily& f, const std::vector<double>& grid,
                               const core::HarmonicMap& map, int max_harmonic) {
    std::vector<Sample> out;
    for (double p : drawing_grid(grid, map))
        out.push_back({p, false, core::map_member(f, p, max_harmonic)});
    for (double s : map.separatrix) out.push_back({s, true, {}});
    std::sort(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.p < b.p; });
    return out;
}

std::vector<LinePoint> line_points(const std::vector<Sample>& samples, int axis, int n,
                                   double threshold) {
    std::vector<LinePoint> pts;
    for (const Sample& s : samples) {
        LinePoint q{s.p};
        if (s.separatrix) q.f = 0;
        for (const core::MapLine& l : s.member.lines)
            if (l.axis == axis && l.n == n && l.weight >= threshold * s.member.largest_weight) {
                q.f = l.frequency;
                q.level = weight_level(l.weight / s.member.largest_weight);
                q.channel = l.channel;
            }
        pts.push_back(q);
    }
    return pts;
}

// Runs of one channel and one shade; a run shares its end points with its neighbours so
// that the line has no gaps, and a separatrix point (no weight of its own) ends the run
// that reaches it and starts the next.
void draw_line(plot::Axes& ax, const std::vector<LinePoint>& pts, const plot::Style& style) {
    std::size_t i = 0;
    while (i < pts.size()) {
        if (pts[i].level < 0) {
            ++i;
            continue;
        }
        const LinePoint& head = pts[i];
        std::vector<double> x, y;
        if (i > 0 && pts[i - 1].level < 0 && std::isfinite(pts[i - 1].f)) {
            x.push_back(pts[i - 1].p);
            y.push_back(pts[i - 1].f);
        }
        std::size_t j = i;
        for (; j < pts.size() && pts[j].level == head.level && pts[j].channel == head.channel;
             ++j) {
            x.push_back(pts[j].p);
            y.push_back(pts[j].f);
        }
        if (j < pts.size() && std::isfinite(pts[j].f)) {  // joins the next run or the separatrix
            x.push_back(pts[j].p);
            y.push_back(pts[j].f);
        }
        const ChannelLook look = look_of(head.channel, style);
        auto& l = ax.line(x, y);
        l.role = "harmonic line";
        l.color = look.color;
        l.dash = look.dash;
        l.alpha = level_alpha[head.level];
        l.width = level_width[head.level];
        i = j;
    }
}

// A legend entry only: a line with no points.
plot::Line& legend_sample(plot::Axes& ax, const std::string& label, plot::Color c,
                          std::vector<double> dash, double width) {
    auto& l = ax.line({nan}, {nan}, label);
    l.role = "legend sample";
    l.color = c;
    l.dash = std::move(dash);
    l.width = width;
    return l;
}

// The legend: one full-strength sample per channel and a grey one per shade of weight
// (the drawn lines carry no label).
void channel_legend(plot::Axes& ax, double threshold, const plot::Style& style) {
    for (core::Channel c : all_channels) {
        const ChannelLook look = look_of(c, style);
        legend_sample(ax, std::string(core::to_string(c)), look.color, look.dash, level_width[0]);
    }
    const double floor[] = {0.1, 0.01, threshold};
    for (int level = 0; level < 3; ++level)
        legend_sample(ax, "weight ≥ " + detail::number_text(floor[level]) + " of the largest",
                      style.text, {}, level_width[level])
            .alpha = level_alpha[level];
}

bool couples(const core::StructuralMode& m, int axis) {
    return m.axes.empty() || std::find(m.axes.begin(), m.axes.end(), axis) != m.axes.end();
}

plot::Color mode_colour(std::size_t i, const plot::Style& style) {
    static constexpr std::size_t pick[] = {4, 6, 7, 5};
    return style.cycle[pick[i % 4] % style.cycle.size()];
}

constexpr double mode_width = 1.3;

// "panel bending, ω = 0.5" (and the axes it couples to, when not all three).
std::string mode_text(const core::StructuralMode& m) {
    std::string s = plot::escape_markup(m.name) + ", " + plot::italic("ω") + " = " +
                    detail::number_text(m.frequency);
    if (m.axes.empty() || m.axes.size() == 3) return s;
    s += m.axes.size() == 1 ? "; axis " : "; axes ";
    for (std::size_t i = 0; i < m.axes.size(); ++i)
        s += (i ? ", " : "") + std::to_string(m.axes[i]);
    return s;
}

// Each mode a dotted line across the panels of the axes it couples to.
void draw_modes(plot::Axes& ax, const HarmonicMapSpec& spec, int axis, const plot::Style& style) {
    const Interval r = spec.family.range;
    for (std::size_t i = 0; i < spec.modes.size(); ++i) {
        const core::StructuralMode& m = spec.modes[i];
        if (!couples(m, axis)) continue;
        auto& line = ax.line({r.lo, r.hi}, {m.frequency, m.frequency});
        line.dash = plot::dash::dotted();
        line.role = "mode";
        line.width = mode_width;
        line.color = mode_colour(i, style);
    }
}

void modes_legend(plot::Axes& ax, const HarmonicMapSpec& spec, const plot::Style& style) {
    for (std::size_t i = 0; i < spec.modes.size(); ++i)
        legend_sample(ax, mode_text(spec.modes[i]), mode_colour(i, style), plot::dash::dotted(),
                      mode_width);
}

// "separatrix (DC: axis 1 → 3)": the axis carrying the DC term on each side of it.
std::string separatrix_text(const core::HarmonicMap& map) {
    std::vector<int> dc;
    for (const core::MapMember& m : map.members)
        if (m.dc_axis != 0 && (dc.empty() || dc.back() != m.dc_axis)) dc.push_back(m.dc_axis);
    if (dc.size() < 2) return "separatrix";
    std::string s = "separatrix (DC: axis " + std::to_string(dc[0]);
    for (std::size_t i = 1; i < dc.size(); ++i) s += " → " + std::to_string(dc[i]);
    return s + ")";
}

void draw_separatrix(plot::Axes& ax, const core::HarmonicMap& map) {
    for (double s : map.separatrix) ax.vline(s).dash = plot::dash::dashed();
}

void draw_crossings(plot::Axes& ax, const core::HarmonicMap& map, int axis, bool labelled,
                    const plot::Style& style) {
    std::vector<double> x, y;
    for (const core::Crossing& c : map.crossings)
        if (c.axis == axis) {
            x.push_back(c.parameter);
            y.push_back(c.frequency);
        }
    auto& m = ax.markers(x, y, labelled ? "crossing" : "");
    m.shape = plot::MarkerShape::ring;
    m.size = 1.4 * style.lines.marker_size;
    m.color = style.text;
}

// "Axis 1 (major)" when the axis keeps its principal role over the family.
std::string axis_title(const core::HarmonicMap& map, int axis) {
    static const char* role[] = {"major", "intermediate", "minor"};
    int principal = 0;
    for (const core::MapMember& m : map.members) {
        const core::TorqueFreeBody b(m.body.inertia, m.body.omega0, 1.0);
        const int p = b.axes()[std::size_t(axis - 1)].principal;
        if (principal != 0 && p != principal) return fmt::format("Axis {}", axis);
        principal = p;
    }
    return fmt::format("Axis {} ({})", axis, role[principal - 1]);
}

// The swept parameter, for the x axis: "distance d of the mass (0.2) along axis 3".
std::string parameter_text(const FamilySpec& f) {
    const std::string mass = detail::number_text(f.mass);
    switch (f.sweep) {
    case core::Sweep::moving_mass:
        return fmt::format("mass distance {} along axis {}", plot::italic("d"), f.axis);
    case core::Sweep::rod_pair:
        return fmt::format("length {} of the rod pair ({} each) along axis {}", plot::italic("L"),
                           mass, f.axis);
    case core::Sweep::tip_mass_pair:
        return fmt::format("arm length {} of the tip masses ({} each) along axis {}",
                           plot::italic("L"), mass, f.axis);
    case core::Sweep::energy_ratio: break;
    }
    return "energy ratio 2" + plot::italic("E") + plot::italic("I") + "₂/" + plot::italic("L") +
           "²";
}

double crossing_residual(const core::BodyFamily& f, const core::Crossing& c) {
    const core::FamilyMember m = f.at(c.parameter);
    const core::TorqueFreeBody b(m.inertia, m.omega0, 1.0);
    return std::abs(c.n * b.Omega0() - c.frequency) / c.frequency;
}

Json channels_json(const core::MapMember& m) {
    Json a = Json::array();
    for (core::Channel c : m.channels) a.push_back(core::to_string(c));
    return a;
}

Json weights_json(const core::MapMember& m, int max_harmonic) {
    Json axes = Json::array();
    for (int axis = 1; axis <= 3; ++axis) {
        std::vector<double> w(std::size_t(max_harmonic), 0.0);
        for (const core::MapLine& l : m.lines)
            if (l.axis == axis) w[std::size_t(l.n - 1)] = l.weight;
        Json row = Json::array();
        for (double v : w) row.push_back(v);
        axes.push_back(std::move(row));
    }
    return axes;
}

Json members_json(const core::HarmonicMap& map, int max_harmonic) {
    Json out = Json::array();
    for (const core::MapMember& m : map.members)
        out.push_back(Json::object({{"parameter", m.body.parameter},
                                    {"T", m.T},
                                    {"Omega0", m.Omega0},
                                    {"branch", core::to_string(m.branch)},
                                    {"dc_axis", m.dc_axis},
                                    {"channels", channels_json(m)},
                                    {"largest_weight", m.largest_weight},
                                    {"weights", weights_json(m, max_harmonic)}}));
    return out;
}

Json modes_json(const std::vector<core::StructuralMode>& modes) {
    Json out = Json::array();
    for (const core::StructuralMode& m : modes) {
        Json axes = Json::array();
        for (int a : m.axes) axes.push_back(a);
        out.push_back(Json::object(
            {{"name", m.name}, {"frequency", m.frequency}, {"axes", std::move(axes)}}));
    }
    return out;
}

Json crossings_json(const HarmonicMapResult& r, const std::vector<core::StructuralMode>& modes) {
    Json out = Json::array();
    for (std::size_t i = 0; i < r.map.crossings.size(); ++i) {
        const core::Crossing& c = r.map.crossings[i];
        out.push_back(Json::object({{"parameter", c.parameter},
                                    {"axis", c.axis},
                                    {"n", c.n},
                                    {"channel", core::to_string(c.channel)},
                                    {"frequency", c.frequency},
                                    {"weight", c.weight},
                                    {"mode", modes[std::size_t(c.mode)].name},
                                    {"residual", r.residuals[i]}}));
    }
    return out;
}

}  // namespace

HarmonicMapResult compute(const Experiment&, const HarmonicMapSpec& spec) {
    const core::BodyFamily family = spec.family.family();
    const std::vector<double> grid =
        core::linear_grid(spec.family.range.lo, spec.family.range.hi, spec.samples);
    HarmonicMapResult r;
    r.map = core::harmonic_map(family, grid, spec.modes, {spec.max_harmonic, spec.threshold});
    const std::vector<Sample> samples = samples_of(family, grid, r.map, spec.max_harmonic);
    double top = 0;
    for (int axis = 1; axis <= 3; ++axis)
        for (int n = 1; n <= spec.max_harmonic; ++n) {
            r.lines.push_back(line_points(samples, axis, n, spec.threshold));
            for (const LinePoint& q : r.lines.back())
                if (std::isfinite(q.f)) top = std::max(top, q.f);
        }
    r.frequency = spec.frequency_range.value_or(Interval{0, 1.05 * top});
    for (const core::Crossing& c : r.map.crossings) {
        r.residuals.push_back(crossing_residual(family, c));
        r.worst_residual = std::max(r.worst_residual, r.residuals.back());
    }
    return r;
}

Json figure_data(const Experiment&, const HarmonicMapSpec& spec, const HarmonicMapResult& r) {
    const core::BodyFamily family = spec.family.family();
    Json separatrix = Json::array();
    for (double s : r.map.separatrix) separatrix.push_back(s);
    return Json::object({{"sweep", core::to_string(family.sweep())},
                         {"parameter", family.parameter_name()},
                         {"range", Json::array({spec.family.range.lo, spec.family.range.hi})},
                         {"samples", spec.samples},
                         {"max_harmonic", spec.max_harmonic},
                         {"threshold", spec.threshold},
                         {"modes", modes_json(spec.modes)},
                         {"separatrix", std::move(separatrix)},
                         {"crossings", crossings_json(r, spec.modes)},
                         {"members", members_json(r.map, spec.max_harmonic)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const HarmonicMapSpec&,
                                   const HarmonicMapResult& r) {
    return {{"harmonic map: |nΩ0 − mode| / mode at the crossings", r.worst_residual,
             e.figure.tolerance, 0}};
}

namespace {

void draw_axis(plot::Axes& ax, int axis, const HarmonicMapSpec& spec, const HarmonicMapResult& r,
               const plot::Style& style) {
    ax.title = axis_title(r.map, axis);
    if (axis == 3) channel_legend(ax, spec.threshold, style);  // first in the legend
    draw_separatrix(ax, r.map);
    draw_modes(ax, spec, axis, style);
    for (int n = 1; n <= spec.max_harmonic; ++n)
        draw_line(ax, r.lines[std::size_t((axis - 1) * spec.max_harmonic + n - 1)], style);
    draw_crossings(ax, r.map, axis, axis == 3, style);
    ax.x.min = spec.family.range.lo;
    ax.x.max = spec.family.range.hi;
    ax.x.margin = 0;
    if (axis == 2) ax.x.label = parameter_text(spec.family);
    ax.y.min = r.frequency.lo;
    ax.y.max = r.frequency.hi;
    ax.legend.show = axis == 3;
}

}  // namespace

plot::Figure draw(const Experiment& e, const HarmonicMapSpec& spec, const HarmonicMapResult& r,
                  const plot::Style& style) {
    plot::Figure fig = detail::make_figure(e, style, 1, 3, 3);
    fig.share_y = true;
    for (int axis = 1; axis <= 3; ++axis) draw_axis(fig.panel(0, axis - 1), axis, spec, r, style);
    // One legend beside the last panel: channels, shades, crossings, the separatrix, modes.
    plot::Axes& last = fig.panel(0, 2);
    last.legend.position = plot::LegendPos::outside_right;
    if (!r.map.separatrix.empty())
        legend_sample(last, separatrix_text(r.map), style.axes.ref_color, plot::dash::dashed(),
                      style.axes.ref_width);
    modes_legend(last, spec, style);
    fig.panel(0, 0).y.label = "Frequency " + plot::italic("n") + Omega0;
    return fig;
}

}  // namespace quartic::report
