// quartic-report params: the spectral parameters of one motion as a JSON object
// (eq:spectral_scale, eq:spectral_params, eq:spectral_osc).
#include <cmath>
#include <memory>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "core/errors.hpp"
#include "core/spectral.hpp"
#include "core/wick.hpp"
#include "report/json.hpp"

namespace quartic::cli {

namespace {

struct ParamsFlags {
    EquationFlags equation;
    Flag tol;
};

// The relative size below which harmonics are dropped: in (0, 1), default 1e-16.
double read_tol(const Flag& tol) {
    if (!tol.given()) return 1e-16;
    const double x = parse_finite(tol.name, tol.text);
    if (!(x > 0 && x < 1))
        throw UsageError(
            fmt::format("{}: expected a number in (0, 1), got '{}'", tol.name, tol.text));
    return x;
}

// What params prints beyond SpectralParams that a bound motion needs finite: tau_star
// (infinite, printed null, only for the harmonic archetype) and the coefficients.
std::vector<std::string_view> printed_overflows(const core::SpectralParams& p,
                                                const std::vector<core::Harmonic>& terms) {
    std::vector<std::string_view> out;
    const core::Regime r = p.kind.regime;
    const bool has_tau_star =
        r != core::Regime::unbound && r != core::Regime::equilibrium && r != core::Regime::harmonic;
    if (has_tau_star && !std::isfinite(core::tau_star(p))) out.push_back("tau_star");
    for (const core::Harmonic& h : terms)
        if (!std::isfinite(h.coefficient)) {
            out.push_back("harmonics");
            break;
        }
    return out;
}

void run_params(const ParamsFlags& f) {
    const Equation eq = read_equation(f.equation);
    const double tol = read_tol(f.tol);
    try {
        const core::SpectralParams p = core::spectral_params(eq.u, *eq.energy);
        const auto terms = core::harmonics(p, tol);
        refuse_overflow(eq, p, printed_overflows(p, terms));
        write_stdout(report::dump(report::spectral_params_json(p, terms, true)) + "\n");
    } catch (const core::DomainError& e) {
        // What the core refuses about the motion is reported against its energy flag.
        throw UsageError(fmt::format("{}: {}", eq.energy_flag, e.what()));
    }
}

}  // namespace

Subcommand add_params(CLI::App& app) {
    auto flags = std::make_shared<ParamsFlags>();
    CLI::App* sub = app.add_subcommand(
        "params", "Print the spectral parameters and harmonics of one motion as JSON");
    sub->footer(
        "Give the backbone form --sigma S --gamma G --epsilon E (S, G in {-1, 0, 1}) or "
        "the physical form --c4 A --c2 B --energy E. T is the clock of the paper's series "
        "(Omega0 = 2 pi/T); period is the motion's own period: T/2 inside one (+1,-1) well "
        "(regime even_dc, only even harmonics), else T. harmonics is [] where there is no "
        "discrete series (separatrix, equilibrium, unbound).");
    add_equation_flags(*sub, flags->equation, false);
    add_value_flag(*sub, flags->tol, "--tol", "X",
                   "list harmonics down to this size relative to the largest (default 1e-16)");
    return {sub, [flags] { run_params(*flags); }};
}

}  // namespace quartic::cli
