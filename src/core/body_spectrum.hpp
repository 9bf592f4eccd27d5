// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The spectrum of a torque-free body, axis by axis, two ways: the paper's coefficients
// (eq:spectral_osc for the three axis quartics of eq:proof_space_class, through
// TorqueFreeBody) placed at one time origin, and the Fourier projection of an RK4
// trajectory over one period from the same origin (spectrum_fit.hpp).
//
//   const SpectrumCheck c = check_body_spectrum({8, 5, 3}, {1, 0, 1.6048});
//   c.max_error();     // max over axes and harmonics of |analytic - RK4| / largest
//   c.analytic.axes[1].sin_part[1];  // s_1 of the intermediate axis, in units of ω
#include <array>

#include <quartic/core/rigid_body.hpp>
#include <quartic/core/spectrum_fit.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// Coefficients per axis (the user's order), in units of ω, as functions of the time
// τ = t - epoch since the epoch.
struct BodySpectrum {
    double epoch = 0;
    double period = 0;
    std::array<FourierCoefficients, 3> axes;
};

// The epoch: a time at which ω has no component on the intermediate principal axis.
// There every axis sits at the canonical phase of its series (class 1 at an extreme,
// class 2 at a zero, eq:proof_space_class), so the coefficients need no phase. It is 0
// when ω(0) already has that form (the paper's y(0) = (1, 0, k)), otherwise the first
// zero of the analytic ω_mid(t) in (0, T/2]. A symmetric top has epoch 0. Throws
// DomainError for a motion without a finite period (separatrix, constant ω).
QUARTIC_API double spectral_epoch(const Vec3& inertia, const Vec3& omega0);

// The analytic coefficients up to n_max: the BodyAxis terms (dc, c_n or s_n) with the
// signs of the state at the epoch (a cosine axis takes the sign of ω there, the sine
// axis that of dω/dt). Symmetric top: the pair rotates rigidly at the precession rate,
// ω_a = ω_a(0) cos Ωt + ω_b(0) sin Ωt, from t = 0.
QUARTIC_API BodySpectrum analytic_spectrum(const Vec3& inertia, const Vec3& omega0, int n_max);

struct RK4SpectrumOptions {
    int samples = 512;              // N, grid points per period
    long steps_per_period = 32768;  // RK4 step dt = T / steps_per_period
};

struct NumericalSpectrum {
    BodySpectrum spectrum;
    double dt = 0;
    double energy_drift = 0;  // as rk4_rigid_body reports them, over the samples
    double momentum_drift = 0;
};

// fourier_fit of rk4_rigid_body(inertia, omega0) sampled at epoch + j·period/N,
// j = 0 .. N-1 (one period), per axis. n_max < N/2.
QUARTIC_API NumericalSpectrum rk4_spectrum(const Vec3& inertia, const Vec3& omega0, double period,
                                           double epoch, int n_max,
                                           const RK4SpectrumOptions& options = {});

// Both, with the body's own period and epoch, and their agreement per axis
// (compare_spectra with the analytic spectrum as the reference). n_max < 0: N/2 - 1.
struct QUARTIC_API SpectrumCheck {
    BodySpectrum analytic;
    NumericalSpectrum numerical;
    std::array<SpectrumAgreement, 3> agreement;
    double max_error() const;     // the worst axis
    double max_relative() const;  // the worst axis
};
QUARTIC_API SpectrumCheck check_body_spectrum(const Vec3& inertia, const Vec3& omega0,
                                              const RK4SpectrumOptions& options = {},
                                              double significant = 1e-6, int n_max = -1);

// The continuous kernel through an axis's lines, eq:spectral_sep's density times the
// line spacing ΔΩ = 2Ω0: 2Ω0/(ζ cosh(κΩ/Ω_L)) (class 1) or 2Ω0/(ζ sinh(κΩ/Ω_L))
// (class 2), in units of ω, equal to |c_n| or |s_n| at Ω = nΩ0. Evaluated through
// exp(-x) (no overflow); +inf at Ω = 0 on a class-2 axis; 0 for an axis without such a
// series (symmetric top, a constant component).
QUARTIC_API double line_envelope(const BodyAxis& axis, double frequency);

}  // namespace quartic::core
