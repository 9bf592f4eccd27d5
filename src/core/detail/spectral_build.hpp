#pragma once
// Building SpectralParams from an energy and its discriminant (internal to the core
// layer): spectral_params(u, E) and Motion::from_state share it, the latter with the
// discriminant of the state itself.
#include "core/spectral.hpp"

namespace quartic::core::detail {

// eq:roots_physical from E and D = c2² + 4 c4 E (D >= 0, c4 != 0), without cancellation.
Amplitudes amplitudes(const Quartic& u, double E, double D);

// Every parameter for the given classification; D is used when c4 != 0 and D >= 0.
SpectralParams spectral_params(const Quartic& u, double E, double D, Classification kind);

// An equilibrium resting at x_rest (dc = x_rest; amplitudes where they exist).
SpectralParams equilibrium_params(const Quartic& u, double E, double D, Classification kind,
                                  double x_rest);

}  // namespace quartic::core::detail
