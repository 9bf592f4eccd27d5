// SPDX-License-Identifier: BSD-3-Clause
#include "core/taxonomy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/detail/exact.hpp"
#include "core/detail/invariants.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/units.hpp"

namespace quartic::core {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

int sign_of(double a) { return (a > 0) - (a < 0); }

// c2²/(4|c4|), rounded once: the depth of the (+1,-1) wells and the height of the
// (-1,+1) barriers. Formed from the mantissas of c2 and c4 and scaled back by their
// exponents, so that c2² neither overflows nor underflows on the way (an infinite
// result is a depth beyond the doubles).
double quarter_c2sq_over_c4(const Quartic& u) {
    int e2 = 0, e4 = 0;
    const double m2 = std::frexp(u.c2, &e2);
    const double m4 = std::frexp(std::abs(u.c4), &e4);
    return std::ldexp(detail::divide(detail::two_prod(m2, m2), 4 * m4), 2 * e2 - e4);
}

}  // namespace

namespace detail {

void check_quartic(const char* fn, const Quartic& u) {
    if (!std::isfinite(u.c4) || !std::isfinite(u.c2))
        throw domain_error(fn, "needs finite coefficients; got c4 =", u.c4, "and c2 =", u.c2);
}

namespace {

constexpr double none = -inf;  // the binary logarithm of 0

double log2_of(double a) { return a == 0 ? none : double(std::ilogb(a)); }

// es = log2 of the amplitude, rounded; 2 el = log2 max(|c2|, |c4| 2^2es), halved down.
Units units_for_amplitude(const Quartic& u, double log2_amplitude) {
    Units n;
    n.es = std::isfinite(log2_amplitude) ? int(std::lround(log2_amplitude)) : 0;
    double l = none;
    if (u.c2 != 0) l = std::ilogb(u.c2);
    if (u.c4 != 0) l = std::max(l, std::ilogb(u.c4) + 2.0 * n.es);
    n.el = std::isfinite(l) ? int(std::floor(l / 2)) : 0;
    return n;
}

// log2 sqrt|c2/c4|, where the quadratic and quartic terms are equal.
double log2_crossover(const Quartic& u) {
    return u.c2 != 0 && u.c4 != 0 ? (log2_of(u.c2) - log2_of(u.c4)) / 2 : none;
}

// An estimate within a few octaves of the amplitude, or for a resting state the
// crossover (every amplitude is fine there).
Units finish(const Quartic& u, double la) {
    if (!std::isfinite(la)) la = log2_crossover(u);
    return units_for_amplitude(u, la);
}

}  // namespace

Units units_of_state(const Quartic& u, double x0, double v0) {
    // The amplitude from the state: |x0|; the speed |v0| reached from rest in the
    // quadratic term, |v0|/sqrt(2|c2|), or in the quartic one, (v0²/(2|c4|))^(1/4); and
    // for (+1,-1) no less than the crossover (the wells and the barrier lie there).
    const double lx = log2_of(x0), lv = log2_of(v0);
    const double vh = u.c2 != 0 ? lv - (log2_of(u.c2) + 1) / 2 : inf;
    const double vq = u.c4 != 0 ? (2 * lv - log2_of(u.c4) - 1) / 4 : inf;
    double la = 0;
    if (u.c4 > 0 && u.c2 < 0)
        la = std::max({lx, log2_crossover(u), vq});
    else if (u.c4 < 0 && u.c2 > 0)
        la = std::max(lx, vh);
    else if (u.c4 != 0 || u.c2 != 0)
        la = std::max(lx, std::min(vh, vq));
    else
        la = std::max(lx, lv);
    return finish(u, la);
}

Units units_of_energy(const Quartic& u, double E) {
    // sqrt(|E/c2|), (|E/c4|)^(1/4), and the crossover for (+1,-1) and (-1,+1).
    const double le = log2_of(E);
    const double eh = u.c2 != 0 ? (le - log2_of(u.c2)) / 2 : inf;
    const double eq = u.c4 != 0 ? (le - log2_of(u.c4)) / 4 : inf;
    double la = 0;
    if (u.c4 > 0 && u.c2 < 0)
        la = std::max(log2_crossover(u), eq);
    else if (u.c4 < 0 && u.c2 > 0)
        la = std::min(eh, log2_crossover(u));
    else if (u.c4 != 0 || u.c2 != 0)
        la = std::min(eh, eq);
    Units n = finish(u, la);
    // Near a separatrix E is far below the scale of the quartic; a slower clock (el
    // lowered, which multiplies c4', c2' and E' alike) keeps E' clear of the subnormals,
    // where it would lose digits (or vanish) on the way in.
    constexpr int lowest = -960;
    if (E != 0) {
        const int e = std::ilogb(E) - 2 * (n.es + n.el);
        if (e < lowest) n.el -= (lowest - e + 1) / 2;
    }
    return n;
}

Discriminant discriminant(const Quartic& u, double E) {
    Expansion d = exact_square(u.c2);
    d.add(two_prod(4 * u.c4, E));
    const double value = d.value();
    return {d.sign(), value, std::sqrt(std::abs(value))};
}

namespace {

// v²/2 + c4 x⁴ + c2 x², exactly.
Expansion energy_expansion(const Quartic& u, const Expansion& x2, const Expansion& v2) {
    Expansion e = v2 * 0.5;
    e.add(x2 * x2 * u.c4);
    e.add(x2 * u.c2);
    return e;
}

}  // namespace

double exact_energy(const Quartic& u, double x, double v) {
    return energy_expansion(u, exact_square(x), exact_square(v)).value();
}

namespace {

// The exact sign of E = v²/2 + c2 x² + c4 x⁴. Where x or v is so small that a product
// of the expansion could underflow, the quadratic part Q = v²/2 + c2 x² is formed at a
// power-of-two scale (it is homogeneous): a nonzero Q is a multiple of 2^-170 of that
// scale, far above the quartic term (x⁴ < 2^-500 x²), so Q's sign is E's; Q = 0 leaves
// the sign of c4 x⁴.
int energy_sign(const Quartic& u, double x, double v, const Expansion& e) {
    constexpr double safe = 0x1p-250;  // x⁴ and v² stay normal above it
    if ((x == 0 || std::abs(x) >= safe) && (v == 0 || std::abs(v) >= safe)) return e.sign();
    const int m = std::ilogb(std::max(std::abs(x), std::abs(v)));
    const double xs = std::ldexp(x, -m), vs = std::ldexp(v, -m);
    Expansion q = exact_square(vs) * 0.5;
    q.add(exact_square(xs) * u.c2);
    if (q.sign() != 0) return q.sign();
    return x == 0 ? 0 : sign_of(u.c4);
}

}  // namespace

StateInvariants state_invariants(const Quartic& u, double x, double v) {
    const Expansion x2 = exact_square(x);
    Expansion w = x2 * (2 * u.c4);
    w.add(u.c2);
    StateInvariants s;
    const Expansion e = energy_expansion(u, x2, exact_square(v));
    s.E = e.value();
    s.E_sign = energy_sign(u, x, v, e);
    s.w = w.value();
    // D = w² + 2 c4 v² at the scale 2^-2m that brings max(|w|, |v|) near 1 (exact).
    const double big = std::max(std::abs(s.w), std::abs(v));
    const int m = big == 0 ? 0 : std::min(0, std::ilogb(big));
    const double up = std::ldexp(1.0, -m);
    const Expansion ws = w * up;
    const double vs = v * up;
    Expansion d = ws * ws;
    d.add(exact_square(vs) * (2 * u.c4));
    const double value = d.value();
    s.D = std::ldexp(value, 2 * m);
    s.D_sign = d.sign();
    s.root_D = std::ldexp(std::sqrt(std::abs(value)), m);
    return s;
}

}  // namespace detail

