// quartic-report solve: the spectral solution next to an RK4 reference, as CSV
// t,q_spectral,q_rk4 (docs/design.md §3).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "core/errors.hpp"
#include "core/motion.hpp"
#include "core/rk4.hpp"

namespace quartic::cli {

namespace {

struct SolveFlags {
    EquationFlags equation;
    TimeFlags times;
    bool quiet = false;
};

// Outside the two barriers of a (-1,+1) potential (c4 < 0 < c2, U largest at
// x² = -c2/(2 c4)) every motion runs away, whatever its energy.
bool outside_barriers(const core::Quartic& u, double x0) {
    return u.c4 < 0 && u.c2 > 0 && x0 * x0 > -u.c2 / (2 * u.c4);
}

// solve integrates bound motions only; say so, naming the flag that set the motion. A
// state at rest at x0 = 0 is the equilibrium x(t) = 0 in every archetype (U'(0) = 0),
// also on top of a runaway's hill (docs/design.md §3).
void refuse_unbound(const Equation& eq) {
    const auto [x0, v0] = eq.state.value_or(std::array<double, 2>{0, 0});
    if (eq.state && x0 == 0 && v0 == 0) return;
    const double E = eq.energy ? *eq.energy : core::energy(eq.u, x0, v0);
    const bool unbound = core::classify(eq.u, E).regime == core::Regime::unbound ||
                         (eq.state && outside_barriers(eq.u, x0));
    if (!unbound) return;
    const std::string& flag = eq.state ? eq.state_flag : eq.energy_flag;
    throw UsageError(
        fmt::format("{}: the motion at energy {} is unbound (it runs away to "
                    "infinity); solve needs a bound motion",
                    flag, E));
}

// The paper's canonical initial condition (Section 3, Appendix B): class 1 (sqrt A1, 0),
// class 2 (0, sqrt(2E)), the harmonic archetype (sqrt(E/c2), 0) (eq:simple_harmonic_sols).
std::array<double, 2> canonical_state(const core::SpectralParams& p) {
    switch (p.kind.spectral_class) {
    case 1: return {std::sqrt(std::max(p.A1, 0.0)), 0};
    case 2: return {0, std::sqrt(2 * std::max(p.energy, 0.0))};
    default: return {p.quartic.c2 > 0 ? std::sqrt(std::max(p.energy / p.quartic.c2, 0.0)) : 0, 0};
    }
}

// The series and the RK4 reference at the times, printed.
void solve_and_print(const SolveFlags& f, const Equation& eq, const std::vector<double>& times,
                     std::optional<double> step) {
    const core::Motion motion = eq.state
                                    ? core::Motion::from_state(eq.u, (*eq.state)[0], (*eq.state)[1])
                                    : core::Motion::canonical(eq.u, *eq.energy);
    const auto [x0, v0] = eq.state.value_or(canonical_state(motion.params()));
    const double dt = step ? *step : core::default_rk4_step(eq.u, x0, v0);
    check_step_count(f.times, times, dt);
    const core::Trajectory1D rk4 = core::rk4_quartic(eq.u, x0, v0, times, dt);

    std::string csv = "t,q_spectral,q_rk4\n";
    refuse_overflow(eq, motion.params());
    for (std::size_t i = 0; i < times.size(); ++i) {
        const std::array row{times[i], motion.position(times[i]), rk4.x[i]};
        require_finite(row, "t,q_spectral,q_rk4");
        append_csv_row(csv, row);
    }
    write_stdout(csv);
    if (!f.quiet)
        say("rk4: dt={:.6g} energy drift={:.3g} (max |E(t) - E(0)|)", rk4.dt, rk4.energy_drift);
}

void run_solve(const SolveFlags& f) {
    const Equation eq = read_equation(f.equation);
    const auto times = read_times(f.times);
    if (!times) throw UsageError("--t: required: give --t T1,T2,... or --t-end T --samples N");
    const std::optional<double> step = read_dt(f.times);
    try {
        refuse_unbound(eq);
        solve_and_print(f, eq, *times, step);
    } catch (const core::DomainError& e) {
        // What the core refuses about the motion is reported against the flag that set it.
        throw UsageError(
            fmt::format("{}: {}", eq.state ? eq.state_flag : eq.energy_flag, e.what()));
    }
}

}  // namespace

Subcommand add_solve(CLI::App& app) {
    auto flags = std::make_shared<SolveFlags>();
    CLI::App* sub = app.add_subcommand(
        "solve", "Print the spectral solution and an RK4 reference at the given times as CSV");
    sub->footer(
        "Give the backbone form --sigma S --gamma G or the physical form --c4 A --c2 B, "
        "with the energy (--epsilon E or --energy E: the paper's canonical start) or "
        "an initial state --x0 X --v0 V, and the times --t T1,T2,... or --t-end T "
        "--samples N. RK4 step and energy drift go to stderr.");
    add_equation_flags(*sub, flags->equation, true);
    add_time_flags(*sub, flags->times);
    sub->add_flag("--quiet", flags->quiet, "no RK4 diagnostics on stderr");
    return {sub, [flags] { run_solve(*flags); }};
}

}  // namespace quartic::cli
