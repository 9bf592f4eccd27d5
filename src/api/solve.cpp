// SPDX-License-Identifier: BSD-3-Clause
// solve: the spectral solution next to an RK4 reference at the requested times
// (docs/design.md §3).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "api/commands.hpp"
#include "api/detail/require_finite.hpp"
#include "core/error.hpp"
#include "core/motion.hpp"
#include "core/rk4.hpp"
#include "report/parallel.hpp"

namespace quartic::api {

namespace {

// Outside the two barriers of a (-1,+1) potential (c4 < 0 < c2, U largest at
// x² = -c2/(2 c4)) every motion runs away, whatever its energy.
bool outside_barriers(const core::Quartic& u, double x0) {
    return u.c4 < 0 && u.c2 > 0 && x0 * x0 > -u.c2 / (2 * u.c4);
}

// solve integrates bound motions only; say so, naming the argument that set the motion. A
// state at rest at x0 = 0 is the equilibrium x(t) = 0 in every archetype (U'(0) = 0),
// also on top of a runaway's hill (docs/design.md §3).
void refuse_unbound(const Equation& eq) {
    const auto [x0, v0] = eq.state.value_or(std::array<double, 2>{0, 0});
    if (eq.state && x0 == 0 && v0 == 0) return;
    const double E = eq.energy ? *eq.energy : core::energy(eq.u, x0, v0);
    const bool unbound = core::classify(eq.u, E).regime == core::Regime::unbound ||
                         (eq.state && outside_barriers(eq.u, x0));
    if (!unbound) return;
    throw UsageError(
        fmt::format("{}: the motion at energy {} is unbound (it runs away to "
                    "infinity); solve needs a bound motion",
                    eq.state ? eq.state_name : eq.energy_name, E));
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

// The RK4 reference at the times, kept to the exact motion's region
// (core::rk4_quartic_within); without it (rk4 off) NaN throughout.
core::Trajectory1D reference(const TimeArgs& f, const Equation& eq, const core::Motion& motion,
                             const std::vector<double>& times, std::optional<double> step,
                             bool rk4) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (!rk4)
        return {.t = {},
                .x = std::vector<double>(times.size(), nan),
                .v = {},
                .dt = nan,
                .energy_drift = nan};
    const auto [x0, v0] = eq.state.value_or(canonical_state(motion.params()));
    const double dt = step ? *step : core::default_rk4_step(eq.u, x0, v0);
    check_step_count(f, times, dt);
    return core::rk4_quartic_within(eq.u, x0, v0, times, dt, motion.extent());
}

// motion.position(t[i]) into out[i]: for a periodic motion, sign · series(series_time(t)) as Motion::position sums it, the series in blocks by SpectralSeries::values (the
// same numbers, several times per recurrence).
void positions_in_blocks(const core::Motion& motion, std::span<const double> t,
                         std::span<double> out) {
    if (!motion.series()) {
        for (std::size_t i = 0; i < t.size(); ++i) out[i] = motion.position(t[i]);
        return;
    }
    const double sign = motion.sign();
    constexpr std::size_t block = 1024;
    std::array<double, block> phase;
    for (std::size_t start = 0; start < t.size(); start += block) {
        const std::size_t n = std::min(block, t.size() - start);
        for (std::size_t i = 0; i < n; ++i) phase[i] = motion.series_time(t[start + i]);
        const std::span<double> values = out.subspan(start, n);
        motion.series()->values(std::span(phase).first(n), values);
        for (double& x : values) x *= sign;
    }
}

// The same, in chunks spread over the threads this call may use (report/parallel.hpp):
// each value depends on its time alone, so the numbers do not depend on the threads.
void positions(const core::Motion& motion, std::span<const double> t, std::span<double> out) {
    constexpr std::size_t chunk = std::size_t{1} << 16;
    const std::size_t chunks = (t.size() + chunk - 1) / chunk;
    report::parallel_for(chunks, report::available_threads(), [&](std::size_t c) {
        const std::size_t start = c * chunk, n = std::min(chunk, t.size() - start);
        positions_in_blocks(motion, t.subspan(start, n), out.subspan(start, n));
    });
}

// Every computed value is a number (the times are, by read_times): a NaN or infinity is
// an internal failure, named by detail::require_finite. q_rk4 is NaN only past where the
// reference left (an empty cell) or without it. The test per row is inline, the naming
// only at a failure: this loop runs once per time.
void require_finite_rows(const Solution& s, bool rk4) {
    const auto ended = [&](double t) {
        return !rk4 || (t >= 0 ? !std::isnan(s.left_forward) && t >= s.left_forward
                               : !std::isnan(s.left_backward) && t <= s.left_backward);
    };
    for (std::size_t i = 0; i < s.t.size(); ++i) {
        const double t = s.t[i];
        if (std::isfinite(s.q_spectral[i]) && (ended(t) || std::isfinite(s.q_rk4[i]))) continue;
        detail::require_finite(std::array{t, s.q_spectral[i]}, "t,q_spectral");
        detail::require_finite(std::array{t, s.q_spectral[i], s.q_rk4[i]}, "t,q_spectral,q_rk4");
    }
}

// The series and the reference at the times.
Solution solve_motion(const TimeArgs& f, const Equation& eq, std::vector<double> times,
                      std::optional<double> step, bool rk4) {
    const core::Motion motion = eq.state
                                    ? core::Motion::from_state(eq.u, (*eq.state)[0], (*eq.state)[1])
                                    : core::Motion::canonical(eq.u, *eq.energy);
    refuse_overflow(eq, motion.params());
    core::Trajectory1D ref = reference(f, eq, motion, times, step, rk4);

    Solution s{std::move(times), {},
               std::move(ref.x), ref.dt,
               ref.energy_drift, motion.extent(),
               ref.left_forward, ref.left_backward};
    s.q_spectral.resize(s.t.size());
    positions(motion, s.t, s.q_spectral);
    require_finite_rows(s, rk4);
    return s;
}

}  // namespace

Solution solve(SolveArgs a) {
    const Equation eq = read_equation(a.equation);
    auto times = read_times(std::move(a.times));
    if (!times)
        throw UsageError(fmt::format("{}: required: give {} or {} {}", a.times.t.name,
                                     with_value(a.times.t.name, "T1,T2,...", "[T1, T2, ...]"),
                                     with_value(a.times.t_end.name, "T"),
                                     with_value(a.times.samples.name, "N")));
    const std::optional<double> step = read_dt(a.times);
    refuse_unused_step(a.times, a.rk4);
    try {
        refuse_unbound(eq);
        return solve_motion(a.times, eq, std::move(*times), step, a.rk4);
    } catch (const core::DomainError& e) {
        // What the core refuses about the motion is reported against what set it.
        throw UsageError(
            fmt::format("{}: {}", eq.state ? eq.state_name : eq.energy_name, e.what()));
    }
}

}  // namespace quartic::api
