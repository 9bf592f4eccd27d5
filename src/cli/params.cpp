// SPDX-License-Identifier: BSD-3-Clause
// quartic-report params: the spectral parameters of one motion as a JSON object
// (api::params; eq:spectral_scale, eq:spectral_params, eq:spectral_osc).
#include <memory>

#include <CLI/CLI.hpp>

#include "api/commands.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "report/json.hpp"

namespace quartic::cli {

namespace {

struct ParamsFlags {
    api::ParamsArgs args;
    ValueFlags flags;
};

}  // namespace

Subcommand add_params(CLI::App& app) {
    auto f = std::make_shared<ParamsFlags>();
    CLI::App* sub = app.add_subcommand(
        "params", "Print the spectral parameters and harmonics of one motion as JSON");
    sub->footer(
        "Give the backbone form --sigma S --gamma G --epsilon E (S, G in {-1, 0, 1}) or "
        "the physical form --c4 A --c2 B --energy E. T is the clock of the paper's series "
        "(Omega0 = 2 pi/T); period is the motion's own period: T/2 inside one (+1,-1) well "
        "(regime even_dc, only even harmonics), else T. harmonics is [] where there is no "
        "discrete series (separatrix, equilibrium, unbound).");
    add_equation_flags(*sub, f->flags, f->args.equation);
    f->flags.add_number(*sub, f->args.tol, "--tol", "X",
                        "list harmonics down to this size relative to the largest (default 1e-16)");
    return {sub, [f] {
                f->flags.read();
                write_stdout(report::dump(api::params(f->args)) + "\n");
            }};
}

}  // namespace quartic::cli
