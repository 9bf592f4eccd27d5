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

// The series and the RK4 reference at the times, printed. The reference is kept to the
// exact motion's region (core::rk4_quartic_within): where it leaves, its cells are empty
// from there on and a note names the time, printed with --quiet too, since it explains
// the data (docs/design.md §3).
void solve_and_print(const SolveFlags& f, const Equation& eq, const std::vector<double>& times,
                     std::optional<double> step) {
    const core::Motion motion = eq.state
                                    ? core::Motion::from_state(eq.u, (*eq.state)[0], (*eq.state)[1])
                                    : core::Motion::canonical(eq.u, *eq.energy);
    refuse_overflow(eq, motion.params());
    const auto [x0, v0] = eq.state.value_or(canonical_state(motion.params()));
    const double dt = step ? *step : core::default_rk4_step(eq.u, x0, v0);
    check_step_count(f.times, times, dt);
    const double extent = motion.extent();
    const core::Trajectory1D rk4 = core::rk4_quartic_within(eq.u, x0, v0, times, dt, extent);

    std::string csv = "t,q_spectral,q_rk4\n";
    for (std::size_t i = 0; i < times.size(); ++i) {
        const std::array exact{times[i], motion.position(times[i])};
        require_finite(exact, "t,q_spectral");
        // NaN only past where the reference left (an empty cell); else a number.
        const bool ended = times[i] >= 0
                               ? !std::isnan(rk4.left_forward) && times[i] >= rk4.left_forward
                               : !std::isnan(rk4.left_backward) && times[i] <= rk4.left_backward;
        const std::array row{exact[0], exact[1], rk4.x[i]};
        if (!ended) require_finite(row, "t,q_spectral,q_rk4");
        append_csv_row(csv, row);
    }
    write_stdout(csv);
    if (!f.quiet)
        say("rk4: dt={:.6g} energy drift={:.3g} (max |E(t) - E(0)|)", rk4.dt, rk4.energy_drift);
    for (const double t : {rk4.left_forward, rk4.left_backward})
        if (!std::isnan(t))
            say("rk4: the reference left the motion's region |x| <= (1 + {:g}) X (X = {:.17g}, "
                "the largest |x| of the exact motion) at t = {:.17g}; q_rk4 is empty from there on",
                core::rk4_region_margin, extent, t);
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
        "--samples N. RK4 step and energy drift go to stderr. Where the RK4 reference "
        "leaves the exact motion's region (|x| beyond (1 + 1e-6) times the motion's largest "
        "|x|, or not finite) its cells are empty from there on and stderr says when.");
    add_equation_flags(*sub, flags->equation, true);
    add_time_flags(*sub, flags->times);
    sub->add_flag("--quiet", flags->quiet, "no RK4 diagnostics on stderr");
    return {sub, [flags] { run_solve(*flags); }};
}

}  // namespace quartic::cli
