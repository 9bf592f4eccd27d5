#include "core/taxonomy.hpp"

#include <cmath>
#include <limits>

#include "core/detail/exact.hpp"
#include "core/detail/invariants.hpp"
#include "core/detail/messages.hpp"

namespace quartic::core {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

int sign_of(double a) { return (a > 0) - (a < 0); }

// c2²/(4|c4|), rounded once: the depth of the (+1,-1) wells and the height of the
// (-1,+1) barriers.
double quarter_c2sq_over_c4(const Quartic& u)
{
    return detail::divide(detail::two_prod(u.c2, u.c2), 4 * std::abs(u.c4));
}

}  // namespace

namespace detail {

void check_quartic(const char* fn, const Quartic& u)
{
    if (!std::isfinite(u.c4) || !std::isfinite(u.c2))
        throw domain_error(fn, "needs finite coefficients; got c4 =", u.c4, "and c2 =", u.c2);
}

double discriminant(const Quartic& u, double E)
{
    Expansion d = exact_square(u.c2);
    d.add(two_prod(4 * u.c4, E));
    return d.value();
}

namespace {

// v²/2 + c4 x⁴ + c2 x², exactly.
Expansion energy_expansion(const Quartic& u, const Expansion& x2, const Expansion& v2)
{
    Expansion e = v2 * 0.5;
    e.add(x2 * x2 * u.c4);
    e.add(x2 * u.c2);
    return e;
}

}  // namespace

double exact_energy(const Quartic& u, double x, double v)
{
    return energy_expansion(u, exact_square(x), exact_square(v)).value();
}

StateInvariants state_invariants(const Quartic& u, double x, double v)
{
    const Expansion x2 = exact_square(x);
    const Expansion v2 = exact_square(v);
    Expansion w = x2 * (2 * u.c4);
    w.add(u.c2);
    Expansion d = w * w;
    d.add(v2 * (2 * u.c4));
    return {energy_expansion(u, x2, v2).value(), d.value(), w.value()};
}

}  // namespace detail

double potential(const Quartic& u, double x)
{
    const double x2 = x * x;
    return x2 * std::fma(u.c4, x2, u.c2);
}

double force(const Quartic& u, double x)
{
    // -U'(x) = -2x (2 c4 x² + c2)
    return -2 * x * std::fma(2 * u.c4, x * x, u.c2);
}

double energy(const Quartic& u, double x, double v) { return detail::exact_energy(u, x, v); }

Archetype archetype_of(const Quartic& u)
{
    detail::check_quartic("quartic::core::archetype_of", u);
    return {sign_of(u.c4), sign_of(u.c2)};
}

Scaling scaling_of(const Quartic& u)
{
    detail::check_quartic("quartic::core::scaling_of", u);
    // eq:nontrivial_scaling: λ = sqrt|c2| (1 when c2 = 0), ξ = sqrt(2|c4|)/λ (1 when
    // c4 = 0), ν = ξ²/λ².
    Scaling s;
    s.lambda = u.c2 != 0 ? std::sqrt(std::abs(u.c2)) : 1.0;
    s.xi = u.c4 != 0 ? std::sqrt(2 * std::abs(u.c4)) / s.lambda : 1.0;
    s.nu = (s.xi * s.xi) / (s.lambda * s.lambda);
    return s;
}

Quartic backbone_quartic(Archetype a)
{
    if (std::abs(a.sigma) > 1 || std::abs(a.gamma) > 1)
        throw detail::domain_error("quartic::core::backbone_quartic",
                                   "needs sigma, gamma in {-1, 0, +1}; got sigma =",
                                   double(a.sigma), "and gamma =", double(a.gamma));
    return {a.sigma / 2.0, double(a.gamma)};
}

double backbone_energy(const Quartic& u, double E) { return scaling_of(u).nu * E; }

double physical_energy(const Quartic& u, double eps) { return eps / scaling_of(u).nu; }

double potential_minimum(const Quartic& u)
{
    detail::check_quartic("quartic::core::potential_minimum", u);
    if (u.c4 < 0) return -inf;
    if (u.c2 >= 0) return 0;
    if (u.c4 == 0) return -inf;
    return -quarter_c2sq_over_c4(u);  // the bottom of the (+1,-1) wells
}

double separatrix_energy(const Quartic& u)
{
    detail::check_quartic("quartic::core::separatrix_energy", u);
    if (u.c4 > 0 && u.c2 < 0) return 0;
    if (u.c4 < 0 && u.c2 > 0) return quarter_c2sq_over_c4(u);
    return nan;
}

std::string_view to_string(Regime r)
{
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
Regime regime_class1(const Quartic& u, double E)
{
    if (E == potential_minimum(u)) return Regime::equilibrium;
    if (E > 0) return Regime::odd;
    if (E == 0) return Regime::separatrix;  // c2 < 0 here: E = 0 > min U
    return Regime::even_dc;
}

// c4 < 0: bound only inside the (-1,+1) barriers.
Regime regime_class2(const Quartic& u, double E)
{
    if (u.c2 <= 0 || E < 0) return Regime::unbound;
    if (E == 0) return Regime::equilibrium;
    if (E == separatrix_energy(u)) return Regime::separatrix;
    return detail::discriminant(u, E) > 0 ? Regime::odd : Regime::unbound;
}

Regime regime_harmonic(const Quartic& u, double E)
{
    if (u.c2 < 0) return Regime::unbound;
    if (E == 0) return Regime::equilibrium;
    return u.c2 > 0 ? Regime::harmonic : Regime::unbound;
}

}  // namespace

Classification classify(const Quartic& u, double E)
{
    detail::check_quartic("quartic::core::classify", u);
    if (!std::isfinite(E))
        throw detail::domain_error("quartic::core::classify", "needs a finite energy; got E =",
                                   E);
    const double lowest = potential_minimum(u);
    if (E < lowest)
        throw detail::domain_error("quartic::core::classify", "energy E =", E,
                                   "lies below the potential minimum", lowest,
                                   "of U = c4 x^4 + c2 x^2 with c4 =", u.c4, "and c2 =", u.c2,
                                   "(no motion exists)");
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
