// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The plane pendulum θ'' + ω0² sin θ = 0, the paper's closing motif, with the quartic's
// three pillars: one clock, parity-selected lines and a continuum at the separatrix
// (docs/design.md §2, "The pendulum"; DLMF §22.5, §22.11, §22.16).
#include <span>
#include <string_view>
#include <vector>

#include <quartic/core/rk4.hpp>
#include <quartic/core/series.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// E = θ'²/2 + ω0² (1 - cos θ): rest at E = 0 (or at the top, θ = π, θ' = 0), libration
// below the separatrix E = 2ω0², rotation above it.
enum class PendulumRegime { rest, libration, separatrix, rotation };
QUARTIC_API std::string_view to_string(PendulumRegime r);

// Every parameter of the motion at energy E. k and k'² = 1 - k² come from the energy's
// distance to the separatrix, never as 1 - k² (docs/design.md §2):
//   libration: k = sin(θmax/2), k² = E/(2ω0²); T = 4K(k)/ω0 = period.
//   rotation: k² = 2ω0²/E; θ' repeats after period = 2K(k)k/ω0; the series clock is
//     T = 2 period = 4K(k)k/ω0, so that the lines are even multiples of Ω0 about the dc
//     2Ω0 (the mean rate), as on the quartic's even_dc branch.
//   separatrix: k = 1, T = period = +inf, Ω0 = 0, K' = π/2, decay = 0.
//   rest: k = 0, T, period, Ω0, K, K' and decay NaN.
// Line n of θ' is 4Ω0 sech(n decay) with decay = πK'/(2K), e^{-decay} the root of the
// nome q = e^{-πK'/K} (DLMF 22.11.2, 22.11.3).
struct PendulumParams {
    double omega0 = 0;
    double energy = 0;
    PendulumRegime regime = PendulumRegime::rest;
    double k = 0, k2 = 0, kp2 = 1;
    double K = 0;          // K(k)
    double K_prime = 0;    // K'(k) = K(k')
    double T = 0;          // the clock of the series
    double period = 0;     // the motion's own period (θ' in rotation)
    double Omega0 = 0;     // 2π/T
    double decay = 0;      // πK'/(2K)
    double root_nome = 0;  // e^{-decay} = sqrt(q), from the small-modulus nome where k² <= k'²
    double theta_max = 0;  // libration: 2 asin k (as 2 atan2(k, k')); π on and above the separatrix
    double rate_dc = 0;    // the constant term of θ': 2Ω0 in rotation, else 0
};

// From ω0 > 0 and E >= 0 (finite); DomainError otherwise.
QUARTIC_API PendulumParams pendulum_params(double omega0, double energy);

// The coefficient of cos(nΩ0 t) in θ' (n >= 1): 4Ω0 sech(n decay) for odd n in
// libration, even n in rotation; 0 for the other parity and without a comb.
QUARTIC_API double pendulum_rate_line(const PendulumParams& p, int n);
// The coefficient of sin(nΩ0 t) in θ (libration, odd n): 4 sech(n decay)/n, the rate's
// line over nΩ0 (DLMF 22.16.9 for am); 0 otherwise.
QUARTIC_API double pendulum_angle_line(const PendulumParams& p, int n);

// The envelope through the lines of θ': 4Ω0 sech(decay ω/Ω0), equal to line n at
// ω = nΩ0 (its DC 2Ω0 in rotation is half of it at ω = 0, as the quartic's dc is half of
// its envelope's); 0 without a comb (rest, separatrix). ω >= 0.
QUARTIC_API double pendulum_line_envelope(const PendulumParams& p, double frequency);

// The series of the canonical motion (θ(0) = 0, θ'(0) >= 0), truncated as the quartic's
// are: lines are kept while a bound on the rest is at least tol times the amplitude
// (θ: θmax; θ' in libration: 2kω0; in rotation its half swing ω0 k/(1 + k')).
// θ' in both regimes, θ in libration only; DomainError for a separatrix or a rest.
QUARTIC_API SpectralSeries pendulum_rate_series(const PendulumParams& p, double tol = 1e-16);
QUARTIC_API SpectralSeries pendulum_angle_series(const PendulumParams& p, double tol = 1e-16);

// The continuum at the separatrix: the Fourier transform of θ' = 2ω0 sech(ω0 t),
// ∫ θ'(t) e^{-iωt} dt = 2π sech(πω/(2ω0)), the 1/cosh kernel. Near the separatrix the
// comb reads it: line n ≈ (2Ω0/π) times the kernel at nΩ0 (lines 2Ω0 apart).
QUARTIC_API double pendulum_continuum_kernel(double omega0, double frequency);

// The exact motion through any state, with its parameters and the shift onto the
// canonical motion: θ(t) = centre + sign · θc(t + shift), θc the canonical motion.
class QUARTIC_API PendulumMotion {
public:
    static PendulumMotion canonical(double omega0, double energy);
    static PendulumMotion from_state(double omega0, double theta0, double dtheta0);

    const PendulumParams& params() const { return p_; }
    double shift() const { return shift_; }
    double centre() const { return centre_; }
    double sign() const { return sign_; }

    double theta(double t) const;  // sin(θ/2) = k sn(ω0 t, k) | θ = 2 am(ω0 t/k, k) | 2 gd(ω0 t)
    double dtheta(double t) const;  // 2kω0 cn | 2(ω0/k) dn | 2ω0 sech(ω0 t)

private:
    PendulumParams p_;
    double shift_ = 0, centre_ = 0, sign_ = 1;
    double rest_ = 0;  // the angle at rest
};

// RK4 of θ'' = -ω0² sin θ from (θ0, θ'0), as rk4_quartic (Trajectory1D: x = θ, v = θ',
// energy_drift = max |E(t) - E(0)|); compensated within 0.1 of the separatrix energy.
QUARTIC_API Trajectory1D rk4_pendulum(double omega0, double theta0, double dtheta0,
                                      std::span<const double> times, double dt);
// The step: 0.0045/ω0 as the quartic's (docs/design.md §2), times k in rotation (the
// motion turns at up to 2ω0/k), shrunk by (δ/0.2)^¼ within
// δ = |E - 2ω0²|/(2ω0²) < 0.2 of the separatrix (δ held at 1e-10 on it).
QUARTIC_API double default_pendulum_step(double omega0, double theta0, double dtheta0);

}  // namespace quartic::core
