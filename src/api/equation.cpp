// SPDX-License-Identifier: BSD-3-Clause
#include "api/equation.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/arguments.hpp"
#include "core/error.hpp"

namespace quartic::api {

namespace {

// The name of an argument, and whether it is given: the rules below look at no value.
struct Named {
    template <class T>
    Named(const Param<T>& p) : name(p.name), given(p.given()) {}  // NOLINT: implicit
    std::string_view name;
    bool given;
};

// The first given argument of a list, or nullopt.
std::optional<Named> first_given(std::initializer_list<Named> args) {
    for (const Named& a : args)
        if (a.given) return a;
    return std::nullopt;
}

void require(Named needed, Named because) {
    if (!needed.given)
        throw UsageError(fmt::format("{}: required with {}", needed.name, because.name));
}

void refuse_together(Named a, Named b, std::string_view why) {
    if (a.given && b.given)
        throw UsageError(fmt::format("{}: cannot be combined with {} ({})", a.name, b.name, why));
}

// The state (x0, v0) of an equation whose coefficients are read.
std::array<double, 2> read_state(const EquationArgs& f, const core::Quartic& u) {
    require(f.x0, f.v0);
    require(f.v0, f.x0);
    const double x0 = finite(f.x0);
    const double v0 = finite(f.v0);
    try {
        (void)core::energy(u, x0, v0);  // refuses an energy beyond the doubles
    } catch (const core::DomainError&) {
        throw UsageError(fmt::format("{}: the energy of (x0, v0) = ({}, {}) overflows a double",
                                     f.x0.name, x0, v0));
    }
    return {x0, v0};
}

// The energy or the state of an equation whose coefficients are read.
void read_energy_or_state(const EquationArgs& f, const Param<double>& energy, Equation& eq) {
    eq.energy_name = energy.name;
    eq.state_name = f.x0.name;
    eq.state_names = fmt::format("{}, {}", f.x0.name, f.v0.name);
    if (f.with_state) {
        refuse_together(f.x0, energy, "give the energy or the initial state");
        refuse_together(f.v0, energy, "give the energy or the initial state");
        if (f.x0.given() || f.v0.given()) {
            eq.state = read_state(f, eq.u);
            return;
        }
    }
    if (!energy.given())
        throw UsageError(
            fmt::format("{}: required{} to give the energy", energy.name,
                        f.with_state ? fmt::format(" (or {} and {})", f.x0.name, f.v0.name) : ""));
    const double E = finite(energy);
    const double minimum = core::potential_minimum(eq.u);
    if (E < minimum)
        throw UsageError(
            fmt::format("{}: {} is below the potential minimum {}, where no motion "
                        "exists",
                        energy.name, E, minimum));
    eq.energy = E;
}

// "give --sigma S --gamma G --epsilon E or --c4 A --c2 B --energy E", in the caller's names.
std::string missing_equation(const EquationArgs& f) {
    const auto given = [](std::initializer_list<std::pair<std::string_view, const char*>> args) {
        std::string out;
        for (const auto& [name, placeholder] : args) {
            if (!out.empty()) out += ' ';
            out += with_value(name, placeholder);
        }
        return out;
    };
    return fmt::format("missing the equation: give {} or {}{}",
                       given({{f.sigma.name, "S"}, {f.gamma.name, "G"}, {f.epsilon.name, "E"}}),
                       given({{f.c4.name, "A"}, {f.c2.name, "B"}, {f.energy.name, "E"}}),
                       f.with_state ? fmt::format(" (or {} instead of the energy)",
                                                  given({{f.x0.name, "X"}, {f.v0.name, "V"}}))
                                    : "");
}

}  // namespace

Equation read_equation(const EquationArgs& f) {
    const auto backbone = first_given({f.sigma, f.gamma, f.epsilon});
    const auto physical = first_given({f.c4, f.c2, f.energy});
    if (backbone && physical)
        throw UsageError(
            fmt::format("{}: the physical form ({}, {}, {}) cannot be combined with the backbone "
                        "form ({}, {}, {})",
                        physical->name, f.c4.name, f.c2.name, f.energy.name, f.sigma.name,
                        f.gamma.name, f.epsilon.name));
    if (!backbone && !physical) throw UsageError(missing_equation(f));
    Equation eq;
    if (backbone) {
        require(f.sigma, *backbone);
        require(f.gamma, *backbone);
        eq.backbone = true;
        eq.coefficient_names = fmt::format("{}, {}", f.sigma.name, f.gamma.name);
        // c4 = σ/2, c2 = γ: the scalings of eq:nontrivial_scaling are all 1, so E = ε.
        eq.u = core::backbone_quartic({sign(f.sigma), sign(f.gamma)});
        read_energy_or_state(f, f.epsilon, eq);
    } else {
        require(f.c4, *physical);
        require(f.c2, *physical);
        eq.coefficient_names = fmt::format("{}, {}", f.c4.name, f.c2.name);
        eq.u = {finite(f.c4), finite(f.c2)};
        read_energy_or_state(f, f.energy, eq);
    }
    return eq;
}

void refuse_overflow(const Equation& eq, const core::SpectralParams& p,
                     std::vector<std::string_view> more) {
    std::vector<std::string_view> fields = core::overflowing_fields(p);
    fields.insert(fields.end(), more.begin(), more.end());
    if (fields.empty()) return;
    throw UsageError(fmt::format(
        "{}, {}: the parameters of this bound motion overflow a double ({} not finite, with "
        "c4 = {}, c2 = {}, E = {}); give an equation whose parameters fit",
        eq.coefficient_names, eq.state ? eq.state_names : eq.energy_name, fmt::join(fields, ", "),
        p.quartic.c4, p.quartic.c2, p.energy));
}

namespace {

long long read_samples(const Param<long long>& samples) {
    if (*samples < 2 || *samples > max_samples)
        throw UsageError(fmt::format("{}: expected an integer from 2 to {}, got {}", samples.name,
                                     max_samples, shown(samples)));
    return *samples;
}

std::vector<double> evenly_spaced(double t_end, long long n) {
    std::vector<double> times(static_cast<std::size_t>(n));
    for (long long i = 0; i < n; ++i)
        times[static_cast<std::size_t>(i)] =
            t_end * static_cast<double>(i) / static_cast<double>(n - 1);
    times.back() = t_end;  // inclusive, exactly
    return times;
}

}  // namespace

std::optional<std::vector<double>> read_times(const TimeArgs& f) {
    constexpr std::string_view why = "give a list of times or an end time and a sample count";
    refuse_together(f.t, f.t_end, why);
    refuse_together(f.t, f.samples, why);
    if (f.t.given()) return finite_list(f.t);
    if (!f.t_end.given() && !f.samples.given()) return std::nullopt;
    require(f.t_end, f.samples);
    require(f.samples, f.t_end);
    const double t_end = finite(f.t_end);
    if (t_end == 0)
        throw UsageError(fmt::format("{}: expected a nonzero finite time, got {}", f.t_end.name,
                                     shown(f.t_end)));
    return evenly_spaced(t_end, read_samples(f.samples));
}

std::optional<std::vector<double>> read_times(TimeArgs&& f) {
    if (!f.t.given() || f.t_end.given() || f.samples.given()) return read_times(std::as_const(f));
    finite_list(f.t);  // the checks of the list, as above
    return std::move(f.t.value);
}

std::optional<double> read_dt(const TimeArgs& f) {
    if (!f.dt.given()) return std::nullopt;
    const double dt = finite(f.dt);
    if (!(dt > 0))
        throw UsageError(
            fmt::format("{}: expected a positive finite step, got {}", f.dt.name, shown(f.dt)));
    if (dt > max_dt)
        throw UsageError(fmt::format(
            "{}: expected a step of at most {} (the cap of dt in experiment files: a longer "
            "RK4 step does not follow the motion), got {}",
            f.dt.name, max_dt, shown(f.dt)));
    return dt;
}

void refuse_unused_step(const TimeArgs& f, bool rk4) {
    if (f.dt.given() && !rk4)
        throw UsageError(
            fmt::format("{}: the RK4 step has no use without the reference", f.dt.name));
}

void check_step_count(const TimeArgs& f, const std::vector<double>& times, double dt) {
    double reach = 0;
    for (const double t : times) reach = std::max(reach, std::abs(t));
    const double steps = reach / dt;
    if (steps <= max_rk4_steps) return;
    const std::string& blame = f.dt.given() ? f.dt.name : (f.t.given() ? f.t.name : f.t_end.name);
    throw UsageError(
        fmt::format("{}: reaching |t| = {} with the RK4 step {} takes {:.3g} steps, "
                    "more than {:.0e}",
                    blame, reach, dt, steps, max_rk4_steps));
}

}  // namespace quartic::api
