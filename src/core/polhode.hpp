// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Polhodes: the path of the angular momentum L(t) in the body frame of a torque-free body
// (Landau & Lifshitz, Mechanics §37, Fig. 50). L is fixed in space, so in the body frame
// it stays on the sphere L1² + L2² + L3² = L² and on the energy ellipsoid
// L1²/I1 + L2²/I2 + L3²/I3 = 2E; each polhode is their intersection. Here it is traced
// from the spectral ω(t) of TorqueFreeBody (eq:proof_space_class) over one period
// (eq:Dzhanibekov_period), as L_i = I_i ω_i, scaled to |L| = 1. A curve circles the axis
// whose component carries the DC term (even_dc, k > 1): axis 1 when C1 > C3, axis 3 when
// C3 > C1 (eq:C1C3). The separatrix E = L²/(2 I2) is two great circles through ±axis 2,
// drawn from the closed form sech/tanh (eq:proof_sep_transform).
//
//   const Polhode p = polhode_at({8, 5, 3}, -0.1, 400);  // below the separatrix: axis 1
//   p.dc_axis == 1; p.L.front() == p.L.back() (to 1e-12)
#include <array>
#include <vector>

#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// The signed distance of an energy from the separatrix, δ = 2 I2 E / L² - 1 (moments
// sorted I1 > I2 > I3): δ ∈ (I2/I1 - 1, I2/I3 - 1), negative below the separatrix (circles
// about axis 1), positive above it (circles about axis 3).
struct PolhodeRange {
    double lo = 0, hi = 0;  // I2/I1 - 1, I2/I3 - 1
};
// Throws DomainError unless I1 > I2 > I3 > 0, all finite.
QUARTIC_API PolhodeRange polhode_range(const Vec3& inertia);

struct Polhode {
    double delta = 0;   // 2 I2 E / L² - 1
    double energy = 0;  // E for |L| = 1: (1 + δ)/(2 I2)
    Branch branch = Branch::separatrix;
    int dc_axis = 0;        // 1 or 3 (principal): the axis the curve circles; 0 on the separatrix
    int dc_sign = 0;        // the sign of L along that axis
    double C1 = 0, C3 = 0;  // eq:C1C3 for |L| = 1
    double T = 0;           // the period of the body with |L| = 1 (eq:Dzhanibekov_period); +inf
    std::vector<double> t;  // times of the points, 0 .. T (empty on the separatrix)
    std::vector<Vec3> L;    // L(t)/|L| in the principal frame; the last point at t = T
    double sphere_deviation = 0;     // max | |L|² - 1 |
    double ellipsoid_deviation = 0;  // max | Σ L_i²/I_i - 2E | / 2E
    double closure = 0;              // |L(T) - L(0)| (0 on the separatrix, whose ends are ±axis 2)
};

// The polhode of the body (moments sorted I1 > I2 > I3, ω(0) off the separatrix and not a
// steady spin) over one period at `samples` + 1 equal steps of time, L scaled to |L| = 1.
// Throws DomainError for a body without a finite period (the separatrix C1 = C3) or at
// rest in the body frame (a steady spin about axis 1 or 3: the polhode is a point).
QUARTIC_API Polhode polhode(const Vec3& inertia, const Vec3& omega0, int samples);

// The polhode at distance δ (within polhode_range, not 0) that circles +axis (sign +1) or
// -axis (sign -1), started where L2 = 0: L1² = I1 (I2 - (1 + δ) I3)/(I2 (I1 - I3)),
// L3² = I3 ((1 + δ) I1 - I2)/(I2 (I1 - I3)), both components of the sign given on the
// circled axis, positive on the other. Parameterised by δ itself throughout (never
// 1 + δ; the body's C1 - C3 from δ, TorqueFreeBody::at_distance), so that δ = -1e-12
// is that polhode and not one 1e-16 away.
QUARTIC_API Polhode polhode_at(const Vec3& inertia, double delta, int samples, int sign = 1);

// The separatrix (δ = 0): the two great circles L = (a1 cos φ, sin φ, ±a3 cos φ),
// a1² = I1 (I2 - I3)/(I2 (I1 - I3)), a3² = I3 (I1 - I2)/(I2 (I1 - I3)), which is the
// closed form ω = (√C sech u / s1, √C tanh u / s2, ±√C sech u / s3) (eq:asym_euler
// scalings s) with cos φ = sech u, sin φ = tanh u; each circle from -axis 2 through
// +axis 1 to +axis 2 and back through -axis 1, at 2 samples + 1 equal steps of φ. The
// points at φ = ±π/2 are ±axis 2 exactly.
QUARTIC_API std::array<Polhode, 2> separatrix_polhodes(const Vec3& inertia, int samples);

}  // namespace quartic::core
