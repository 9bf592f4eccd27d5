#include "core/spectral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/detail/invariants.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"
#include "core/elliptic.hpp"

namespace quartic::core {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = std::numbers::pi;

SpectralParams blank(const Quartic& u, double E, Classification kind)
{
    SpectralParams p;
    p.quartic = u;
    p.energy = E;
    p.kind = kind;
    p.A0 = -2 * u.c4;
    p.zeta = std::sqrt(std::abs(p.A0));
    p.A1 = p.A2 = p.Omega_L = p.k = p.k2 = p.kp2 = nan;
    p.T = p.Omega0 = p.kappa = p.decay = p.dc = nan;
    return p;
}

void set_amplitudes(SpectralParams& p, const Amplitudes& a)
{
    p.A1 = a.A1;
    p.A2 = a.A2;
}

// Ω_L of eq:spectral_scale.
double frequency_scale(const SpectralParams& p, const Amplitudes& a)
{
    return p.kind.spectral_class == 1 ? p.zeta * std::sqrt(a.A1_minus_A2)
                                      : p.zeta * std::sqrt(a.A2);
}

// eq:spectral_params for a periodic class-1 or class-2 motion: k², k'² straight from
// the amplitudes (design.md §2), K and K' through R_F.
void set_periodic(SpectralParams& p, const Amplitudes& a)
{
    set_amplitudes(p, a);
    p.Omega_L = frequency_scale(p, a);
    if (p.kind.spectral_class == 1) {
        if (p.quartic.c2 == 0) {
            p.k2 = p.kp2 = 0.5;  // (+1,0): A2 = -A1 exactly
        } else {
            p.k2 = a.A1 / a.A1_minus_A2;
            p.kp2 = -a.A2 / a.A1_minus_A2;
        }
    } else {
        p.k2 = a.A1 / a.A2;
        p.kp2 = -a.A1_minus_A2 / a.A2;
    }
    p.k = std::sqrt(p.k2);
    const double K = complete_K(p.k2, p.kp2);
    p.kappa = complete_K_prime(p.k2);
    p.T = 4 * K / p.Omega_L;
    p.Omega0 = 2 * pi / p.T;
    p.decay = (pi / 2) * p.kappa / K;  // κ Ω0/Ω_L without forming Ω_L/Ω0
    p.dc = p.kind.regime == Regime::even_dc ? p.Omega0 / p.zeta : 0.0;
}

// The continuum limit k = 1 (eq:spectral_sep): T infinite, κ = K'(1) = π/2.
void set_separatrix(SpectralParams& p, const Amplitudes& a)
{
    set_amplitudes(p, a);
    p.Omega_L = frequency_scale(p, a);
    p.k = p.k2 = 1;
    p.kp2 = 0;
    p.T = inf;
    p.Omega0 = 0;
    p.kappa = complete_K_prime(1.0);
    p.decay = 0;
    p.dc = 0;
}

// (0,+1): x = sqrt(E/c2) cos(sqrt(2 c2) t), one harmonic; A1 is the squared amplitude.
void set_harmonic(SpectralParams& p)
{
    const double c2 = p.quartic.c2;
    p.A1 = p.energy / c2;
    p.Omega_L = p.Omega0 = std::sqrt(2 * c2);
    p.k = p.k2 = 0;
    p.kp2 = 1;
    p.T = 2 * pi / p.Omega0;
    p.kappa = p.decay = inf;
    p.dc = 0;
}

// e^{-x}/(1 + e^{-2x}) = 1/(2 cosh x) and e^{-x}/(1 - e^{-2x}) = 1/(2 sinh x), which
// neither overflow nor lose digits for large x.
double half_sech(double x)
{
    const double e = std::exp(-x);
    return e / (1 + e * e);
}
double half_csch(double x) { return std::exp(-x) / -std::expm1(-2 * x); }

bool periodic_series(const SpectralParams& p)
{
    return p.kind.regime == Regime::odd || p.kind.regime == Regime::even_dc;
}

int first_harmonic(const SpectralParams& p) { return p.kind.regime == Regime::even_dc ? 2 : 1; }

}  // namespace

