// SPDX-License-Identifier: BSD-3-Clause
// Fig. 1 (fig:potential): the nine archetypes V(q) = σ q⁴/2 + γ q² (eq:quartic_backbone),
// rows σ = +1, −1, 0 and columns γ = +1, −1, 0. The bound ones are shaded between V and
// the top of their oscillation energies, which a dashed segment at q = 0 spans; the
// separatrix energies (Section 2) are marked at their barrier tops.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/taxonomy.hpp"
#include "plot/markup.hpp"
#include "report/figures/frame.hpp"
#include "report/json.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/kinds/archetypes/spec.hpp"

namespace quartic::report {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int signs[3] = {+1, -1, 0};  // the row (σ) and column (γ) order of Fig. 1

ArchetypeFacts facts_of(core::Archetype a, const ArchetypesSpec& spec,
                        const std::vector<double>& q) {
    const core::Quartic u = core::backbone_quartic(a);
    ArchetypeFacts f;
    f.archetype = a;
    const double sep = core::separatrix_energy(u);
    if (std::isfinite(sep)) f.separatrix = sep;
    if (a.sigma > 0) {  // a single or double well: every energy above its floor
        f.bound = true;
        f.lowest = core::potential_minimum(u);
        f.highest = inf;
        if (f.separatrix) f.saddles_q = {0};
    } else if (a.gamma > 0) {  // (0,+1), and (-1,+1) inside its barriers
        f.bound = true;
        f.lowest = core::potential(u, 0);
        f.highest = inf;
        if (a.sigma < 0) {
            f.highest = sep;
            f.q_bound = std::sqrt(-u.c2 / (2 * u.c4));  // the barrier tops, V'(q) = 0
            f.saddles_q = {-f.q_bound, f.q_bound};
        }
    }
    f.potential = detail::sampled(q, [&](double x) { return core::potential(u, x); });
    if (f.bound) {
        f.well_top = std::min(f.highest, spec.v_range.hi);
        f.well_q = core::linear_grid(std::max(spec.q_range.lo, -f.q_bound),
                                     std::min(spec.q_range.hi, f.q_bound), spec.samples);
        f.well_v = detail::sampled(
            f.well_q, [&](double x) { return std::min(core::potential(u, x), f.well_top); });
    }
    return f;
}

std::string energy_text(double v) {
    if (std::abs(v) == 0.5) return (v < 0 ? plot::minus_sign : "") + "½";
    return detail::number_text(v);
}

// Ticks at multiples of 1/2 labelled −1, −½, 0, +½, +1, ..., when there are few of
// them; automatic ticks otherwise. `ends`: also on the ends of the range (the labels of
// neighbouring panels would touch there along a horizontal axis).
void half_ticks(plot::Axis& axis, Interval r, bool ends) {
    const double first = std::ceil(2 * r.lo), last = std::floor(2 * r.hi);
    if (last - first > 8) return;
    for (double h = first; h <= last; ++h) {
        if (!ends && (h / 2 == r.lo || h / 2 == r.hi)) continue;
        axis.ticks.push_back(h / 2);
        const std::string s =
            std::fmod(h, 2) == 0 ? detail::number_text(h / 2) : energy_text(h / 2);
        axis.tick_labels.push_back(h > 0 ? "+" + s : s);
    }
}

void shade_bound_region(plot::Axes& ax, const ArchetypeFacts& f, const plot::Style& style) {
    auto& area = ax.area(f.well_q, f.well_v);
    area.y2.assign(f.well_q.size(), f.well_top);
    area.color = style.cycle[2];
    area.label = "potential well";
}

void mark_separatrix(plot::Axes& ax, const ArchetypeFacts& f, const ArchetypesSpec& spec,
                     const plot::Style& style) {
    const std::vector<double> at(f.saddles_q.size(), *f.separatrix);
    auto& m = ax.markers(f.saddles_q, at);
    m.color = style.text;
    m.size = 0.9 * style.lines.marker_size;
    // Above the barrier top (clear of the dashed segment that ends there), or below it when
    // a line of text would not fit above.
    const double span = spec.v_range.hi - spec.v_range.lo;
    const bool above = *f.separatrix < spec.v_range.hi - 0.15 * span;
    const bool right = f.saddles_q.size() == 1;  // (+1,-1): beside the dashed segment
    auto& t = ax.text(right ? 0.03 * (spec.q_range.hi - spec.q_range.lo) : 0,
                      *f.separatrix + (above ? 0.04 : -0.04) * span,
                      "separatrix " + plot::italic("ε") + " = " + energy_text(*f.separatrix));
    t.halign = right ? plot::HAlign::left : plot::HAlign::center;
    t.valign = above ? plot::VAlign::bottom : plot::VAlign::top;
}

Json facts_json(const ArchetypeFacts& f) {
    Json range = nullptr;
    if (f.bound) range = Json::object({{"min", f.lowest}, {"max", f.highest}});  // max null: none
    Json seps = Json::array();
    if (f.separatrix) seps.push_back(*f.separatrix);
    return Json::object({{"sigma", f.archetype.sigma},
                         {"gamma", f.archetype.gamma},
                         {"bound", f.bound},
                         {"oscillation_energy", range},
                         {"separatrix_energies", seps}});
}

void draw_archetype(plot::Axes& ax, const ArchetypeFacts& f, const std::vector<double>& q,
                    const ArchetypesSpec& spec, const plot::Style& style) {
    ax.title = detail::archetype_text(f.archetype);
    if (f.bound) shade_bound_region(ax, f, style);
    // Unlabelled: the y axis names it.
    auto& V = ax.line(q, f.potential);
    V.color = style.cycle[0];
    V.role = "potential";
    if (f.bound) {
        auto& range = ax.line(
            {0, 0}, {std::max(f.lowest, spec.v_range.lo), std::min(f.highest, spec.v_range.hi)},
            "oscillation energies");
        range.color = style.cycle[1];
        range.dash = plot::dash::dashed();
        range.role = "oscillation energies";
    }
    // Text is not clipped to the box: mark only a separatrix inside it (its label sits
    // near q = 0).
    const bool inside = f.separatrix && *f.separatrix > spec.v_range.lo &&
                        *f.separatrix < spec.v_range.hi && spec.q_range.lo < 0 &&
                        spec.q_range.hi > 0;
    if (inside) mark_separatrix(ax, f, spec, style);
    ax.hline(0);
    ax.x.min = spec.q_range.lo;
    ax.x.max = spec.q_range.hi;
    ax.y.min = spec.v_range.lo;
    ax.y.max = spec.v_range.hi;
    half_ticks(ax.x, spec.q_range, false);
    half_ticks(ax.y, spec.v_range, true);
    ax.x.label = plot::italic("q");
    ax.y.label = plot::italic("V") + "(" + plot::italic("q") + ")";
    ax.legend.show = false;
}

}  // namespace

