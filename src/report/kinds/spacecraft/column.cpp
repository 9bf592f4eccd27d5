// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/spacecraft/column.hpp"

#include <algorithm>
#include <cmath>

#include "core/spacecraft_setup.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/samples.hpp"
#include "report/json.hpp"
#include "report/kinds/spacecraft/spec.hpp"

namespace quartic::report::detail {

namespace {

// The spectrum at origin + T/2: cos(nΩ0(τ + T/2)) = (-1)^n cos(nΩ0 τ), likewise sin.
void shift_half_period(core::BodySpectrum& s) {
    s.epoch -= s.period / 2;
    for (core::FourierCoefficients& c : s.axes)
        for (int n = 1; n <= c.n_max(); n += 2) {
            c.cos_part[std::size_t(n)] = -c.cos_part[std::size_t(n)];
            c.sin_part[std::size_t(n)] = -c.sin_part[std::size_t(n)];
        }
}

// The normalized form starts its panels at y = (√C1, 0, +√C3): the core's epoch has
// y2 = 0, and y3 changes sign every half period, so the canonical phase is the epoch or
// half a period before it.
void to_canonical_phase(SpacecraftSolution& s) {
    const int minor = s.user_axis[2];
    const double e = s.analytic.epoch;
    const core::Vec3 w = e == 0 ? s.column->omega0 : s.body.omega(e);
    if (s.unit[std::size_t(minor)] * w[std::size_t(minor)] < 0) shift_half_period(s.analytic);
}

}  // namespace

SpacecraftSolution::SpacecraftSolution(const SpacecraftColumn& c)
    : column(&c), body(c.inertia, c.omega0) {}

double SpacecraftSolution::max_error() const {
    double m = 0;
    for (const auto& a : agreement) m = std::max(m, a.max_error);
    return m;
}

double SpacecraftSolution::max_relative() const {
    double m = 0;
    for (const auto& a : agreement) m = std::max(m, a.max_relative);
    return m;
}

SpacecraftSolution solve_column(const SpacecraftColumn& c, const SpacecraftSpec& spec,
                                double significant) {
    SpacecraftSolution s(c);
    for (const core::BodyAxis& a : s.body.axes())
        s.user_axis[std::size_t(a.principal - 1)] = a.axis - 1;
    if (c.normalized) s.unit = core::scaled_rate_factors(c.inertia);
    const int n_max = (spec.fourier_samples - 1) / 2;
    s.analytic = core::analytic_spectrum(c.inertia, c.omega0, n_max);
    if (c.normalized) {
        to_canonical_phase(s);
        s.origin = s.analytic.epoch;
    }
    s.spectrum_origin = s.analytic.epoch;
    const double T = s.body.T();
    s.dt = T / double(spec.rk4_steps);
    s.numerical = core::rk4_spectrum(c.inertia, c.omega0, T, s.spectrum_origin, n_max,
                                     {spec.fourier_samples, spec.rk4_steps});
    for (std::size_t i = 0; i < 3; ++i)
        s.agreement[i] =
            core::compare_spectra(s.analytic.axes[i], s.numerical.spectrum.axes[i], significant);
    return s;
}

TimeSamples time_samples(const SpacecraftSolution& s, const SpacecraftSpec& spec) {
    TimeSamples out;
    const double span = spec.periods * s.body.T();
    out.line_t = core::linear_grid(0, span, spec.samples);
    out.dot_t = core::linear_grid(0, span, spec.markers);
    std::vector<double> tau = merged(out.line_t, out.dot_t), t = tau;
    for (double& v : t) v += s.origin;
    const core::TrajectoryBody rk4 =
        core::rk4_rigid_body(s.column->inertia, s.column->omega0, t, s.dt);
    out.energy_drift = rk4.energy_drift;
    double largest = 0, error = 0;
    for (std::size_t j = 0; j < t.size(); ++j) {
        const core::Vec3 w = s.body.omega(t[j]);
        const bool on_line = std::binary_search(out.line_t.begin(), out.line_t.end(), tau[j]);
        const bool on_dot = std::binary_search(out.dot_t.begin(), out.dot_t.end(), tau[j]);
        for (std::size_t p = 0; p < 3; ++p) {
            const auto u = std::size_t(s.user_axis[p]);
            const double series = s.unit[u] * w[u], numeric = s.unit[u] * rk4.omega[j][u];
            largest = std::max(largest, std::abs(series));
            error = std::max(error, std::abs(series - numeric));
            if (on_line) out.rk4[p].push_back(numeric);
            if (on_dot) out.series[p].push_back(series);
        }
    }
    out.max_error = largest > 0 ? error / largest : error;
    return out;
}

double drawn_weight(const SpacecraftSolution& s, const core::BodySpectrum& spectrum, int p, int n) {
    const auto u = std::size_t(s.user_axis[std::size_t(p - 1)]);
    const core::FourierCoefficients& c = spectrum.axes[u];
    return std::abs(s.unit[u]) * (n == 0 ? 2 * std::abs(c.dc) : c.amplitude(n));
}

double drawn_envelope(const SpacecraftSolution& s, int p, double frequency) {
    const auto u = std::size_t(s.user_axis[std::size_t(p - 1)]);
    return std::abs(s.unit[u]) * core::line_envelope(s.body.axes()[u], frequency);
}

namespace {

// dc, cos[0..n], sin[0..n] (index 0 unused, 0) in units of ω.
Json coefficients_json(const core::FourierCoefficients& c, int n_shown) {
    Json cos = Json::array(), sin = Json::array();
    for (int n = 0; n <= std::min(n_shown, c.n_max()); ++n) {
        cos.push_back(c.cos_part[std::size_t(n)]);
        sin.push_back(c.sin_part[std::size_t(n)]);
    }
    return Json::object({{"dc", c.dc}, {"cos", std::move(cos)}, {"sin", std::move(sin)}});
}

Json agreement_json(const core::SpectrumAgreement& a) {
    return Json::object({{"largest", a.largest},
                         {"max_error", a.max_error},
                         {"worst_error_n", a.worst_error_n},
                         {"max_relative", a.max_relative},
                         {"worst_relative_n", a.worst_relative_n},
                         {"significant_terms", a.significant_terms}});
}

Json axes_json(const SpacecraftSolution& s, int n_shown) {
    Json axes = Json::array();
    for (std::size_t i = 0; i < 3; ++i) {
        const core::BodyAxis& a = s.body.axes()[i];
        axes.push_back(Json::object({
            {"axis", a.axis},
            {"principal", a.principal},
            {"class", a.params.kind.spectral_class},
            {"regime", core::to_string(a.params.kind.regime)},
            {"parity", a.odd_parity ? "odd" : "even"},
            {"dc", a.dc},
            {"harmonics", harmonics_json(a.harmonics)},
            {"analytic", coefficients_json(s.analytic.axes[i], n_shown)},
            {"numerical", coefficients_json(s.numerical.spectrum.axes[i], n_shown)},
            {"agreement", agreement_json(s.agreement[i])},
        }));
    }
    return axes;
}

}  // namespace

Json column_json(const SpacecraftSolution& s, const TimeSamples& t, int n_shown,
                 const SpacecraftSpec& spec, double tolerance) {
    const SpacecraftColumn& c = *s.column;
    const core::TorqueFreeBody& b = s.body;
    const double k =
        c.normalized ? c.k : std::sqrt(std::min(b.C1(), b.C3()) / std::max(b.C1(), b.C3()));
    const bool passed = s.max_error() <= tolerance && s.max_relative() <= spec.relative_tolerance;
    return Json::object({
        {"label", c.label},
        {"form", c.normalized ? "normalized" : "moments and omega"},
        {"units", c.normalized ? "scaled rates y (eq:asym_euler)" : "omega"},
        {"scale", detail::vec_json(s.unit)},
        {"inertia", detail::vec_json(c.inertia)},
        {"omega0", detail::vec_json(c.omega0)},
        {"E", b.E()},
        {"L2", b.L2()},
        {"C1", b.C1()},
        {"C3", b.C3()},
        {"k", k},
        {"T", b.T()},
        {"Omega0", b.Omega0()},
        {"branch", core::to_string(b.branch())},
        {"time_origin", s.origin},
        {"spectrum_origin", s.spectrum_origin},
        {"axes", axes_json(s, n_shown)},
        {"rk4", Json::object({{"dt", s.dt},
                              {"steps_per_period", spec.rk4_steps},
                              {"fourier_samples", spec.fourier_samples},
                              {"energy_drift", s.numerical.energy_drift},
                              {"momentum_drift", s.numerical.momentum_drift}})},
        {"time_max_error", t.max_error},
        {"max_error", s.max_error()},
        {"max_relative", s.max_relative()},
        {"passed", passed},
    });
}

}  // namespace quartic::report::detail
