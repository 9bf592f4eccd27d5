#include "cli/flags.hpp"

#include <algorithm>
#include <cmath>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/arguments.hpp"
#include "core/errors.hpp"

namespace quartic::cli {

bool Flag::given() const { return option != nullptr && option->count() > 0; }

void add_value_flag(CLI::App& app, Flag& flag, std::string name, std::string value_name,
                    std::string description) {
    flag.name = name;
    flag.option = app.add_option(std::move(name), flag.text, std::move(description))
                      ->type_name(std::move(value_name));
}

std::vector<std::string> value_flag_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options()) {
        if (opt->get_expected_min() < 1) continue;  // a switch such as --quiet
        for (const auto& lname : opt->get_lnames()) names.push_back("--" + lname);
        for (const auto& sname : opt->get_snames()) names.push_back("-" + sname);
    }
    return names;
}

void add_equation_flags(CLI::App& app, EquationFlags& f, bool with_state) {
    f.with_state = with_state;
    add_value_flag(app, f.sigma, "--sigma", "S", "backbone: sign of the quartic term, -1, 0 or 1");
    add_value_flag(app, f.gamma, "--gamma", "G",
                   "backbone: sign of the quadratic term, -1, 0 or 1");
    add_value_flag(app, f.epsilon, "--epsilon", "E", "backbone: energy epsilon");
    add_value_flag(app, f.c4, "--c4", "A", "physical: U = c4 x^4 + c2 x^2");
    add_value_flag(app, f.c2, "--c2", "B", "physical: U = c4 x^4 + c2 x^2");
    add_value_flag(app, f.energy, "--energy", "E", "physical: energy E");
    if (with_state) {
        add_value_flag(app, f.x0, "--x0", "X", "initial position (instead of the energy)");
        add_value_flag(app, f.v0, "--v0", "V", "initial velocity (with --x0)");
    }
}

namespace {

// The first given flag of a list, or nullptr.
const Flag* first_given(std::initializer_list<const Flag*> flags) {
    for (const Flag* fl : flags)
        if (fl->given()) return fl;
    return nullptr;
}

void require(const Flag& needed, const Flag& because) {
    if (!needed.given())
        throw UsageError(fmt::format("{}: required with {}", needed.name, because.name));
}

void refuse_together(const Flag& a, const Flag& b, std::string_view why) {
    if (a.given() && b.given())
        throw UsageError(fmt::format("{}: cannot be combined with {} ({})", a.name, b.name, why));
}

// The energy or the state of an equation whose coefficient flags are read.
void read_energy_or_state(const EquationFlags& f, const Flag& energy, Equation& eq) {
    eq.energy_flag = energy.name;
    if (f.with_state) {
        refuse_together(f.x0, energy, "give the energy or the initial state");
        refuse_together(f.v0, energy, "give the energy or the initial state");
        if (f.x0.given() || f.v0.given()) {
            require(f.x0, f.v0);
            require(f.v0, f.x0);
            const double x0 = parse_finite(f.x0.name, f.x0.text);
            const double v0 = parse_finite(f.v0.name, f.v0.text);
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
    const double E = parse_finite(energy.name, energy.text);
    const double minimum = core::potential_minimum(eq.u);
    if (E < minimum)
        throw UsageError(
            fmt::format("{}: {} is below the potential minimum {}, where no motion "
                        "exists",
                        energy.name, E, minimum));
    eq.energy = E;
}

}  // namespace

Equation read_equation(const EquationFlags& f) {
    const Flag* backbone = first_given({&f.sigma, &f.gamma, &f.epsilon});
    const Flag* physical = first_given({&f.c4, &f.c2, &f.energy});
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
        eq.u = core::backbone_quartic(
            {parse_sign(f.sigma.name, f.sigma.text), parse_sign(f.gamma.name, f.gamma.text)});
        read_energy_or_state(f, f.epsilon, eq);
    } else if (physical) {
        require(f.c4, *physical);
        require(f.c2, *physical);
        eq.u = {parse_finite(f.c4.name, f.c4.text), parse_finite(f.c2.name, f.c2.text)};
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

void add_time_flags(CLI::App& app, TimeFlags& f) {
    add_value_flag(app, f.t, "--t", "T1,T2,...", "sample times, comma-separated");
    add_value_flag(app, f.t_end, "--t-end", "T", "sample from 0 to T inclusive (with --samples)");
    add_value_flag(app, f.samples, "--samples", "N",
                   "number of samples, at least 2 (with --t-end)");
    add_value_flag(app, f.dt, "--dt", "H",
                   "RK4 step (default: one that keeps the error near 1e-10)");
}

namespace {

long long read_samples(const Flag& samples) {
    const std::string expected = fmt::format("an integer from 2 to {}", max_samples);
    long long n = 0;
    try {
        n = parse_integer(samples.name, samples.text);
    } catch (const UsageError&) {
        n = 0;
    }
    if (n < 2 || n > max_samples)
        throw UsageError(
            fmt::format("{}: expected {}, got '{}'", samples.name, expected, samples.text));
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

std::optional<std::vector<double>> read_times(const TimeFlags& f) {
    refuse_together(f.t, f.t_end, "give a list of times or an end time and a sample count");
    refuse_together(f.t, f.samples, "give a list of times or an end time and a sample count");
    if (f.t.given()) return parse_list(f.t.name, f.t.text);
    if (!f.t_end.given() && !f.samples.given()) return std::nullopt;
    require(f.t_end, f.samples);
    require(f.samples, f.t_end);
    const double t_end = parse_finite(f.t_end.name, f.t_end.text);
    if (t_end == 0)
        throw UsageError(fmt::format("{}: expected a nonzero finite time, got '{}'", f.t_end.name,
                                     f.t_end.text));
    return evenly_spaced(t_end, read_samples(f.samples));
}

std::optional<double> read_dt(const TimeFlags& f) {
    if (!f.dt.given()) return std::nullopt;
    const double dt = parse_finite(f.dt.name, f.dt.text);
    if (!(dt > 0))
        throw UsageError(
            fmt::format("{}: expected a positive finite step, got '{}'", f.dt.name, f.dt.text));
    if (dt > max_dt)
        throw UsageError(fmt::format(
            "{}: expected a step of at most {} (the cap of dt in experiment files: a longer "
            "RK4 step does not follow the motion), got '{}'",
            f.dt.name, max_dt, f.dt.text));
    return dt;
}

void check_step_count(const TimeFlags& f, const std::vector<double>& times, double dt) {
    double reach = 0;
    for (const double t : times) reach = std::max(reach, std::abs(t));
    const double steps = reach / dt;
    if (steps <= max_rk4_steps) return;
    const Flag& blame = f.dt.given() ? f.dt : (f.t.given() ? f.t : f.t_end);
    throw UsageError(
        fmt::format("{}: reaching |t| = {} with the RK4 step {} takes {:.3g} steps, "
                    "more than {:.0e}",
                    blame.name, reach, dt, steps, max_rk4_steps));
}

}  // namespace quartic::cli
