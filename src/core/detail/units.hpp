// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Power-of-two units for the quartic (internal to the core layer). With x = 2^es y and
// t = 2^-el τ, (dx/dt)² = 2E - 2U(x) becomes (dy/dτ)² = 2E' - 2U'(y) with
//   c4' = c4 2^(2es - 2el),  c2' = c2 2^-2el,  E' = E 2^(-2es - 2el),
// and a state (x0, v0) becomes (x0 2^-es, v0 2^(-es - el)) (Appendix A with powers of
// two). Each scaling is exact while its result is a normal double, so a computation in
// these units, scaled back, is the physical computation itself, except that nothing
// overflows or underflows on the way. Chosen with 2^es near the amplitude of the motion
// and 2^2el near max(|c2|, |c4| 2^2es), the normalized motion has amplitude, frequency
// and energy of order one; a coefficient that underflows (c4' far below an amplitude of
// sqrt|c2/c4|, c2' far above it) is one whose term is below the rounding of the others.
#include <cmath>

#include "core/taxonomy.hpp"

namespace quartic::core::detail {

struct Units {
    int es = 0;  // x = 2^es y
    int el = 0;  // t = 2^-el τ

    Quartic quartic(const Quartic& u) const {
        return {std::ldexp(u.c4, 2 * es - 2 * el), std::ldexp(u.c2, -2 * el)};
    }
    // physical -> normalized
    double energy(double E) const { return std::ldexp(E, -2 * es - 2 * el); }
    double position(double x) const { return std::ldexp(x, -es); }
    double velocity(double v) const { return std::ldexp(v, -es - el); }
    // normalized -> physical
    double physical_energy(double E) const { return std::ldexp(E, 2 * es + 2 * el); }
    double physical_position(double y) const { return std::ldexp(y, es); }
    double physical_velocity(double w) const { return std::ldexp(w, es + el); }
    double physical_time(double tau) const { return std::ldexp(tau, -el); }
    double physical_rate(double omega) const { return std::ldexp(omega, el); }
};

// Units for the motion through (x0, v0), from the binary exponents of x0, v0, c4, c2.
Units units_of_state(const Quartic& u, double x0, double v0);

// Units for the motion at energy E (the canonical start).
Units units_of_energy(const Quartic& u, double E);

}  // namespace quartic::core::detail
