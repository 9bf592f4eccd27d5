// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Spectral parameters and Fourier coefficients of the bound motions
// (eq:roots_physical, eq:spectral_scale, eq:spectral_params, eq:spectral_osc).
#include <string_view>
#include <vector>

#include <quartic/core/taxonomy.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// (dx/dt)^2 = A0 (x² - A1)(x² - A2), A0 = -2 c4, A1,2 = (-c2 ± sqrt(c2² + 4 c4 E))/(2 c4)
// (eq:roots_physical). The root of larger magnitude is formed first and the other from
// A1 A2 = -E/c4; A1 - A2 = sqrt(c2² + 4 c4 E)/c4 is kept as computed, never by
// subtracting the roots (docs/design.md §2). Requires c4 != 0 and c2² + 4 c4 E >= 0.
struct Amplitudes {
    double A0 = 0;
    double A1 = 0;
    double A2 = 0;
    double A1_minus_A2 = 0;
};
QUARTIC_API Amplitudes amplitudes(const Quartic& u, double E);

// Every parameter of eq:spectral_scale and eq:spectral_params, in the units of u.
// Values that do not apply to the regime (unbound motion, an equilibrium, T at a
// separatrix) are NaN or +inf; callers print every non-finite value as null:
//   odd, even_dc: all finite (k > 1 on even_dc, k'² < 0 there).
//   separatrix: k = k² = 1, k'² = 0, T = period = +inf, Ω0 = 0, κ = π/2, decay = 0, dc = 0.
//   harmonic (c4 = 0, c2 > 0): A0 = ζ = 0, A1 = E/c2 (squared amplitude), A2 = NaN,
//     Ω_L = Ω0 = sqrt(2 c2), k = 0, k'² = 1, κ = decay = +inf, dc = 0.
//   equilibrium: A0, ζ, and A1, A2 where c4 != 0 (A1 = A2 at a well bottom); dc = the
//     rest position (canonical: the bottom of the right (+1,-1) well, else 0); the
//     rest (Ω_L, k, k², k'², T, period, Ω0, κ, decay) NaN.
//   unbound: A0, ζ, and A1, A2 when c4 != 0 and c2² + 4 c4 E >= 0; the rest NaN.
struct SpectralParams {
    Quartic quartic;
    double energy = 0;
    Classification kind;
    double A0 = 0, A1 = 0, A2 = 0;
    double zeta = 0;     // sqrt|A0|
    double Omega_L = 0;  // class 1: ζ sqrt(A1 - A2); class 2: ζ sqrt(A2)
    double k = 0;        // ζ sqrt(A1)/Ω_L
    double k2 = 0;       // k², from the amplitudes
    double kp2 = 0;      // k'² = 1 - k², from the amplitudes (negative when k > 1)
    double T = 0;        // 4 Re K(k)/Ω_L, the clock of the series; +inf at a separatrix
    double period = 0;   // the motion's own period: T/2 on even_dc (dn repeats after
                         // 2 Re K, eq:jacobi_sols), else T; NaN where T is
    double Omega0 = 0;   // 2π/T; 0 at a separatrix
    double kappa = 0;    // K'(k)
    double decay = 0;    // κ Ω0/Ω_L = π K'/(2 Re K): the exponent per harmonic
    double dc = 0;       // c0/2 = Ω0/ζ on the even_dc branch, else 0
};
QUARTIC_API SpectralParams spectral_params(const Quartic& u, double E);

// The fields that p's regime gives a value (the table above) but that are not finite:
// the parameters of a bound motion that leave the doubles, such as A0 = -2 c4 for |c4|
// above half the largest double. In declaration order; empty for unbound motion.
QUARTIC_API std::vector<std::string_view> overflowing_fields(const SpectralParams& p);

enum class Kind { cos, sin };
struct Harmonic {
    int n = 0;  // n >= 1, multiple of Ω0
    Kind kind = Kind::cos;
    double coefficient = 0;
};

// c_n = 2Ω0/(ζ cosh(κ n Ω0/Ω_L)), s_n = 2Ω0/(ζ sinh(κ n Ω0/Ω_L)), evaluated through
// exp(-x) so nothing overflows; n odd (odd regime) or even (even_dc). The harmonic
// archetype has the single term n = 1. Returns every term whose magnitude is at least
// tol times the largest of |dc| and the terms; empty for a separatrix, equilibrium or
// unbound motion.
// tol must be >= 0 (0: every term until the coefficients underflow).
QUARTIC_API std::vector<Harmonic> harmonics(const SpectralParams& p, double tol = 1e-16);

// The coefficient of cos(nΩ0 t) or sin(nΩ0 t), n >= 1, in the regime of p: c_n, s_n,
// or the single harmonic amplitude; 0 for the harmonics of the other parity and for
// regimes without a series.
QUARTIC_API double harmonic_coefficient(const SpectralParams& p, int n);

// The continuous kernel through the lines of p, eq:spectral_sep's density times the line
// spacing ΔΩ = 2Ω0: 2Ω0/(ζ cosh(κΩ/Ω_L)) (class 1) or 2Ω0/(ζ sinh(κΩ/Ω_L)) (class 2),
// equal to c_n or s_n at Ω = nΩ0. Evaluated through exp(-x) (no overflow); +inf at Ω = 0
// in class 2; 0 for a regime without a comb of lines (separatrix, harmonic, equilibrium,
// unbound).
QUARTIC_API double line_envelope(const SpectralParams& p, double frequency);

// The kind (cos or sin) of p's harmonics: sin for class 2, cos otherwise.
QUARTIC_API Kind harmonic_kind(const SpectralParams& p);

// A bound on the sum of |coefficient| over the harmonics n, n + 2, n + 4, ... of p,
// from 1/cosh(x) <= 2e^{-x} and the geometric decay e^{-2 decay} between them
// (1/sinh(x) <= 2e^{-x}/(1 - e^{-2 decay}) for x >= decay); 0 past the single harmonic.
QUARTIC_API double tail_bound(const SpectralParams& p, int n);

}  // namespace quartic::core