ArchetypesResult compute(const Experiment&, const ArchetypesSpec& spec) {
    ArchetypesResult r;
    r.q = core::linear_grid(spec.q_range.lo, spec.q_range.hi, spec.samples);
    for (int sigma : signs)
        for (int gamma : signs) r.archetypes.push_back(facts_of({sigma, gamma}, spec, r.q));
    return r;
}

Json figure_data(const Experiment&, const ArchetypesSpec& spec, const ArchetypesResult& r) {
    Json all = Json::array();
    for (const ArchetypeFacts& f : r.archetypes) all.push_back(facts_json(f));
    return Json::object({{"q_range", Json::array({spec.q_range.lo, spec.q_range.hi})},
                         {"v_range", Json::array({spec.v_range.lo, spec.v_range.hi})},
                         {"archetypes", std::move(all)}});
}

plot::Figure draw(const Experiment& e, const ArchetypesSpec& spec, const ArchetypesResult& r,
                  const plot::Style& style) {
    plot::Figure fig = detail::make_figure(e, style, 3, 3, 9);
    fig.share_x = true;
    fig.share_y = true;
    for (std::size_t p = 0; p < r.archetypes.size(); ++p)
        draw_archetype(fig.panel(int(p) / 3, int(p) % 3), r.archetypes[p], r.q, spec, style);
    plot::Axes& harmonic = fig.panel(2, 0);  // (0,+1): room below its well
    harmonic.legend.show = true;
    harmonic.legend.position = plot::LegendPos::lower_left;
    return fig;
}

}  // namespace quartic::report
