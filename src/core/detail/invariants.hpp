// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Exact invariants of the quartic (internal to the core layer): each is a polynomial in
// the double inputs, evaluated exactly (detail/exact.hpp) and rounded once, so that
// energies near a separatrix or a well bottom keep their relative accuracy. Meant for
// inputs of moderate magnitude (the normalized units of detail/units.hpp), where no
// product overflows.
#include "core/taxonomy.hpp"

namespace quartic::core::detail {

// Throws DomainError unless c4 and c2 are finite.
void check_quartic(const char* fn, const Quartic& u);

// D = c2² + 4 c4 E, the discriminant of eq:roots_physical: its exact sign, its value
// rounded once and sqrt|D|.
struct Discriminant {
    int sign = 0;
    double value = 0;
    double root = 0;
};
Discriminant discriminant(const Quartic& u, double E);

// v²/2 + U(x) for a state (x, v).
double exact_energy(const Quartic& u, double x, double v);

// For a state (x, v): E = v²/2 + U(x), w = c2 + 2 c4 x² (U'(x) = 2xw) and
// D = w² + 2 c4 v² (= c2² + 4 c4 E, but without the cancellation of that form), with
// D's exact sign and sqrt|D| formed at a power-of-two scale where D does not underflow
// (at the bottom of a well w = 0 and D = 2 c4 v²: v = 1e-300 still has its root), and
// E's exact sign also where E underflows.
struct StateInvariants {
    double E = 0;
    int E_sign = 0;
    double D = 0;
    double w = 0;
    int D_sign = 0;
    double root_D = 0;
};
StateInvariants state_invariants(const Quartic& u, double x, double v);

}  // namespace quartic::core::detail
