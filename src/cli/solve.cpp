// SPDX-License-Identifier: BSD-3-Clause
// quartic-report solve: the spectral solution next to an RK4 reference, as CSV
// t,q_spectral,q_rk4 (api::solve; docs/design.md §3).
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "api/commands.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "core/rk4.hpp"

namespace quartic::cli {

namespace {

struct SolveFlags {
    api::SolveArgs args;
    ValueFlags flags;
    bool quiet = false;
};

// The CSV, then the RK4 step and drift (unless --quiet) and, where the reference left the
// motion's region, a note naming the time, printed with --quiet too, since it explains
// the empty cells (docs/design.md §3).
void print_solution(const api::Solution& s, bool quiet) {
    std::string csv = "t,q_spectral,q_rk4\n";
    for (std::size_t i = 0; i < s.t.size(); ++i)
        append_csv_row(csv, std::array{s.t[i], s.q_spectral[i], s.q_rk4[i]});
    write_stdout(csv);
    if (!quiet) say("rk4: dt={:.6g} energy drift={:.3g} (max |E(t) - E(0)|)", s.dt, s.energy_drift);
    for (const double t : {s.left_forward, s.left_backward})
        if (!std::isnan(t))
            say("rk4: the reference left the motion's region |x| <= (1 + {:g}) X (X = {:.17g}, "
                "the largest |x| of the exact motion) at t = {:.17g}; q_rk4 is empty from there on",
                core::rk4_region_margin, s.extent, t);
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
    add_equation_flags(*sub, flags->flags, flags->args.equation);
    add_time_flags(*sub, flags->flags, flags->args.times);
    sub->add_flag("--quiet", flags->quiet, "no RK4 diagnostics on stderr");
    return {sub, [flags] {
                flags->flags.read();
                print_solution(api::solve(flags->args), flags->quiet);
            }};
}

}  // namespace quartic::cli
