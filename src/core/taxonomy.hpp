// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The nine archetypes of the quartic backbone and the regimes of bound motion
// (paper Section 2, eq:quartic_backbone, eq:quartic_physical, Appendix A).
#include <string_view>

#include <quartic/export.hpp>

namespace quartic::core {

// U(x) = c4 x^4 + c2 x^2, (dx/dt)^2 = 2E - 2U(x)  (eq:quartic_physical).
struct Quartic {
    double c4 = 0;
    double c2 = 0;
};

// (σ, γ) ∈ {-1, 0, +1}²: V(q) = σ q^4/2 + γ q^2  (eq:quartic_backbone).
struct Archetype {
    int sigma = 0;
    int gamma = 0;
    friend bool operator==(Archetype, Archetype) = default;
};

// q = ξ x, τ = λ t, ε = ν E  (eq:unit_scaling, constants of eq:nontrivial_scaling).
struct Scaling {
    double xi = 1;
    double lambda = 1;
    double nu = 1;
};

QUARTIC_API double potential(const Quartic& u, double x);  // U(x)
QUARTIC_API double force(const Quartic& u, double x);      // -U'(x)
// v²/2 + U(x), rounded once (twice when it is subnormal). Throws DomainError for a
// non-finite input and when the energy overflows a double, naming the state.
QUARTIC_API double energy(const Quartic& u, double x, double v);

QUARTIC_API Archetype archetype_of(const Quartic& u);              // (sign c4, sign c2)
QUARTIC_API Scaling scaling_of(const Quartic& u);                  // Appendix A
QUARTIC_API Quartic backbone_quartic(Archetype a);                 // c4 = σ/2, c2 = γ
QUARTIC_API double backbone_energy(const Quartic& u, double E);    // ε = ν E
QUARTIC_API double physical_energy(const Quartic& u, double eps);  // E = ε / ν

// The lowest value of U (-inf when U is unbounded below); the well bottom of (+1,-1)
// is -c2²/(4 c4), rounded once from the exact value.
QUARTIC_API double potential_minimum(const Quartic& u);

// The energy of the separatrix: 0 for (+1,-1), the barrier top c2²/(4|c4|) for (-1,+1)
// (rounded once from the exact value); NaN for the archetypes without one.
QUARTIC_API double separatrix_energy(const Quartic& u);

enum class Regime { odd, even_dc, separatrix, harmonic, equilibrium, unbound };
QUARTIC_API std::string_view to_string(Regime r);

// Spectral class of eq:spectral_osc: 1 (c4 > 0, cosine), 2 (c4 < 0, sine),
// 0 for the harmonic archetype (c4 = 0, c2 > 0).
struct Classification {
    Archetype archetype;
    int spectral_class = 0;
    Regime regime = Regime::unbound;
};

// What the energy E alone says about the motion (the paper's canonical initial
// condition). Throws DomainError when E lies below the potential minimum (no motion
// exists) or is not finite. Unbound energies are classified, not refused.
//   c4 > 0: E = min U equilibrium (x = 0, or the bottom of a (+1,-1) well);
//           (+1,-1) E < 0 even_dc, E = 0 separatrix; E > 0 odd (class 1).
//   c4 < 0, c2 > 0: E = 0 equilibrium; 0 < E < separatrix_energy odd (class 2);
//           E = separatrix_energy separatrix; E < 0 or above it unbound.
//   c4 < 0, c2 <= 0: unbound (class 2).   c4 = 0: class 0; c2 > 0: E = 0 equilibrium,
//           E > 0 harmonic; c2 = 0: E = 0 equilibrium, E > 0 unbound; c2 < 0 unbound.
// The energies compared with are the doubles potential_minimum and separatrix_energy;
// every other energy is placed by the exact sign of c2² + 4 c4 E.
QUARTIC_API Classification classify(const Quartic& u, double E);

}  // namespace quartic::core
