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

Subcommand add_params(CLI::App& app) {
    auto args = std::make_shared<api::ParamsArgs>();
    CLI::App* sub = app.add_subcommand(
        "params", "Print the spectral parameters and harmonics of one motion as JSON");
    sub->footer(
        "Give the backbone form --sigma S --gamma G --epsilon E (S, G in {-1, 0, 1}) or "
        "the physical form --c4 A --c2 B --energy E. T is the clock of the paper's series "
        "(Omega0 = 2 pi/T); period is the motion's own period: T/2 inside one (+1,-1) well "
        "(regime even_dc, only even harmonics), else T. harmonics is [] where there is no "
        "discrete series (separatrix, equilibrium, unbound).");
    add_equation_flags(*sub, args->equation);
    add_value_flag(*sub, args->tol, "X",
                   "list harmonics down to this size relative to the largest (default 1e-16)");
    return {sub, [args] { write_stdout(report::dump(api::params(*args)) + "\n"); }};
}

}  // namespace quartic::cli
