// SPDX-License-Identifier: BSD-3-Clause
// kind: validation, read and checked against the physics: every case must be a bound
// periodic motion (templates/SCHEMA.md).
#include "report/kinds/validation/spec.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "core/motion.hpp"
#include "core/rk4.hpp"
#include "core/spectral.hpp"
#include "report/kinds/quartic_case.hpp"

namespace quartic::report {
namespace {

using detail::archetype_name;
using detail::CaseQuartic;
using detail::read_quartic;

// The barrier of (-1,+1): U' = 0 at x_b² = -c2/(2 c4), U(x_b) = -c2²/(4 c4).
struct Barrier {
    double x = 0;
    double energy = 0;
};
Barrier barrier_of(const core::Quartic& u) {
    return {std::sqrt(-u.c2 / (2 * u.c4)), -u.c2 * u.c2 / (4 * u.c4)};
}

// Why an energy of the archetype gives unbound motion.
std::string unbound_reason(const core::Quartic& u, double E, const std::string& energy_name) {
    const core::Archetype a = core::archetype_of(u);
    if (a == core::Archetype{-1, 1}) {
        const Barrier b = barrier_of(u);
        if (E > b.energy)
            return fmt::format("(-1,+1) above the barrier energy {} ({} = {})", b.energy,
                               energy_name, E);
        return fmt::format("(-1,+1) at negative energy, outside the barriers ({} = {})",
                           energy_name, E);
    }
    return fmt::format("{} has no bound motion", archetype_name(a));
}

// The classification of a periodic motion, or nullopt after reporting why it is not.
std::optional<core::Classification> periodic_motion(const CaseQuartic& q, double E,
                                                    const std::optional<State>& start, Position at,
                                                    const std::string& owner, Diagnostics& diag) {
    const std::string energy_name = q.backbone ? "epsilon" : "E";
    const double minimum = core::potential_minimum(q.quartic);
    const auto refuse = [&](const std::string& expected, const std::string& got) {
        diag.error(at, fmt::format("expected {} to {}, got {}", owner, expected, got));
        return std::nullopt;
    };
    if (!std::isfinite(E))
        return refuse("have a finite energy", fmt::format("{} = {}", energy_name, E));
    if (E < minimum)
        return refuse(fmt::format("have an energy at least the minimum of U, {}", minimum),
                      fmt::format("{} = {} (below the minimum: no motion has it)", energy_name, E));
    core::Classification c;
    try {
        c = core::classify(q.quartic, E);
    } catch (const core::DomainError& e) {
        return refuse("be a motion the physics allows", e.what());
    }
    const core::Archetype a = c.archetype;
    switch (c.regime) {
    case core::Regime::unbound:
        return refuse("be a bound periodic motion",
                      "unbound motion: " + unbound_reason(q.quartic, E, energy_name));
    case core::Regime::separatrix:
        return refuse("be a periodic motion",
                      fmt::format("the separatrix of {} at {} = {} (not periodic: use kind "
                                  "'separatrix')",
                                  archetype_name(a), energy_name, E));
    case core::Regime::equilibrium:
        return refuse(
            "be a periodic motion",
            fmt::format("the resting equilibrium at the minimum of U, {} = {}", energy_name, E));
    case core::Regime::odd:
    case core::Regime::even_dc:
    case core::Regime::harmonic: break;
    }
    if (start && a == core::Archetype{-1, 1}) {
        const Barrier b = barrier_of(q.quartic);
        if (std::abs(start->x0) > b.x)
            return refuse("be a bound periodic motion",
                          fmt::format("unbound motion: x0 = {} lies outside the barriers of "
                                      "(-1,+1) at ±{}",
                                      start->x0, b.x));
    }
    return c;
}

// The start of a case: an energy (canonical initial condition) or a state (x0, v0).
struct CaseStart {
    double energy = 0;
    std::optional<State> state;
    Position at;
};

std::optional<CaseStart> read_start(MapReader& r, const CaseQuartic& q, const std::string& owner) {
    const std::string key = q.backbone ? "epsilon" : "energy";
    const std::string other = q.backbone ? "energy" : "epsilon";
    const std::string pair = q.backbone ? "sigma, gamma" : "c4, c2";
    if (r.field(other)) {
        r.diagnostics().error(
            r.key_position(other),
            fmt::format("expected '{}' with {} in {}, got '{}'", key, pair, owner, other));
        return std::nullopt;
    }
    const bool state = r.has("x0") || r.has("v0");
    if (state && r.has(key)) {
        r.diagnostics().error(
            r.position(),
            fmt::format("expected either '{}' or x0, v0 in {}, got both", key, owner));
        return std::nullopt;
    }
    if (state) {
        const auto x0 = r.required_number("x0", Bounds::any());
        const auto v0 = r.required_number("v0", Bounds::any());
        if (!x0 || !v0) return std::nullopt;
        const auto f = r.field("x0");
        try {
            return CaseStart{core::energy(q.quartic, *x0, *v0), State{*x0, *v0}, f->at};
        } catch (const core::DomainError& e) {
            r.diagnostics().error(f->at, fmt::format("expected {} to have a finite energy, got "
                                                     "x0 = {}, v0 = {}: {}",
                                                     owner, *x0, *v0, e.what()));
            return std::nullopt;
        }
    }
    const auto f = r.required(key, "or x0 and v0");
    if (!f) return std::nullopt;
    const auto E = read_number(*f, Bounds::any(), r.diagnostics());
    if (!E) return std::nullopt;
    return CaseStart{*E, std::nullopt, f->at};
}

// What the builder asks of the core (the series, its period, the RK4 step), asked here so
// that `check` refuses what `run` would, at the case's position.
bool solvable(const CaseQuartic& q, const CaseStart& start, const std::string& owner,
              Diagnostics& diag, ValidationCase& c) {
    try {
        const core::Motion m =
            start.state ? core::Motion::from_state(q.quartic, start.state->x0, start.state->v0)
                        : core::Motion::canonical(q.quartic, start.energy);
        const core::SpectralParams& p = m.params();
        if (const auto over = core::overflowing_fields(p); !over.empty())
            throw core::DomainError(
                fmt::format("its parameters {} overflow a double", fmt::join(over, ", ")));
        if (!(std::isfinite(p.T) && p.T > 0))
            throw core::DomainError(fmt::format("its period is T = {}", p.T));
        State s{0, 0};
        if (start.state)
            s = *start.state;
        else if (p.kind.spectral_class == 2)
            s = {0, std::sqrt(2 * p.energy)};
        else
            s = {std::sqrt(p.A1), 0};
        const double dt = core::default_rk4_step(q.quartic, s.x0, s.v0);
        if (!(std::isfinite(dt) && dt > 0))
            throw core::DomainError(fmt::format("its RK4 step is dt = {}", dt));
        c.T = p.T;
        c.default_dt = dt;
    } catch (const core::DomainError& e) {
        diag.error(start.at, fmt::format("expected {} to be a motion the core can compute, got {}",
                                         owner, e.what()));
        return false;
    }
    return true;
}

std::optional<ValidationCase> read_validation_case(const YamlNode& item, const std::string& owner,
                                                   Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "sigma", "gamma", "epsilon", "c4", "c2", "energy", "x0", "v0"})
        r.allow(key);
    if (!r.reject_unknown("a validation case")) return std::nullopt;
    ValidationCase c;
    c.label = r.text("label", "");
    c.position = item.position;
    const auto q = read_quartic(r, owner);
    if (!q) return std::nullopt;
    const auto start = read_start(r, *q, owner);
    if (!start) return std::nullopt;
    const auto kind = periodic_motion(*q, start->energy, start->state, start->at, owner, diag);
    if (!kind) return std::nullopt;
    if (!solvable(*q, *start, owner, diag, c)) return std::nullopt;
    c.quartic = q->quartic;
    c.backbone = q->backbone;
    c.energy = start->energy;
    c.start = start->state;
    c.kind = *kind;
    return c;
}

}  // namespace

