#include "api/equation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/arguments.hpp"
#include "core/errors.hpp"

namespace quartic::api {

namespace {

// The first given flag of a list, or nullptr.
const Arg* first_given(std::initializer_list<const Arg*> flags) {
    for (const Arg* fl : flags)
        if (fl->given()) return fl;
    return nullptr;
}

void require(const Arg& needed, const Arg& because) {
    if (!needed.given())
        throw UsageError(fmt::format("{}: required with {}", needed.name, because.name));
}

void refuse_together(std::string_view a, bool a_given, const Arg& b, std::string_view why) {
    if (a_given && b.given())
        throw UsageError(fmt::format("{}: cannot be combined with {} ({})", a, b.name, why));
}

void refuse_together(const Arg& a, const Arg& b, std::string_view why) {
    refuse_together(a.name, a.given(), b, why);
}

// The energy or the state of an equation whose coefficient flags are read.
void read_energy_or_state(const EquationArgs& f, const Arg& energy, Equation& eq) {
    eq.energy_flag = energy.name;
    if (f.with_state) {
        refuse_together(f.x0, energy, "give the energy or the initial state");
        refuse_together(f.v0, energy, "give the energy or the initial state");
        if (f.x0.given() || f.v0.given()) {
            require(f.x0, f.v0);
            require(f.v0, f.x0);
            const double x0 = parse_finite(f.x0);
            const double v0 = parse_finite(f.v0);
            try {
                (void)core::energy(eq.u, x0, v0);  // refuses an energy beyond the doubles
            } catch (const core::DomainError&) {
                throw UsageError(
                    fmt::format("{}: the energy of (x0, v0) = ({}, {}) overflows a "
                                "double",
                                f.x0.name, x0, v0));
            }
            eq.state = {x0, v0};
            return;
        }
    }
    if (!energy.given())
        throw UsageError(fmt::format("{}: required{} to give the energy", energy.name,
                                     f.with_state ? " (or --x0 and --v0)" : ""));
    const double E = parse_finite(energy);
    const double minimum = core::potential_minimum(eq.u);
    if (E < minimum)
        throw UsageError(
            fmt::format("{}: {} is below the potential minimum {}, where no motion "
                        "exists",
                        energy.name, E, minimum));
    eq.energy = E;
}

}  // namespace

Equation read_equation(const EquationArgs& f) {
    const Arg* backbone = first_given({&f.sigma, &f.gamma, &f.epsilon});
    const Arg* physical = first_given({&f.c4, &f.c2, &f.energy});
    if (backbone && physical)
        throw UsageError(fmt::format(
            "{}: the physical form (--c4, --c2, --energy) cannot be combined with the backbone "
            "form (--sigma, --gamma, --epsilon)",
            physical->name));
    Equation eq;
    if (backbone) {
        require(f.sigma, *backbone);
        require(f.gamma, *backbone);
        eq.backbone = true;
        // c4 = σ/2, c2 = γ: the scalings of eq:nontrivial_scaling are all 1, so E = ε.
        eq.u = core::backbone_quartic({parse_sign(f.sigma), parse_sign(f.gamma)});
        read_energy_or_state(f, f.epsilon, eq);
    } else if (physical) {
        require(f.c4, *physical);
        require(f.c2, *physical);
        eq.u = {parse_finite(f.c4), parse_finite(f.c2)};
        read_energy_or_state(f, f.energy, eq);
    } else {
        throw UsageError(fmt::format(
            "missing the equation: give --sigma S --gamma G --epsilon E or --c4 A --c2 B "
            "--energy E{}",
            f.with_state ? " (or --x0 X --v0 V instead of the energy)" : ""));
    }
    return eq;
}

void refuse_overflow(const Equation& eq, const core::SpectralParams& p,
                     std::vector<std::string_view> more) {
    std::vector<std::string_view> fields = core::overflowing_fields(p);
    fields.insert(fields.end(), more.begin(), more.end());
    if (fields.empty()) return;
    const std::string coefficients = eq.backbone ? "--sigma, --gamma" : "--c4, --c2";
    const std::string start = eq.state ? "--x0, --v0" : eq.energy_flag;
    throw UsageError(fmt::format(
        "{}, {}: the parameters of this bound motion overflow a double ({} not finite, with "
        "c4 = {}, c2 = {}, E = {}); give an equation whose parameters fit",
        coefficients, start, fmt::join(fields, ", "), p.quartic.c4, p.quartic.c2, p.energy));
}

namespace {

long long read_samples(const Arg& samples) {
    const std::string expected = fmt::format("an integer from 2 to {}", max_samples);
    long long n = 0;
    try {
        n = parse_integer(samples.name, *samples.text);
    } catch (const UsageError&) {
        n = 0;
    }
    if (n < 2 || n > max_samples)
        throw UsageError(
            fmt::format("{}: expected {}, got '{}'", samples.name, expected, *samples.text));
    return n;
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
    const bool listed = f.t.given() || f.t_values;
    refuse_together(f.t.name, listed, f.t_end, why);
    refuse_together(f.t.name, listed, f.samples, why);
    if (f.t_values) {
        check_list(f.t.name, *f.t_values);
        return f.t_values;
    }
    if (f.t.given()) return parse_list(f.t.name, *f.t.text);
    if (!f.t_end.given() && !f.samples.given()) return std::nullopt;
    require(f.t_end, f.samples);
    require(f.samples, f.t_end);
    const double t_end = parse_finite(f.t_end);
    if (t_end == 0)
        throw UsageError(fmt::format("{}: expected a nonzero finite time, got '{}'", f.t_end.name,
                                     *f.t_end.text));
    return evenly_spaced(t_end, read_samples(f.samples));
}

std::optional<double> read_dt(const TimeArgs& f) {
    if (!f.dt.given()) return std::nullopt;
    const double dt = parse_finite(f.dt);
    if (!(dt > 0))
        throw UsageError(
            fmt::format("{}: expected a positive finite step, got '{}'", f.dt.name, *f.dt.text));
    if (dt > max_dt)
        throw UsageError(fmt::format(
            "{}: expected a step of at most {} (the cap of dt in experiment files: a longer "
            "RK4 step does not follow the motion), got '{}'",
            f.dt.name, max_dt, *f.dt.text));
    return dt;
}

void check_step_count(const TimeArgs& f, const std::vector<double>& times, double dt) {
    double reach = 0;
    for (const double t : times) reach = std::max(reach, std::abs(t));
    const double steps = reach / dt;
    if (steps <= max_rk4_steps) return;
    const Arg& blame = f.dt.given() ? f.dt : (f.t.given() || f.t_values ? f.t : f.t_end);
    throw UsageError(
        fmt::format("{}: reaching |t| = {} with the RK4 step {} takes {:.3g} steps, "
                    "more than {:.0e}",
                    blame.name, reach, dt, steps, max_rk4_steps));
}

}  // namespace quartic::api
