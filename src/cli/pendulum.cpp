// SPDX-License-Identifier: BSD-3-Clause
// quartic-report pendulum: the plane pendulum (api::pendulum; docs/design.md §2, "The
// pendulum"): without times its parameters and lines as JSON, with them the exact θ and θ'
// beside RK4 as CSV.
#include <array>
#include <memory>
#include <string>
#include <variant>

#include <CLI/CLI.hpp>

#include "api/pendulum.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "report/json.hpp"

namespace quartic::cli {

namespace {

struct PendulumFlags {
    api::PendulumArgs args;
    ValueFlags flags;
    bool quiet = false;
};

void print_samples(const api::PendulumSamples& s, bool quiet) {
    std::string csv = "t,theta,dtheta,theta_rk4,dtheta_rk4\n";
    for (std::size_t i = 0; i < s.t.size(); ++i)
        append_csv_row(
            csv, std::array{s.t[i], s.theta[i], s.dtheta[i], s.theta_rk4[i], s.dtheta_rk4[i]});
    write_stdout(csv);
    if (!quiet) say("rk4: dt={:.6g} energy drift={:.3g} (max |E(t) - E(0)|)", s.dt, s.energy_drift);
}

void run_pendulum(const PendulumFlags& f) {
    f.flags.read();
    const auto result = api::pendulum(f.args);
    if (const auto* doc = std::get_if<report::Json>(&result))
        write_stdout(report::dump(*doc) + "\n");
    else
        print_samples(std::get<api::PendulumSamples>(result), f.quiet);
}

}  // namespace

Subcommand add_pendulum(CLI::App& app) {
    auto f = std::make_shared<PendulumFlags>();
    CLI::App* sub = app.add_subcommand(
        "pendulum",
        "The plane pendulum theta'' + omega0^2 sin(theta) = 0: its parameters and lines as "
        "JSON, or the exact motion beside RK4 as CSV");
    sub->footer(
        "Give --omega0 W with the energy --energy E (E = theta'^2/2 + W^2 (1 - cos theta); "
        "the start theta = 0, theta' >= 0) or an initial state --theta0 A --dtheta0 V. "
        "Without times: JSON of the regime (rest, libration, separatrix, rotation), k, K, "
        "K_prime, T (the clock of the series: 4K/W in libration, 4Kk/W in rotation), "
        "period (the motion's own: T, or T/2 in rotation), Omega0 = 2 pi/T, the lines of "
        "theta' (rate_harmonics) and of theta (angle_harmonics, libration only). With --t "
        "or --t-end/--samples: CSV t,theta,dtheta,theta_rk4,dtheta_rk4; the RK4 step and "
        "energy drift go to stderr.");
    f->flags.add_number(*sub, f->args.omega0, "--omega0", "W",
                        "the small-swing angular frequency, > 0");
    f->flags.add_number(*sub, f->args.energy, "--energy", "E",
                        "the energy, >= 0 (separatrix: 2 W^2)");
    f->flags.add_number(*sub, f->args.theta0, "--theta0", "A", "the angle at t = 0 (rad)");
    f->flags.add_number(*sub, f->args.dtheta0, "--dtheta0", "V",
                        "the angular velocity at t = 0 (rad/s)");
    f->flags.add_number(*sub, f->args.tol, "--tol", "X",
                        "list lines while the rest is at least X of the amplitude (default 1e-16)");
    add_time_flags(*sub, f->flags, f->args.times);
    sub->add_flag("--quiet", f->quiet, "no RK4 diagnostics on stderr");
    return {sub, [f] { run_pendulum(*f); }};
}

}  // namespace quartic::cli
