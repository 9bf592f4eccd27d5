// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Wick rotation t → iτ of every bound motion (Discussion; docs/design.md §2, "Wick
// rotation to imaginary time"): the imaginary-time image of the canonical motion, its
// own equation, its closed form, its blow-up time τ* = κ/Ω_L, and an RK4 reference of
// the image equation followed up to its escape.
//
//   const auto u = core::backbone_quartic({1, -1});
//   const core::WickImage w = core::wick_image(u, -0.2);   // trapped (+1,-1), k > 1
//   w.branch;          // bounce: Q(τ) = q(iτ) = sqrt(A1) dc(kΩ_L τ, k1'), k1 = 1/k
//   w.image;           // (-1, +1): c4 = +1/2 → -1/2, c2 = -1 → +1, at energy +0.2
//   w.tau_star;        // K(sqrt(1 - 1/k²))/(k Ω_L) = κ/Ω_L
//   w.value(0.5 * w.tau_star);
//   const auto rk4 = core::rk4_wick_image(w, times);       // RK4 to |Q| > 1e8
//   rk4.escape_time;   // ≈ τ*
#include <optional>
#include <span>
#include <vector>

#include <quartic/core/spectral.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// Even branches (cn, dn, cos) continue to a real Q(τ) = q(iτ): a bounce (starting at
// rest at a turning point). Odd branches (sn, sin) continue to an imaginary q(iτ);
// P(τ) = -i q(iτ) is a transit (through the origin with the real-time speed).
enum class WickBranch { bounce, transit };

// The blow-up time κ/Ω_L of the imaginary-time image of the motion p describes: finite
// for the odd and even_dc regimes and at a separatrix (κ = π/2: √2 sech → √2 sec), +inf
// for the harmonic archetype, NaN for an equilibrium or unbound motion.
QUARTIC_API double tau_star(const SpectralParams& p);

struct QUARTIC_API WickImage {
    SpectralParams real;  // the real-time motion (canonical initial condition)
    WickBranch branch = WickBranch::bounce;
    // The image's own equation (dQ/dτ)² = 2E' - 2U'(Q): bounce U'(Q) = -U(Q) at E' = -E,
    // i.e. (c4, c2) → (-c4, -c2), backbone (σ, γ) → (-σ, -γ); transit U'(P) = c4 P⁴ - c2 P²
    // at E' = +E, (σ, γ) → (σ, -γ). For σ = 0 both are (0, -1).
    Quartic image;
    double image_energy = 0;
    double q0 = 0, v0 = 0;  // the image's state at τ = 0: (sqrt A1, 0) or (0, sqrt(2E))
    // The blow-up time κ/Ω_L (DLMF 22.6.12-14 put every image's pole at Ω_L τ = K'(k); on
    // the k > 1 branch kΩ_L τ* = K(k1')); +inf for the harmonic archetype.
    double tau_star = 0;

    // The closed form at τ (either sign: even in τ for a bounce, odd for a transit):
    //   class 1, k < 1:  sqrt(A1) nc(Ω_L τ, k')
    //   class 1, k > 1:  sqrt(A1) dc(kΩ_L τ, k1'), k1 = 1/k, k1' = sqrt(1 - 1/k²)
    //   class 2:         sqrt(A1) sc(Ω_L τ, k')
    //   harmonic:        a cosh(Ω0 τ) (bounce), a sinh(Ω0 τ) (transit), a = sqrt(E/c2)
    // through Boost's jacobi_elliptic (promote_double<false>; dn as sqrt(k1² + k1'² cn²),
    // Boost 1.74's dn being wrong near odd multiples of K). NaN for |τ| >= τ* (past the pole).
    double value(double tau) const;
    // dQ/dτ of the closed form (NaN past the pole).
    double derivative(double tau) const;
};

// The image of the canonical motion of U at energy E. Every bound periodic regime (odd,
// even_dc, harmonic) is accepted; the harmonic archetype gives the image of its cosine
// (bounce) by default and that of its sine with `branch` = transit. Throws DomainError for
// a separatrix, an equilibrium or unbound motion, and for a transit asked of a class 1
// motion or a bounce of a class 2 one (their canonical phases have the other parity).
QUARTIC_API WickImage wick_image(const Quartic& u, double E, std::optional<WickBranch> branch = {});

// The image archetype's sign pair: (-σ, -γ) for a bounce, (σ, -γ) for a transit.
QUARTIC_API Archetype image_archetype(Archetype real, WickBranch branch);

struct WickTrajectory {
    std::vector<double> t, q, v;     // at the requested times before the escape, in their order
    std::vector<std::size_t> index;  // index[i]: the position in `times` of sample i
    // The first |τ| (forward) at which |Q| reaches escape_level, located between steps
    // by the linear interpolation of 1/Q (exact at a simple pole); +inf if never reached
    // before max_tau.
    double escape_time = 0;
    double escape_level = 0;
    std::size_t steps = 0;  // forward steps to the escape
    // max |E(τ) - E(0)| / (v²/2 + |U'(Q)|) over the samples: relative, as E's two terms
    // grow like Q⁴ near the pole.
    double energy_drift = 0;
    double step_factor = 0;
};

// RK4 (Boost.Odeint runge_kutta4) on the image equation Q'' = -dU'/dQ from (q0, v0),
// with the step h = step_factor/sqrt(12|c4'| Q² + 2|c2'|) that follows the local time
// scale (near the pole Q ≈ 1/(ζ(τ* - τ)) it shrinks like τ* - τ, so the relative error
// per step stays put). Samples at `times` (either sign; negative times integrate
// backwards) by a partial step branched off the trajectory; times past the escape are
// dropped. Forward, the integration continues to the escape (|Q| >= escape_level); more
// than 1e8 steps is a DomainError. Measured (tests/core/test_wick.cpp, every regime at
// three energies): within 6e-12 relative of the closed form up to 0.9 τ* with the default
// step factor, and the escape time at |Q| = 1e8 within 2.9e-8 relative of τ*.
QUARTIC_API WickTrajectory rk4_wick_image(const WickImage& w, std::span<const double> times,
                                          double escape_level = 1e8, double step_factor = 2e-3);

// The decay rate per unit n of the real-time coefficients, read off them: -Δ ln|c_n| / Δn
// between the first and last harmonic of the series (core::harmonics, above `floor` of
// the largest term) where the second exponential of cosh(nd) or sinh(nd) is below
// `second` of the first (e^{-2nd} < second, d estimated from the last two harmonics).
// When fewer than two harmonics qualify, the first two of the series are used (strict =
// false). By eq:spectral_osc the rate is d = κΩ0/Ω_L = Ω0 τ*. rate is NaN for a single line.
struct DecayReading {
    double rate = 0;
    int n_first = 0, n_last = 0;
    int harmonics_used = 0;
    bool strict = true;
};
QUARTIC_API DecayReading spectral_decay_rate(const SpectralParams& p, double floor = 1e-14,
                                             double second = 1e-8);

}  // namespace quartic::core
