// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's normalized spacecraft (Fig. 2, sec:spacecraft): a body whose scaled rates
// (eq:asym_euler) start at y(0) = (√C1, 0, √C3) with C1 > C3, C3 chosen so that the
// clock eq:Dzhanibekov_period has a prescribed period, T = 4K(k)/√C1 with k² = C3/C1.
// With C1 = 1 this is y(0) = (1, 0, k), 4K(k) = T.
//
//   const NormalizedBody b = normalized_body(1.0, 32.0);  // k = 0.99999909971...
//   TorqueFreeBody body(b.inertia, b.omega0);
#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// Moments whose scalings (eq:asym_euler) are exact in binary: y = (ω1, -ω2/2, ω3/2), and
// whose Euler coefficients (I2-I3)/I1, (I3-I1)/I2, (I1-I2)/I3 = 1/4, -1, 1 are exact too,
// so that y(0) is an exact double state and RK4 integrates the body exactly as given.
inline constexpr Vec3 normalized_moments{8, 5, 3};

// Where on the orbit the body starts.
enum class StartPhase {
    paper,    // y(0) = (√C1, 0, √C3): ω2 = 0, the canonical phase of all three axes
    plateau,  // y(0) = (√(C1-C3), √C3, 0): the middle of the intermediate-axis plateau
};

struct NormalizedBody {
    double C1 = 0, C3 = 0;  // C3 = C1 k² (rounded); the gap is kp2
    double k = 0;           // sqrt(C3/C1), rounded once from k'²
    double kp2 = 0;         // k'² = 1 - C3/C1 = (C1 - C3)/C1, from the root finder
    double T = 0;           // the period asked for
    Vec3 inertia{};         // I1 > I2 > I3
    Vec3 y0{};              // the scaled rates at t = 0
    Vec3 omega0{};          // ω(0) = y(0) / scalings
};

// k'² = 1 - C3/C1 with 4K(k)/√C1 = T, K(k) = R_F(0, k'², 1) (DLMF 19.25.1), found by
// Boost's TOMS 748 on k'² ∈ (0, 1) to full relative precision. The shortest period of
// the family is 2π/√C1 (C3 -> 0); throws DomainError for T <= 2π/√C1, C1 <= 0 or
// non-finite input.
QUARTIC_API double dzhanibekov_gap(double C1, double T);

// The body of period T (C3 < C1) with the moments given (sorted I1 > I2 > I3, all
// distinct; DomainError otherwise), started at `phase`.
QUARTIC_API NormalizedBody normalized_body(double C1, double T,
                                           const Vec3& moments = normalized_moments,
                                           StartPhase phase = StartPhase::paper);

// The same for a given distance to the separatrix δ = 1 - C3/C1 = k'² ∈ (0, 1); T follows
// from eq:Dzhanibekov_period.
QUARTIC_API NormalizedBody normalized_body_at_gap(double C1, double kp2,
                                                  const Vec3& moments = normalized_moments,
                                                  StartPhase phase = StartPhase::paper);

// The scalings s of eq:asym_euler (y = s ω) for sorted moments I1 > I2 > I3.
QUARTIC_API Vec3 scaled_rate_factors(const Vec3& moments);

}  // namespace quartic::core
