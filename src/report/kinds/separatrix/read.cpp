// SPDX-License-Identifier: BSD-3-Clause
// kind: separatrix, read and checked: only (+1,-1) and (-1,+1) have one
// (templates/SCHEMA.md).
#include "report/kinds/separatrix/spec.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/rk4.hpp"
#include "core/separatrix.hpp"
#include "core/spectral.hpp"
#include "report/kinds/quartic_case.hpp"

namespace quartic::report {
namespace {

using detail::archetype_name;
using detail::read_quartic;

std::optional<SeparatrixCase> read_separatrix_case(const YamlNode& item, const std::string& owner,
                                                   Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "sigma", "gamma", "c4", "c2"}) r.allow(key);
    if (!r.reject_unknown("a separatrix case")) return std::nullopt;
    SeparatrixCase c;
    c.label = r.text("label", "");
    c.position = item.position;
    const auto q = read_quartic(r, owner);
    if (!q) return std::nullopt;
    const core::Archetype a = core::archetype_of(q->quartic);
    if (a != core::Archetype{1, -1} && a != core::Archetype{-1, 1}) {
        diag.error(item.position,
                   fmt::format("expected an archetype with a separatrix, (+1,-1) or (-1,+1), in "
                               "{}, got {}",
                               owner, archetype_name(a)));
        return std::nullopt;
    }
    c.quartic = q->quartic;
    c.backbone = q->backbone;
    c.archetype = a;
    // The closed form's state at t = 0: (sqrt A1, 0) for sech, (0, sqrt(A1) Ω_L) for tanh.
    try {
        const core::SpectralParams p =
            core::spectral_params(c.quartic, core::separatrix_energy(c.quartic));
        c.default_dt = core::default_rk4_step(c.quartic, core::separatrix_closed_form(p, 0),
                                              core::separatrix_closed_form_derivative(p, 0));
    } catch (const core::DomainError& e) {
        diag.error(item.position, fmt::format("expected {} to be a separatrix the core can "
                                              "compute, got {}",
                                              owner, e.what()));
        return std::nullopt;
    }
    return c;
}

}  // namespace

const KeyTable<SeparatrixSpec>& SeparatrixSpec::keys() {
    static const KeyTable<SeparatrixSpec> table{
        {"cases", {}, Bounds::any(), "1 to 8 cases", "list of cases", "(required)"},
        {"t_end", &SeparatrixSpec::t_end, Bounds::above_up_to(0, 1000), "the end of the time axis"},
        {"samples", &SeparatrixSpec::samples, detail::samples_bounds, "line points per panel"},
        {"markers", &SeparatrixSpec::markers, detail::markers_bounds, "RK4 dots per panel"},
        {"dt", &SeparatrixSpec::dt, detail::dt_bounds, "the RK4 step", {}, "the core's choice"},
    };
    return table;
}

void read_spec(MapReader& top, SeparatrixSpec& spec) {
    spec.cases = detail::read_items<SeparatrixCase>(
        top, "cases", "case", 1, 8, "{sigma: 1, gamma: -1}", true, read_separatrix_case);
    read_keys(top, SeparatrixSpec::keys(), spec);
}

// Each case is integrated to `t_end` at `dt` (or its default step).
Work work(const SeparatrixSpec& spec, const FigureSettings&) {
    Work w;
    for (const SeparatrixCase& c : spec.cases)
        w.rk4_steps.value += spec.t_end / spec.dt.value_or(c.default_dt);
    w.rk4_steps.keys = {"t_end", "dt", "cases"};
    for (const SeparatrixCase& c : spec.cases) w.text_code_points.value += code_points(c.label);
    w.text_code_points.keys = {"cases"};
    return w;
}

}  // namespace quartic::report
