// SPDX-License-Identifier: BSD-3-Clause
// quartic-report spacecraft: torque-free rotation of a rigid body (api::spacecraft; paper
// Section 4 and its Method): the shared clock, branch and per-axis spectra as JSON, or
// with times the spectral ω(t) next to an RK4 integration of Euler's equations as CSV.
#include <array>
#include <memory>
#include <string>
#include <variant>

#include <CLI/CLI.hpp>

#include "api/commands.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "cli/text.hpp"
#include "report/json.hpp"

namespace quartic::cli {

namespace {

struct SpacecraftFlags {
    api::SpacecraftArgs args;
    ValueFlags flags;
    bool quiet = false;
};

void print_rates(const api::BodyRates& r, bool quiet) {
    std::string csv = "t,w1_spectral,w2_spectral,w3_spectral,w1_rk4,w2_rk4,w3_rk4\n";
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        const auto& w = r.spectral[i];
        const auto& k = r.rk4[i];
        append_csv_row(csv, std::array{r.t[i], w[0], w[1], w[2], k[0], k[1], k[2]});
    }
    write_stdout(csv);
    if (!quiet)
        say("rk4: dt={:.6g} energy drift={:.3g} L2 drift={:.3g} (relative)", r.dt, r.energy_drift,
            r.momentum_drift);
}

void run_spacecraft(const SpacecraftFlags& f) {
    f.flags.read();
    const auto result = api::spacecraft(f.args);
    if (const auto* doc = std::get_if<report::Json>(&result))
        write_stdout(report::dump(*doc) + "\n");
    else
        print_rates(std::get<api::BodyRates>(result), f.quiet);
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
    add_body_flags(*sub, flags->flags, flags->args.inertia, flags->args.omega);
    add_time_flags(*sub, flags->flags, flags->args.times);
    sub->add_flag("--quiet", flags->quiet, "no RK4 diagnostics on stderr");
    return {sub, [flags] { run_spacecraft(*flags); }};
}

}  // namespace quartic::cli
