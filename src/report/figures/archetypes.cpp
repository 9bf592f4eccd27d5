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
#include "report/figures/builders.hpp"
#include "report/figures/common.hpp"

namespace quartic::report {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int signs[3] = {+1, -1, 0};  // the row (σ) and column (γ) order of Fig. 1

// What Section 2 says about an archetype: the energies of its oscillatory motion
// (exclusive ends, the separatrix inside excluded), the q interval of the bound region,
// and its separatrix.
struct ArchetypeFacts {
    core::Archetype archetype;
    bool bound = false;
    double lowest = 0, highest = 0;  // oscillation energies, lowest < ε < highest
    double q_bound = inf;            // bound motion needs |q| < q_bound
    std::optional<double> separatrix;
    std::vector<double> saddles_q;  // where the separatrix leaves the barrier top
};

ArchetypeFacts facts_of(core::Archetype a) {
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
        f.highest = a.sigma < 0 ? sep : inf;
        if (a.sigma < 0) {
            f.q_bound = std::sqrt(-u.c2 / (2 * u.c4));  // the barrier tops, V'(q) = 0
            f.saddles_q = {-f.q_bound, f.q_bound};
        }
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

void shade_bound_region(plot::Axes& ax, const ArchetypeFacts& f, const ArchetypesSpec& spec,
                        const core::Quartic& u, const plot::Style& style) {
    const double top = std::min(f.highest, spec.v_range.hi);
    const auto q = core::linear_grid(std::max(spec.q_range.lo, -f.q_bound),
                                     std::min(spec.q_range.hi, f.q_bound), spec.samples);
    auto& area = ax.area(
        q, detail::sampled(q, [&](double x) { return std::min(core::potential(u, x), top); }));
    area.y2.assign(q.size(), top);
    area.color = style.cycle[2];
    area.label = "potential well";
}

void mark_separatrix(plot::Axes& ax, const ArchetypeFacts& f, const ArchetypesSpec& spec,
                     const plot::Style& style) {
    const std::vector<double> at(f.saddles_q.size(), *f.separatrix);
    auto& m = ax.markers(f.saddles_q, at);
    m.color = style.text;
    m.size = 0.9 * style.lines.marker_size;
    // Above the barrier top, or below it when it is near the top of the box.
    const double span = spec.v_range.hi - spec.v_range.lo;
    const bool above = *f.separatrix < spec.v_range.hi - 0.25 * span;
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

void draw_archetype(plot::Axes& ax, const ArchetypeFacts& f, const ArchetypesSpec& spec,
                    const plot::Style& style) {
    const core::Quartic u = core::backbone_quartic(f.archetype);
    ax.title = detail::archetype_text(f.archetype);
    if (f.bound) shade_bound_region(ax, f, spec, u, style);
    const auto q = core::linear_grid(spec.q_range.lo, spec.q_range.hi, spec.samples);
    // Unlabelled: the y axis names it.
    auto& V = ax.line(q, detail::sampled(q, [&](double x) { return core::potential(u, x); }));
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

BuiltFigure build_figure(const Experiment& e, const ArchetypesSpec& spec,
                         const plot::Style& style) {
    BuiltFigure out;
    out.figure = detail::make_figure(e, style, 3, 3, 9);
    out.figure.share_x = true;
    out.figure.share_y = true;
    Json all = Json::array();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const ArchetypeFacts f = facts_of({signs[r], signs[c]});
            draw_archetype(out.figure.panel(r, c), f, spec, style);
            all.push_back(facts_json(f));
        }
    plot::Axes& harmonic = out.figure.panel(2, 0);  // (0,+1): room below its well
    harmonic.legend.show = true;
    harmonic.legend.position = plot::LegendPos::lower_left;
    out.data = Json::object({{"q_range", Json::array({spec.q_range.lo, spec.q_range.hi})},
                             {"v_range", Json::array({spec.v_range.lo, spec.v_range.hi})},
                             {"archetypes", std::move(all)}});
    return out;
}

}  // namespace quartic::report