const KeyTable<ValidationSpec>& ValidationSpec::keys() {
    static const KeyTable<ValidationSpec> table{
        {"cases", {}, Bounds::any(), "1 to 48 cases, forms below", "list of cases", "(required)"},
        {"periods", &ValidationSpec::periods, Bounds::above_up_to(0, 100),
         "periods drawn per panel"},
        {"samples", &ValidationSpec::samples, detail::samples_bounds, "line points per panel"},
        {"markers", &ValidationSpec::markers, detail::markers_bounds, "RK4 dots per panel"},
        {"dt", &ValidationSpec::dt, detail::dt_bounds, "the RK4 step", {}, "the core's choice"},
        {"columns", &ValidationSpec::columns, Bounds::closed(1, 8), "panels per row"},
    };
    return table;
}

void read_spec(MapReader& top, ValidationSpec& spec) {
    spec.cases = detail::read_items<ValidationCase>(top, "cases", "case", 1, 48,
                                                    "{sigma: 1, gamma: -1, epsilon: -0.25}", true,
                                                    read_validation_case);
    read_keys(top, ValidationSpec::keys(), spec);
}

// Each case is integrated over `periods` periods at `dt` (or its default step).
Work work(const ValidationSpec& spec, const FigureSettings&) {
    Work w;
    for (const ValidationCase& c : spec.cases)
        w.rk4_steps.value += spec.periods * c.T / spec.dt.value_or(c.default_dt);
    w.rk4_steps.keys = {"periods", "dt", "cases"};
    for (const ValidationCase& c : spec.cases) w.text_code_points.value += code_points(c.label);
    w.text_code_points.keys = {"cases"};
    return w;
}

}  // namespace quartic::report