namespace detail {

Amplitudes amplitudes(const Quartic& u, double E, double D)
{
    const double c4 = u.c4, c2 = u.c2;
    const double r = std::sqrt(D);
    Amplitudes a;
    a.A0 = -2 * c4;
    a.A1_minus_A2 = r / c4;
    // The root of larger magnitude first, the other from A1 A2 = -E/c4.
    // Where D = 0 the roots coincide exactly.
    if (c2 < 0) {
        a.A1 = (-c2 + r) / (2 * c4);
        a.A2 = r == 0 ? a.A1 : E == 0 ? 0.0 : -E / (c4 * a.A1);
    } else {
        a.A2 = (-c2 - r) / (2 * c4);
        a.A1 = r == 0 ? a.A2 : (E == 0 || a.A2 == 0) ? 0.0 : -E / (c4 * a.A2);
    }
    if (!std::isfinite(a.A1) || !std::isfinite(a.A2) || !std::isfinite(a.A1_minus_A2))
        throw domain_error("quartic::core::amplitudes", "overflow for c4 =", c4, ", c2 =", c2,
                           ", E =", E);
    return a;
}

SpectralParams spectral_params(const Quartic& u, double E, double D, Classification kind)
{
    SpectralParams p = blank(u, E, kind);
    switch (kind.regime) {
    case Regime::odd:
    case Regime::even_dc: set_periodic(p, amplitudes(u, E, D)); break;
    case Regime::separatrix: set_separatrix(p, amplitudes(u, E, D)); break;
    case Regime::harmonic: set_harmonic(p); break;
    case Regime::equilibrium: return equilibrium_params(u, E, D, kind, 0.0);
    case Regime::unbound:
        if (u.c4 != 0 && D >= 0) set_amplitudes(p, amplitudes(u, E, D));
        break;
    }
    return p;
}

SpectralParams equilibrium_params(const Quartic& u, double E, double D, Classification kind,
                                  double x_rest)
{
    SpectralParams p = blank(u, E, kind);
    p.kind.regime = Regime::equilibrium;
    if (u.c4 != 0 && D >= 0) set_amplitudes(p, amplitudes(u, E, D));
    else if (u.c4 == 0 && u.c2 > 0) p.A1 = E / u.c2;
    p.dc = x_rest;
    return p;
}

}  // namespace detail

Amplitudes amplitudes(const Quartic& u, double E)
{
    detail::check_quartic("quartic::core::amplitudes", u);
    const double D = detail::discriminant(u, E);
    if (u.c4 == 0 || !std::isfinite(E) || D < 0)
        throw detail::domain_error("quartic::core::amplitudes",
                                   "needs c4 != 0 and c2^2 + 4 c4 E >= 0; got c4 =", u.c4,
                                   ", c2 =", u.c2, ", E =", E);
    return detail::amplitudes(u, E, D);
}

SpectralParams spectral_params(const Quartic& u, double E)
{
    const Classification kind = classify(u, E);
    if (u.c4 == 0) return detail::spectral_params(u, E, 0.0, kind);
    // At the doubles that stand for the (-1,+1) barrier top and the (+1,-1) well bottom
    // the roots coincide: D = 0 there, whatever rounding left in c2² + 4 c4 E.
    const bool roots_meet = (kind.regime == Regime::separatrix && u.c4 < 0) ||
                            (kind.regime == Regime::equilibrium && u.c2 < 0);
    const double D = roots_meet ? 0.0 : detail::discriminant(u, E);
    if (kind.regime != Regime::equilibrium) return detail::spectral_params(u, E, D, kind);
    // The canonical rest point: the bottom of the right well, or the centre.
    const double rest = u.c2 < 0 ? std::sqrt(detail::amplitudes(u, E, D).A1) : 0.0;
    return detail::equilibrium_params(u, E, D, kind, rest);
}

Kind harmonic_kind(const SpectralParams& p)
{
    return p.kind.spectral_class == 2 ? Kind::sin : Kind::cos;
}

double harmonic_coefficient(const SpectralParams& p, int n)
{
    if (n < 1)
        throw detail::domain_error("quartic::core::harmonic_coefficient", "needs n >= 1; got n =",
                                   double(n));
    if (p.kind.regime == Regime::harmonic) return n == 1 ? std::sqrt(p.A1) : 0.0;
    if (!periodic_series(p) || (n - first_harmonic(p)) % 2 != 0) return 0.0;
    // eq:proof_freq_sols: c_n = 2Ω0/(ζ cosh(n decay)), s_n = 2Ω0/(ζ sinh(n decay)).
    const double x = n * p.decay;
    const double half = harmonic_kind(p) == Kind::sin ? half_csch(x) : half_sech(x);
    return 4 * p.Omega0 / p.zeta * half;
}

double tail_bound(const SpectralParams& p, int n)
{
    if (p.kind.regime == Regime::harmonic) return n <= 1 ? std::sqrt(p.A1) : 0.0;
    if (!periodic_series(p)) return 0.0;
    n = std::max(n, first_harmonic(p));
    if ((n - first_harmonic(p)) % 2 != 0) ++n;
    const double gap = -std::expm1(-2 * p.decay);  // 1 - e^{-2 decay}
    double bound = 4 * p.Omega0 / p.zeta * std::exp(-n * p.decay) / gap;
    if (harmonic_kind(p) == Kind::sin) bound /= gap;
    // Far down the comb the bound is tight (cosh x = e^x/2 in double): a margin far
    // above rounding keeps it a bound on the computed coefficients too.
    return bound * (1 + 1e-12);
}

std::vector<Harmonic> harmonics(const SpectralParams& p, double tol)
{
    if (!(tol >= 0) || !std::isfinite(tol))
        throw detail::domain_error("quartic::core::harmonics", "needs a finite tol >= 0; got",
                                   tol);
    std::vector<Harmonic> out;
    if (p.kind.regime != Regime::harmonic && !periodic_series(p)) return out;
    const int n0 = first_harmonic(p);
    const double largest = std::max(std::abs(p.dc), std::abs(harmonic_coefficient(p, n0)));
    for (int n = n0;; n += 2) {
        const double c = harmonic_coefficient(p, n);
        if (c == 0 || std::abs(c) < tol * largest) break;
        out.push_back({n, harmonic_kind(p), c});
    }
    return out;
}

}  // namespace quartic::core
