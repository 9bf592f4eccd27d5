// quartic-report spacecraft: torque-free rotation of a rigid body (paper Section 4 and
// its Method): the shared clock, branch and per-axis spectra as JSON, or with times the
// spectral ω(t) next to an RK4 integration of Euler's equations as CSV.
#include <algorithm>
#include <array>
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
#include "core/rigid_body.hpp"
#include "report/json.hpp"

namespace quartic::cli {

namespace {

struct SpacecraftFlags {
    Flag inertia, omega;
    TimeFlags times;
    bool quiet = false;
};

core::Vec3 read_vec3(const Flag& flag, std::string_view expected) {
    const std::vector<double> items = parse_list(flag.name, flag.text);
    if (items.size() != 3)
        throw UsageError(fmt::format("{}: expected {}, got {} number{} in '{}'", flag.name,
                                     expected, items.size(), items.size() == 1 ? "" : "s",
                                     flag.text));
    return {items[0], items[1], items[2]};
}

core::Vec3 read_inertia(const Flag& flag) {
    constexpr std::string_view expected = "three positive moments I1,I2,I3";
    const core::Vec3 I = read_vec3(flag, expected);
    if (!std::all_of(I.begin(), I.end(), [](double x) { return x > 0; }))
        throw UsageError(fmt::format("{}: expected {}, got '{}'", flag.name, expected, flag.text));
    if (const auto broken = core::triangle_violation(I))
        throw UsageError(
            fmt::format("{}: expected moments a body can have (each at most the sum "
                        "of the other two), got '{}': {}",
                        flag.name, flag.text, *broken));
    return I;
}

core::Vec3 read_omega(const Flag& flag) {
    const core::Vec3 w = read_vec3(flag, "three rates W1,W2,W3");
    if (std::all_of(w.begin(), w.end(), [](double x) { return x == 0; }))
        throw UsageError(
            fmt::format("{}: expected a nonzero angular velocity, got '{}' (a body at rest)",
                        flag.name, flag.text));
    return w;
}

void require_given(const Flag& flag) {
    if (!flag.given()) throw UsageError(fmt::format("{}: required", flag.name));
}

std::string omega_csv(const core::TorqueFreeBody& body, const core::TrajectoryBody& rk4) {
    std::string csv = "t,w1_spectral,w2_spectral,w3_spectral,w1_rk4,w2_rk4,w3_rk4\n";
    for (std::size_t i = 0; i < rk4.t.size(); ++i) {
        const double t = rk4.t[i];
        const core::Vec3 w = body.omega(t);
        const core::Vec3& r = rk4.omega[i];
        const std::array row{t, w[0], w[1], w[2], r[0], r[1], r[2]};
        require_finite(row, "t,w1_spectral,w2_spectral,w3_spectral,w1_rk4,w2_rk4,w3_rk4");
        append_csv_row(csv, row);
    }
    return csv;
}

// The JSON of the body, or with times the CSV of its rates beside RK4.
void solve_and_print(const SpacecraftFlags& f, const core::Vec3& I, const core::Vec3& w0,
                     const std::optional<std::vector<double>>& times, std::optional<double> step) {
    const core::TorqueFreeBody body(I, w0);
    if (!times) {
        write_stdout(report::dump(report::body_json(body)) + "\n");
        return;
    }
    const double dt = step ? *step : core::default_rk4_step(I, w0);
    check_step_count(f.times, *times, dt);
    const core::TrajectoryBody rk4 = core::rk4_rigid_body(I, w0, *times, dt);
    write_stdout(omega_csv(body, rk4));
    if (!f.quiet)
        say("rk4: dt={:.6g} energy drift={:.3g} L2 drift={:.3g} (relative)", rk4.dt,
            rk4.energy_drift, rk4.momentum_drift);
}

void run_spacecraft(const SpacecraftFlags& f) {
    require_given(f.inertia);
    require_given(f.omega);
    const core::Vec3 I = read_inertia(f.inertia);
    const core::Vec3 w0 = read_omega(f.omega);
    const auto times = read_times(f.times);
    const std::optional<double> step = read_dt(f.times);
    if (!times && step)
        throw UsageError(
            fmt::format("{}: needs sample times (--t, or --t-end and --samples)", f.times.dt.name));
    try {
        solve_and_print(f, I, w0, times, step);
    } catch (const core::DomainError& e) {
        // What the core refuses about the body is reported against the flags that set it.
        throw UsageError(fmt::format("{}, {}: {}", f.inertia.name, f.omega.name, e.what()));
    }
}

}  // namespace

Subcommand add_spacecraft(CLI::App& app) {
    auto flags = std::make_shared<SpacecraftFlags>();
    CLI::App* sub = app.add_subcommand(
        "spacecraft",
        "Torque-free rigid body: clock, branch and per-axis spectra as JSON, or with times "
        "the rates as CSV");
    sub->footer(
        "Without times: JSON of E, L2, C1, C3, T, Omega0, branch and the three axes. "
        "With --t or --t-end/--samples: CSV of the spectral and RK4 rates.");
    add_value_flag(*sub, flags->inertia, "--inertia", "I1,I2,I3", "principal moments, any order");
    add_value_flag(*sub, flags->omega, "--omega", "W1,W2,W3", "angular velocity at t = 0");
    add_time_flags(*sub, flags->times);
    sub->add_flag("--quiet", flags->quiet, "no RK4 diagnostics on stderr");
    return {sub, [flags] { run_spacecraft(*flags); }};
}

}  // namespace quartic::cli
