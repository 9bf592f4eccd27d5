// SPDX-License-Identifier: BSD-3-Clause
#include "core/body_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/detail/bracketed_root.hpp"
#include "core/detail/messages.hpp"

namespace quartic::core {

namespace {

// The body, refusing a motion without a finite period: the spectrum is over one period.
TorqueFreeBody periodic_body(const char* fn, const Vec3& inertia, const Vec3& omega0) {
    TorqueFreeBody body(inertia, omega0);
    if (!std::isfinite(body.T()) || !(body.T() > 0))
        throw detail::domain_error(fn, "needs a periodic motion; the body with omega(0) = (",
                                   omega0[0], ",", omega0[1], ",", omega0[2],
                                   ") has none (the separatrix C1 = C3, or a constant omega)");
    return body;
}

// Euler's equations I ω' = (Iω) × ω: ω_i' = (I_j - I_k)/I_i ω_j ω_k, (i, j, k) cyclic.
Vec3 euler_rate(const Vec3& I, const Vec3& w) {
    return {(I[1] - I[2]) / I[0] * w[1] * w[2], (I[2] - I[0]) / I[1] * w[2] * w[0],
            (I[0] - I[1]) / I[2] * w[0] * w[1]};
}

// The user axis of the intermediate principal moment.
int intermediate_axis(const TorqueFreeBody& body) {
    for (const BodyAxis& a : body.axes())
        if (a.principal == 2) return a.axis - 1;
    return 1;
}

double sign_of(double x) { return x < 0 ? -1.0 : 1.0; }

// The first zero of ω_mid(t) after t = 0, bracketed on a grid of T/128 and refined by
// TOMS 748 (zeros of the class-2 axis are T/2 apart, so one lies in (0, T/2]).
double first_zero(const TorqueFreeBody& body, int mid, double w_mid0) {
    const double step = body.T() / 128;
    auto f = [&](double t) { return body.omega(t)[mid]; };
    double a = 0, fa = w_mid0;
    for (int i = 1; i <= 80; ++i) {
        const double b = step * i, fb = f(b);
        if (fb == 0) return b;
        if ((fa < 0) != (fb < 0)) return detail::bracketed_root(f, a, b, fa, fb);
        a = b;
        fa = fb;
    }
    throw detail::domain_error(
        "quartic::core::spectral_epoch",
        "found no zero of the intermediate-axis rate within 0.62 T; T =", body.T());
}

double epoch_of(const TorqueFreeBody& body, const Vec3& omega0) {
    if (body.symmetric_axis() >= 0) return 0;
    const int mid = intermediate_axis(body);
    return omega0[mid] == 0 ? 0.0 : first_zero(body, mid, omega0[mid]);
}

BodySpectrum empty_spectrum(double period, double epoch, int n_max) {
    BodySpectrum s;
    s.period = period;
    s.epoch = epoch;
    for (FourierCoefficients& c : s.axes) c = FourierCoefficients::zeros(period, n_max);
    return s;
}

// Symmetric top: ω_a = ω_a(0) cos Ωt + ω_b(0) sin Ωt, ω_b = ω_b(0) cos Ωt - ω_a(0) sin Ωt
// (a = s + 1, b = s + 2 cyclic, Ω the signed precession rate), ω_s constant.
void symmetric_spectrum(BodySpectrum& s, const TorqueFreeBody& body, const Vec3& w0) {
    const int sym = body.symmetric_axis(), a = (sym + 1) % 3, b = (sym + 2) % 3;
    const double turn = sign_of(body.precession_rate());
    s.axes[sym].dc = w0[sym];
    if (s.axes[a].n_max() < 1) return;
    s.axes[a].cos_part[1] = w0[a];
    s.axes[a].sin_part[1] = turn * w0[b];
    s.axes[b].cos_part[1] = w0[b];
    s.axes[b].sin_part[1] = -turn * w0[a];
}

// The BodyAxis terms with the signs of the state (w, dw) at the epoch.
void asymmetric_spectrum(BodySpectrum& s, const TorqueFreeBody& body, const Vec3& w,
                         const Vec3& dw) {
    for (int i = 0; i < 3; ++i) {
        const BodyAxis& ax = body.axes()[i];
        const bool sine = ax.principal == 2;
        const double sign = sine ? sign_of(dw[i]) : sign_of(w[i]);
        FourierCoefficients& c = s.axes[i];
        c.dc = sign * std::abs(ax.dc);
        std::vector<double>& part = sine ? c.sin_part : c.cos_part;
        for (const Harmonic& h : ax.harmonics)
            if (h.n <= c.n_max()) part[h.n] = sign * std::abs(h.coefficient);
    }
}

}  // namespace

double spectral_epoch(const Vec3& inertia, const Vec3& omega0) {
    return epoch_of(periodic_body("quartic::core::spectral_epoch", inertia, omega0), omega0);
}

BodySpectrum analytic_spectrum(const Vec3& inertia, const Vec3& omega0, int n_max) {
    const TorqueFreeBody body = periodic_body("quartic::core::analytic_spectrum", inertia, omega0);
    const double epoch = epoch_of(body, omega0);
    BodySpectrum s = empty_spectrum(body.T(), epoch, std::max(n_max, 0));
    if (body.symmetric_axis() >= 0) {
        symmetric_spectrum(s, body, omega0);
        return s;
    }
    const Vec3 w = epoch == 0 ? omega0 : body.omega(epoch);
    asymmetric_spectrum(s, body, w, euler_rate(inertia, w));
    return s;
}

NumericalSpectrum rk4_spectrum(const Vec3& inertia, const Vec3& omega0, double period, double epoch,
                               int n_max, const RK4SpectrumOptions& options) {
    if (options.steps_per_period < 1)
        throw detail::domain_error("quartic::core::rk4_spectrum",
                                   "needs at least one RK4 step per period; got",
                                   static_cast<double>(options.steps_per_period));
    const std::vector<double> t = periodic_grid(period, options.samples, epoch);
    NumericalSpectrum out;
    out.dt = period / static_cast<double>(options.steps_per_period);
    const TrajectoryBody traj = rk4_rigid_body(inertia, omega0, t, out.dt);
    out.energy_drift = traj.energy_drift;
    out.momentum_drift = traj.momentum_drift;
    out.spectrum.period = period;
    out.spectrum.epoch = epoch;
    std::vector<double> f(t.size());
    for (int i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < t.size(); ++j) f[j] = traj.omega[j][i];
        out.spectrum.axes[i] = fourier_fit(f, period, n_max);
    }
    return out;
}

double SpectrumCheck::max_error() const {
    double m = 0;
    for (const SpectrumAgreement& a : agreement) m = std::max(m, a.max_error);
    return m;
}

double SpectrumCheck::max_relative() const {
    double m = 0;
    for (const SpectrumAgreement& a : agreement) m = std::max(m, a.max_relative);
    return m;
}

SpectrumCheck check_body_spectrum(const Vec3& inertia, const Vec3& omega0,
                                  const RK4SpectrumOptions& options, double significant,
                                  int n_max) {
    const int n = n_max < 0 ? (options.samples - 1) / 2 : n_max;
    SpectrumCheck c;
    c.analytic = analytic_spectrum(inertia, omega0, n);
    c.numerical = rk4_spectrum(inertia, omega0, c.analytic.period, c.analytic.epoch, n, options);
    for (int i = 0; i < 3; ++i)
        c.agreement[i] =
            compare_spectra(c.analytic.axes[i], c.numerical.spectrum.axes[i], significant);
    return c;
}

double line_envelope(const BodyAxis& axis, double frequency) {
    if (axis.scale == 0) return 0;
    return line_envelope(axis.params, frequency) / std::abs(axis.scale);
}

}  // namespace quartic::core
