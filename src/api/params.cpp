// SPDX-License-Identifier: BSD-3-Clause
// params: the spectral parameters of one motion as a JSON object (eq:spectral_scale,
// eq:spectral_params, eq:spectral_osc).
#include <cmath>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "api/commands.hpp"
#include "core/error.hpp"
#include "core/spectral.hpp"
#include "core/wick.hpp"

namespace quartic::api {

namespace {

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

}  // namespace

report::Json params(const ParamsArgs& a) {
    const Equation eq = read_equation(a.equation);
    const double tol = read_tol(a.tol);
    try {
        const core::SpectralParams p = core::spectral_params(eq.u, *eq.energy);
        const auto terms = core::harmonics(p, tol);
        refuse_overflow(eq, p, printed_overflows(p, terms));
        return report::spectral_params_json(p, terms, true);
    } catch (const core::DomainError& e) {
        // What the core refuses about the motion is reported against its energy.
        throw UsageError(fmt::format("{}: {}", eq.energy_name, e.what()));
    }
}

}  // namespace quartic::api
