// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Building SpectralParams (internal to the core layer). Every parameter is computed in
// the power-of-two units of detail/units.hpp, where the motion has amplitude and
// frequency of order one, and scaled back exactly: spectral_params(u, E), Motion and the
// rigid body share it.
#include "core/detail/invariants.hpp"
#include "core/detail/units.hpp"
#include "core/spectral.hpp"

namespace quartic::core::detail {

// The parameters in physical units and in the normalized units.
struct UnitParams {
    Units units;
    SpectralParams physical;
    SpectralParams normalized;
};

// For a classification, from the energy E and the discriminant d of the motion in the
// units n (d is used where c4 != 0 and d.sign >= 0); E_phys is the physical energy
// reported. An equilibrium regime rests at x = 0.
UnitParams build_params(const Quartic& u, const Units& n, double E, const Discriminant& d,
                        Classification kind, double E_phys);

// An equilibrium resting at x_rest (physical units; dc = x_rest; amplitudes where they
// exist).
UnitParams build_equilibrium(const Quartic& u, const Units& n, double E, const Discriminant& d,
                             Classification kind, double E_phys, double x_rest);

// spectral_params(u, E) with its normalized twin.
UnitParams canonical_params(const Quartic& u, double E);

// Every parameter for the given classification, from the physical energy and
// D = c2² + 4 c4 E (used when c4 != 0 and D >= 0).
SpectralParams spectral_params(const Quartic& u, double E, double D, Classification kind);
// The same from r = sqrt(D) >= 0 itself, for a D that would underflow (the intermediate
// axis of a body within 1e-154 of its separatrix has D = ((C1 - C3)/2)²).
SpectralParams spectral_params_from_root(const Quartic& u, double E, double r, Classification kind);

// An equilibrium resting at x_rest (dc = x_rest; amplitudes where they exist).
SpectralParams equilibrium_params(const Quartic& u, double E, double D, Classification kind,
                                  double x_rest);

// The modulus 1/k of the even_dc branch (k > 1, eq:jacobi_sols): 1/k² and its
// complement 1 - 1/k², the latter as 1 - 1/k² where 1/k² <= 1/2 and as -k'²/k² above
// (both well conditioned there).
struct ModulusPair {
    double m2 = 0;
    double mp2 = 0;
};
ModulusPair reciprocal_modulus(const SpectralParams& p);

// sqrt(A1), the amplitude, also where A1 underflows (a below 1.5e-154): then from
// k Ω_L/ζ (k = ζ sqrt(A1)/Ω_L), or for the harmonic archetype sqrt(E)/sqrt(c2).
double amplitude(const SpectralParams& p);

}  // namespace quartic::core::detail