double potential(const Quartic& u, double x) {
    const double x2 = x * x;
    return x2 * std::fma(u.c4, x2, u.c2);
}

double force(const Quartic& u, double x) {
    // -U'(x) = -2x (2 c4 x² + c2)
    return -2 * x * std::fma(2 * u.c4, x * x, u.c2);
}

double energy(const Quartic& u, double x, double v) {
    detail::check_quartic("quartic::core::energy", u);
    if (!std::isfinite(x) || !std::isfinite(v))
        throw detail::domain_error("quartic::core::energy", "needs a finite state; got (x, v) = (",
                                   x, ",", v, ")");
    // In power-of-two units where no term overflows; scaled back exactly.
    const detail::Units n = detail::units_of_state(u, x, v);
    const double E =
        n.physical_energy(detail::exact_energy(n.quartic(u), n.position(x), n.velocity(v)));
    if (!std::isfinite(E))
        throw detail::domain_error("quartic::core::energy", "the energy of (x, v) = (", x, ",", v,
                                   ") for U = c4 x^4 + c2 x^2 with c4 =", u.c4, "and c2 =", u.c2,
                                   "overflows a double: E =", E);
    return E;
}

Archetype archetype_of(const Quartic& u) {
    detail::check_quartic("quartic::core::archetype_of", u);
    return {sign_of(u.c4), sign_of(u.c2)};
}

