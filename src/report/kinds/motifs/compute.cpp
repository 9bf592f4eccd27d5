// SPDX-License-Identifier: BSD-3-Clause
// kind: motifs, the numbers (docs/design.md §2, "Two motifs"): for each energy the exact
// series (the pendulum's θ' from its nome expansion, the quartic's q of eq:spectral_osc)
// against RK4, its lines and envelope in ω/Ω_L, and the kernels at the separatrices
// (eq:spectral_sep; the pendulum's F(ω) = 2π sech(πω/(2ω0))). Drawn by figure.cpp.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "core/motion.hpp"
#include "core/pendulum.hpp"
#include "core/rk4.hpp"
#include "core/separatrix.hpp"
#include "core/series.hpp"
#include "core/taxonomy.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/rk4_check.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/motifs/spec.hpp"

namespace quartic::report {
namespace {

using detail::number_text;

const core::Archetype double_well{1, -1};

// The lines in ω/Ω_L with the DC as the line n = 0 of weight 2 dc (on the envelope, as
// c0/2 = dc), the envelope through them, and each over the kernel's scale.
template <class Envelope>
void spectrum_of(MotifCase& c, const MotifsSpec& spec, double kernel_scale, Envelope envelope) {
    if (c.dc != 0) {
        c.line_u.push_back(0);
        c.line_w.push_back(2 * std::abs(c.dc));
    }
    for (const core::Harmonic& h : c.lines) {
        c.line_u.push_back(h.n * c.Omega0 / c.Omega_L);
        c.line_w.push_back(std::abs(h.coefficient));
    }
    for (const double w : c.line_w) c.reading_w.push_back(w / kernel_scale);
    c.envelope_u = core::linear_grid(0, spec.frequency_max, spec.kernel_samples);
    for (const double u : c.envelope_u) c.envelope_w.push_back(envelope(u * c.Omega_L));
}

// The motion over the window in Ω_L t and RK4 at the merged line and marker times.
struct Sampled {
    std::vector<double> line_t, marker_t, all_t;
};
Sampled times_of(const MotifsSpec& spec, double omega_l) {
    Sampled s;
    s.line_t = core::linear_grid(0, spec.window / omega_l, spec.samples);
    s.marker_t = core::linear_grid(0, spec.window / omega_l, spec.markers);
    s.all_t = detail::merged(s.line_t, s.marker_t);
    return s;
}

std::vector<double> scaled(std::vector<double> v, double by) {
    for (double& x : v) x *= by;
    return v;
}

// θ'/ω0 from the series against RK4 of θ'' = −ω0² sin θ from the canonical (0, θ'(0)).
void pendulum_motion(MotifCase& c, const MotifsSpec& spec, const core::SpectralSeries& series,
                     double dtheta0) {
    const double w0 = spec.omega0;
    const Sampled s = times_of(spec, w0);
    c.dt = spec.dt.value_or(core::default_pendulum_step(w0, 0, dtheta0));
    const core::Trajectory1D rk4 = core::rk4_pendulum(w0, 0, dtheta0, s.all_t, c.dt);
    std::vector<double> exact(s.all_t.size());
    series.values(s.all_t, exact);  // the series is θ' itself
    for (std::size_t i = 0; i < s.all_t.size(); ++i)
        c.max_error = std::max(c.max_error, std::abs(exact[i] - rk4.v[i]) / w0);
    c.rk4_samples = s.all_t.size();
    c.energy_drift = rk4.energy_drift;
    c.t = scaled(s.line_t, w0);
    c.q =
        scaled(detail::sampled(s.line_t, [&series](double t) { return series.value(t); }), 1 / w0);
    for (const double t : s.marker_t) {
        const auto i =
            std::size_t(std::lower_bound(s.all_t.begin(), s.all_t.end(), t) - s.all_t.begin());
        c.rk4_t.push_back(t * w0);
        c.rk4_q.push_back(rk4.v[i] / w0);
    }
}

MotifCase pendulum_case(const MotifsSpec& spec, double e) {
    const double w0 = spec.omega0;
    const core::PendulumParams p = core::pendulum_params(w0, 2 * w0 * w0 * e);
    MotifCase c;
    c.motif = Motif::pendulum;
    c.name = "pendulum, e = " + number_text(e);
    c.regime = std::string(core::to_string(p.regime));
    c.dc_even = p.regime == core::PendulumRegime::rotation;
    c.energy = e;
    c.T = p.T;
    c.Omega0 = p.Omega0;
    c.k = p.k;
    c.Omega_L = w0;
    c.decay = p.decay;
    c.dc = p.rate_dc;
    c.amplitude = c.dc_even ? 2 / p.k : 2 * p.k;  // max θ'/ω0: 2/k (dn), 2k (cn)
    const core::SpectralSeries series = core::pendulum_rate_series(p);
    c.lines = series.terms();
    pendulum_motion(c, spec, series, core::PendulumMotion::canonical(w0, p.energy).dtheta(0));
    spectrum_of(c, spec, 4 * p.Omega0,
                [&p](double w) { return core::pendulum_line_envelope(p, w); });
    return c;
}

MotifCase quartic_case(const MotifsSpec& spec, double eps) {
    const core::Quartic u = core::backbone_quartic(double_well);
    const core::Motion m = core::Motion::canonical(u, eps);
    const core::SpectralParams& p = m.params();
    MotifCase c;
    c.motif = Motif::quartic;
    c.name = detail::archetype_text(double_well) + ", ε = " + number_text(eps);
    c.regime = std::string(core::to_string(p.kind.regime));
    c.dc_even = p.dc != 0;
    c.energy = eps;
    c.T = p.T;
    c.Omega0 = p.Omega0;
    c.k = p.k;
    c.Omega_L = p.Omega_L;
    c.decay = p.decay;
    c.dc = p.dc;
    c.amplitude = m.extent();
    c.lines = m.series()->terms();
    const Sampled s = times_of(spec, p.Omega_L);
    const double x0 = m.position(0), v0 = m.velocity(0);
    c.dt = spec.dt.value_or(core::default_rk4_step(u, x0, v0));
    const auto position = [&m](double t) { return m.position(t); };
    const detail::Comparison cmp = detail::compare_with_rk4(u, x0, v0, s.all_t, c.dt, position);
    c.max_error = cmp.max_error;
    c.rk4_samples = cmp.t.size();
    c.energy_drift = cmp.rk4.energy_drift;
    c.t = scaled(s.line_t, p.Omega_L);
    c.q = detail::sampled(s.line_t, position);
    const detail::Samples rk4 = detail::rk4_at(cmp, s.marker_t);
    c.rk4_t = scaled(rk4.t, p.Omega_L);
    c.rk4_q = rk4.x;
    spectrum_of(c, spec, 2 * p.Omega0 / p.zeta,
                [&p](double w) { return core::line_envelope(p, w); });
    return c;
}

// ζ C(u Ω_L) at a separatrix of the backbone archetype a (eq:spectral_sep).
std::vector<double> quartic_kernel(core::Archetype a, const std::vector<double>& u) {
    const core::Quartic q = core::backbone_quartic(a);
    const core::SpectralParams p = core::spectral_params(q, core::separatrix_energy(q));
    return detail::sampled(
        u, [&p](double x) { return p.zeta * core::continuum_density(p, x * p.Omega_L); });
}

MotifsKernels kernels_of(const MotifsSpec& spec) {
    MotifsKernels k;
    k.u = core::linear_grid(0, spec.frequency_max, spec.kernel_samples);
    const double w0 = spec.omega0;
    k.pendulum = detail::sampled(k.u, [w0](double x) {
        return core::pendulum_continuum_kernel(w0, x * w0) / (2 * std::numbers::pi);
    });
    k.quartic_cosh = quartic_kernel(double_well, k.u);
    k.quartic_sinh = quartic_kernel({-1, 1}, k.u);
    return k;
}

Json lines_json(const MotifCase& c, int count) {
    Json lines = Json::array();
    for (std::size_t i = 0; i < c.lines.size() && int(i) < count; ++i)
        lines.push_back(Json::object({{"n", c.lines[i].n},
                                      {"frequency", c.lines[i].n * c.Omega0},
                                      {"coefficient", c.lines[i].coefficient}}));
    return lines;
}

Json case_json(const MotifCase& c, const MotifsSpec& spec, double tolerance) {
    return Json::object({{"case", c.name},
                         {"regime", c.regime},
                         {"parity", c.dc_even ? "dc_even" : "odd"},
                         {c.motif == Motif::pendulum ? "e" : "epsilon", c.energy},
                         {"T", c.T},
                         {"Omega0", c.Omega0},
                         {"k", c.k},
                         {"Omega_L", c.Omega_L},
                         {"decay", c.decay},
                         {"dc", c.dc},
                         {"harmonics_used", c.lines.size()},
                         {"harmonics", lines_json(c, spec.harmonics)},
                         {"dt", c.dt},
                         {"rk4_samples", c.rk4_samples},
                         {"max_error", c.max_error},
                         {"energy_drift", c.energy_drift},
                         {"passed", c.max_error <= tolerance}});
}

}  // namespace

MotifsResult compute(const Experiment&, const MotifsSpec& spec) {
    MotifsResult r;
    for (const double e : {spec.pendulum_inside, spec.pendulum_near, spec.pendulum_across})
        r.rows[0].push_back(pendulum_case(spec, e));
    for (const double eps : {spec.quartic_inside, spec.quartic_near, spec.quartic_across})
        r.rows[1].push_back(quartic_case(spec, eps));
    r.kernels = kernels_of(spec);
    return r;
}

Json figure_data(const Experiment& e, const MotifsSpec& spec, const MotifsResult& r) {
    Json rows = Json::array();
    for (const auto& row : r.rows) {
        Json cases = Json::array();
        for (const MotifCase& c : row) cases.push_back(case_json(c, spec, e.figure.tolerance));
        rows.push_back(
            Json::object({{"motif", row.front().motif == Motif::pendulum ? "pendulum" : "quartic"},
                          {"variable", row.front().motif == Motif::pendulum ? "dtheta" : "q"},
                          {"cases", std::move(cases)}}));
    }
    const MotifsKernels& k = r.kernels;
    using detail::numbers_json;
    Json kernels = Json::object({{"u", numbers_json(k.u)},
                                 {"pendulum", numbers_json(k.pendulum)},
                                 {"quartic_cosh", numbers_json(k.quartic_cosh)},
                                 {"quartic_sinh", numbers_json(k.quartic_sinh)}});
    return Json::object({{"omega0", spec.omega0},
                         {"window", spec.window},
                         {"frequency_max", spec.frequency_max},
                         {"samples", spec.samples},
                         {"markers", spec.markers},
                         {"tolerance", e.figure.tolerance},
                         {"rows", std::move(rows)},
                         {"kernels", std::move(kernels)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const MotifsSpec&, const MotifsResult& r) {
    std::vector<Metric> metrics;
    for (const auto& row : r.rows)
        for (const MotifCase& c : row)
            metrics.push_back(
                {c.name + (c.motif == Motif::pendulum ? ": θ'/ω0 series − RK4" : ": series − RK4"),
                 c.max_error, e.figure.tolerance, c.energy_drift});
    return metrics;
}

}  // namespace quartic::report
