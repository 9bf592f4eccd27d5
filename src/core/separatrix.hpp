// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The two separatrices as the continuum limit of the series (eq:spectral_sep,
// eq:proof_sep_transform): (+1,-1) at E = 0, x = sqrt(A1) sech(Ω_L t); (-1,+1) at
// E = c2²/(4|c4|), x = sqrt(A1) tanh(Ω_L t) (DLMF 22.5(ii)). κ = π/2 there.
#include <memory>

#include <quartic/core/spectral.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// The closed form. p must be a separatrix (p.kind.regime == Regime::separatrix).
QUARTIC_API double separatrix_closed_form(const SpectralParams& p, double t);
QUARTIC_API double separatrix_closed_form_derivative(const SpectralParams& p, double t);

// The continuum density of eq:spectral_sep at frequency Ω >= 0: C(Ω) = 1/(ζ cosh(κΩ/Ω_L))
// (class 1, (+1,-1)) or S(Ω) = 1/(ζ sinh(κΩ/Ω_L)) (class 2, (-1,+1); +inf at Ω = 0),
// through e^{-x} so that neither overflows. p must be a separatrix.
QUARTIC_API double continuum_density(const SpectralParams& p, double frequency);

// x(t) = ∫0^∞ C(Ω) cos(Ωt) dΩ  or  ∫0^∞ S(Ω) sin(Ωt) dΩ, with C = 1/(ζ cosh(κΩ/Ω_L)),
// S = 1/(ζ sinh(κΩ/Ω_L)) (eq:spectral_sep), by Boost's Ooura Fourier quadrature.
// Holds its own integrator, whose integrate() mutates state: one object per thread.
class QUARTIC_API ContinuumIntegral {
public:
    explicit ContinuumIntegral(const SpectralParams& p);
    ~ContinuumIntegral();
    ContinuumIntegral(ContinuumIntegral&&) noexcept;
    ContinuumIntegral& operator=(ContinuumIntegral&&) noexcept;

    double value(double t);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace quartic::core