Scaling scaling_of(const Quartic& u) {
    detail::check_quartic("quartic::core::scaling_of", u);
    // eq:nontrivial_scaling: λ = sqrt|c2| (1 when c2 = 0), ξ = sqrt(2|c4|)/λ (1 when
    // c4 = 0), ν = ξ²/λ².
    Scaling s;
    s.lambda = u.c2 != 0 ? std::sqrt(std::abs(u.c2)) : 1.0;
    s.xi = u.c4 != 0 ? std::sqrt(2 * std::abs(u.c4)) / s.lambda : 1.0;
    s.nu = (s.xi * s.xi) / (s.lambda * s.lambda);
    return s;
}

Quartic backbone_quartic(Archetype a) {
    if (std::abs(a.sigma) > 1 || std::abs(a.gamma) > 1)
        throw detail::domain_error("quartic::core::backbone_quartic",
                                   "needs sigma, gamma in {-1, 0, +1}; got sigma =",
                                   double(a.sigma), "and gamma =", double(a.gamma));
    return {a.sigma / 2.0, double(a.gamma)};
}

double backbone_energy(const Quartic& u, double E) { return scaling_of(u).nu * E; }

double physical_energy(const Quartic& u, double eps) { return eps / scaling_of(u).nu; }

double potential_minimum(const Quartic& u) {
    detail::check_quartic("quartic::core::potential_minimum", u);
    if (u.c4 < 0) return -inf;
    if (u.c2 >= 0) return 0;
    if (u.c4 == 0) return -inf;
    return -quarter_c2sq_over_c4(u);  // the bottom of the (+1,-1) wells
}

double separatrix_energy(const Quartic& u) {
    detail::check_quartic("quartic::core::separatrix_energy", u);
    if (u.c4 > 0 && u.c2 < 0) return 0;
    if (u.c4 < 0 && u.c2 > 0) return quarter_c2sq_over_c4(u);
    return nan;
}

std::string_view to_string(Regime r) {
    switch (r) {
    case Regime::odd: return "odd";
    case Regime::even_dc: return "even_dc";
    case Regime::separatrix: return "separatrix";
    case Regime::harmonic: return "harmonic";
    case Regime::equilibrium: return "equilibrium";
    case Regime::unbound: return "unbound";
    }
    return "unknown";
}

namespace {

// c4 > 0: the minimum was checked, so E >= min U.
Regime regime_class1(const Quartic& u, double E) {
    if (E == potential_minimum(u)) return Regime::equilibrium;
    if (E > 0) return Regime::odd;
    if (E == 0) return Regime::separatrix;  // c2 < 0 here: E = 0 > min U
    return Regime::even_dc;
}

// c4 < 0: bound only inside the (-1,+1) barriers.
Regime regime_class2(const Quartic& u, double E) {
    if (u.c2 <= 0 || E < 0) return Regime::unbound;
    if (E == 0) return Regime::equilibrium;
    if (E == separatrix_energy(u)) return Regime::separatrix;
    // The sign of c2² + 4 c4 E, exact, in units where neither term overflows.
    const detail::Units n = detail::units_of_energy(u, E);
    return detail::discriminant(n.quartic(u), n.energy(E)).sign > 0 ? Regime::odd : Regime::unbound;
}

Regime regime_harmonic(const Quartic& u, double E) {
    if (u.c2 < 0) return Regime::unbound;
    if (E == 0) return Regime::equilibrium;
    return u.c2 > 0 ? Regime::harmonic : Regime::unbound;
}

}  // namespace

Classification classify(const Quartic& u, double E) {
    detail::check_quartic("quartic::core::classify", u);
    if (!std::isfinite(E))
        throw detail::domain_error("quartic::core::classify", "needs a finite energy; got E =", E);
    const double lowest = potential_minimum(u);
    if (E < lowest)
        throw detail::domain_error(
            "quartic::core::classify", "energy E =", E, "lies below the potential minimum", lowest,
            "of U = c4 x^4 + c2 x^2 with c4 =", u.c4, "and c2 =", u.c2, "(no motion exists)");
    Classification c;
    c.archetype = archetype_of(u);
    if (u.c4 > 0) {
        c.spectral_class = 1;
        c.regime = regime_class1(u, E);
    } else if (u.c4 < 0) {
        c.spectral_class = 2;
        c.regime = regime_class2(u, E);
    } else {
        c.spectral_class = 0;
        c.regime = regime_harmonic(u, E);
    }
    return c;
}

}  // namespace quartic::core
