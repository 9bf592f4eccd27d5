// SPDX-License-Identifier: BSD-3-Clause
#include "core/spectral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <boost/math/special_functions/ellint_rf.hpp>

#include "core/detail/invariants.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"
#include "core/elliptic.hpp"

namespace quartic::core {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = std::numbers::pi;
constexpr double smallest_normal = std::numeric_limits<double>::min();

using detail::Discriminant;
using detail::Units;

SpectralParams blank(const Quartic& u, double E, Classification kind) {
    SpectralParams p;
    p.quartic = u;
    p.energy = E;
    p.kind = kind;
    p.A0 = -2 * u.c4;
    p.zeta = std::sqrt(std::abs(p.A0));
    p.A1 = p.A2 = p.Omega_L = p.k = p.k2 = p.kp2 = nan;
    p.T = p.period = p.Omega0 = p.kappa = p.decay = p.dc = nan;
    return p;
}

// eq:roots_physical in the units n (v = n.quartic(u), E normalized), free of
// cancellation: with r = sqrt D, the root of larger magnitude is (-c2 ∓ r)/(2 c4) and the
// other 2E/(c2 + r) (c2 >= 0) or -2E/(r - c2) (c2 < 0), from A1 A2 = -E/c4; and
// A1 - A2 = r/c4 (docs/design.md §2). The roots that grow like 1/c4 are num/c4' here, which
// is infinite where c4' underflows (an amplitude far below sqrt|c2/c4|), and
// num 2^2el/c4 in physical units, which is not.
struct Roots {
    Amplitudes normalized;
    Amplitudes physical;
};

Roots roots(const Quartic& u, const Units& n, const Quartic& v, double E, double r) {
    Roots R;
    const auto over_c4 = [&](double num, double Amplitudes::*field) {
        R.normalized.*field = num / v.c4;
        R.physical.*field = std::ldexp(num / u.c4, 2 * n.el);
    };
    const auto direct = [&](double value, double Amplitudes::*field) {
        R.normalized.*field = value;
        R.physical.*field = std::ldexp(value, 2 * n.es);
    };
    R.normalized.A0 = -2 * v.c4;
    R.physical.A0 = -2 * u.c4;
    if (u.c2 >= 0) {
        const double P = v.c2 + r;
        direct(E == 0 ? 0.0 : 2 * E / P, &Amplitudes::A1);
        over_c4(-P / 2, &Amplitudes::A2);
        if (r == 0) R.normalized.A1 = R.normalized.A2, R.physical.A1 = R.physical.A2;
    } else {
        const double P = r - v.c2;
        over_c4(P / 2, &Amplitudes::A1);
        direct(E == 0 ? 0.0 : -2 * E / P, &Amplitudes::A2);
        if (r == 0) R.normalized.A2 = R.normalized.A1, R.physical.A2 = R.physical.A1;
    }
    over_c4(r, &Amplitudes::A1_minus_A2);
    return R;
}

void set_amplitudes(SpectralParams& q, const Roots& R) {
    q.A1 = R.normalized.A1;
    q.A2 = R.normalized.A2;
}

// Ω_L of eq:spectral_scale: ζ sqrt(A1 - A2) = sqrt(2r) (class 1), ζ sqrt(A2) = sqrt(c2 + r)
// (class 2).
double frequency_scale(const SpectralParams& q, double r) {
    return q.kind.spectral_class == 1 ? std::sqrt(2 * r) : std::sqrt(q.quartic.c2 + r);
}

// k² and k'² of eq:spectral_params from the roots' numerators (never 1 - k², docs/design.md
// §2): class 1 A1/(A1 - A2) and -A2/(A1 - A2), class 2 A1/A2 and (A2 - A1)/A2. A factor
// c4' of k² is applied last, as an exact scaling of the physical c4, so that k² is
// rounded once even where it is subnormal.
struct Modulus {
    double k2 = 0;
    double kp2 = 0;
};

Modulus raw_modulus(const Quartic& u, const Units& n, const SpectralParams& q, double r) {
    const Quartic& v = q.quartic;
    const int c4_scale = 2 * n.es - 2 * n.el;  // c4' = c4 2^c4_scale
    if (u.c4 > 0) {
        if (v.c2 == 0) return {0.5, 0.5};  // (+1,0): A2 = -A1 exactly
        if (u.c2 > 0) return {std::ldexp(q.A1 / r * u.c4, c4_scale), (v.c2 + r) / (2 * r)};
        const double P = r - v.c2;
        return {P / (2 * r), (2 * q.energy * v.c4) / (P * r)};
    }
    const double P = v.c2 + r;
    return {std::ldexp(2 * std::abs(u.c4) * q.A1 / P, c4_scale), 2 * r / P};
}

// For k < 1 the smaller of k², k'² from the amplitudes and the other as 1 minus it,
// which is well conditioned there and keeps the pair in [0, 1] summing to 1.
Modulus modulus(const Quartic& u, const Units& n, const SpectralParams& q, double r) {
    Modulus m = raw_modulus(u, n, q, r);
    if (q.kind.regime != Regime::odd) return m;
    if (m.k2 <= m.kp2)
        m.kp2 = 1 - m.k2;
    else
        m.k2 = 1 - m.kp2;
    return m;
}

// K'(k) = R_F(0, k², 1); below k² = 2^-60 it is ln(4/k) to within k²/4 relative
// (DLMF 19.12.1 with k and k' exchanged), which needs k, not k² (that may underflow):
// ln k = ln ζ + ln sqrt(A1) - ln Ω_L in the physical units.
double complementary_K(const Quartic& u, const Units& n, const SpectralParams& q) {
    if (q.k2 >= 0x1p-60) return complete_K_prime(q.k2);
    const double log_k = q.k >= smallest_normal
                             ? std::log(q.k)
                             : std::log(std::sqrt(2 * std::abs(u.c4))) +
                                   (n.es - n.el) * std::numbers::ln2 + std::log(std::sqrt(q.A1)) -
                                   std::log(q.Omega_L);
    return 2 * std::numbers::ln2 - log_k;
}

// T/4 = Re K(k)/Ω_L = R_F(0, k'² Ω_L², Ω_L²) (k < 1) or R_F(0, -k'² Ω_L², k² Ω_L²)
// (k > 1), by the homogeneity of R_F (DLMF 19.20.1 context, as in elliptic.hpp), with
// Ω_L² k'² and Ω_L² k² straight from the roots' numerators: no division by Ω_L and no
// rounding of k² and k'² on the way.
double quarter_period(const SpectralParams& q, double r) {
    const Quartic& v = q.quartic;
    using boost::math::ellint_rf;
    if (q.kind.spectral_class == 2) return ellint_rf(0.0, 2 * r, v.c2 + r);
    if (q.quartic.c2 >= 0) return ellint_rf(0.0, v.c2 + r, 2 * r);
    const double P = r - v.c2;
    const double y = (4 * v.c4 * q.energy) / P;  // k'² Ω_L²
    return q.kind.regime == Regime::even_dc ? ellint_rf(0.0, -y, P) : ellint_rf(0.0, y, 2 * r);
}

// eq:spectral_params for a periodic class-1 or class-2 motion, in the units n.
void set_periodic(SpectralParams& q, const Quartic& u, const Units& n, const Roots& R, double r,
                  double E_phys) {
    set_amplitudes(q, R);
    q.Omega_L = frequency_scale(q, r);
    const Modulus m = modulus(u, n, q, r);
    q.k2 = m.k2;
    q.kp2 = m.kp2;
    // k'² below the normal doubles: the motion lies closer to a separatrix than the
    // doubles resolve (K = ln(4/k') would carry the rounding of a subnormal).
    if (!(std::abs(q.kp2) >= smallest_normal))
        throw detail::domain_error(
            "quartic::core::spectral_params", "the motion at E =", E_phys,
            "for U = c4 x^4 + c2 x^2 with c4 =", u.c4, "and c2 =", u.c2,
            "lies closer to its separatrix than doubles resolve: k'^2 =", q.kp2, "underflows");
    // k = ζ sqrt(A1)/Ω_L where k² underflows, the factor 2^(es - el) of ζ applied last.
    q.k =
        q.k2 >= smallest_normal
            ? std::sqrt(q.k2)
            : std::ldexp(std::sqrt(2 * std::abs(u.c4)) * std::sqrt(q.A1) / q.Omega_L, n.es - n.el);
    const double K = complete_K(q.k2, q.kp2);
    q.kappa = complementary_K(u, n, q);
    q.T = 4 * quarter_period(q, r);
    // On even_dc the clock T of eq:proof_freq_sols is twice the motion's own period.
    q.period = q.kind.regime == Regime::even_dc ? q.T / 2 : q.T;
    q.Omega0 = 2 * pi / q.T;
    q.decay = (pi / 2) * q.kappa / K;  // κ Ω0/Ω_L without forming Ω_L/Ω0
    q.dc = q.kind.regime == Regime::even_dc ? q.Omega0 / q.zeta : 0.0;
}

// The continuum limit k = 1 (eq:spectral_sep): T infinite, κ = K'(1) = π/2.
void set_separatrix(SpectralParams& q, const Roots& R, double r) {
    set_amplitudes(q, R);
    q.Omega_L = frequency_scale(q, r);
    q.k = q.k2 = 1;
    q.kp2 = 0;
    q.T = q.period = inf;
    q.Omega0 = 0;
    q.kappa = complete_K_prime(1.0);
    q.decay = 0;
    q.dc = 0;
}

// (0,+1): x = sqrt(E/c2) cos(sqrt(2 c2) t), one harmonic; A1 is the squared amplitude.
void set_harmonic(SpectralParams& q) {
    const double c2 = q.quartic.c2;
    q.A1 = q.energy / c2;
    q.Omega_L = q.Omega0 = std::sqrt(2 * c2);
    q.k = q.k2 = 0;
    q.kp2 = 1;
    q.T = q.period = 2 * pi / q.Omega0;
    q.kappa = q.decay = inf;
    q.dc = 0;
}

// The normalized parameters q scaled back to the physical units of u: amplitudes from
// R where there are roots, frequencies by 2^el, times by 2^-el, positions by 2^es; k,
// k², k'², κ and the decay are pure numbers.
SpectralParams to_physical(const SpectralParams& q, const std::optional<Roots>& R, const Quartic& u,
                           const Units& n, double E_phys) {
    SpectralParams p = q;
    p.quartic = u;
    p.energy = E_phys;
    p.A0 = -2 * u.c4;
    p.zeta = std::sqrt(std::abs(p.A0));
    if (R) {
        p.A1 = R->physical.A1;
        p.A2 = R->physical.A2;
    } else {
        p.A1 = std::ldexp(q.A1, 2 * n.es);
    }
    p.Omega_L = n.physical_rate(q.Omega_L);
    p.T = n.physical_time(q.T);
    p.period = n.physical_time(q.period);
    p.Omega0 = n.physical_rate(q.Omega0);
    p.dc = n.physical_position(q.dc);
    return p;
}

// e^{-x}/(1 + e^{-2x}) = 1/(2 cosh x) and e^{-x}/(1 - e^{-2x}) = 1/(2 sinh x), which
// neither overflow nor lose digits for large x.
double half_sech(double x) {
    const double e = std::exp(-x);
    return e / (1 + e * e);
}
double half_csch(double x) { return std::exp(-x) / -std::expm1(-2 * x); }

bool periodic_series(const SpectralParams& p) {
    return p.kind.regime == Regime::odd || p.kind.regime == Regime::even_dc;
}

int first_harmonic(const SpectralParams& p) { return p.kind.regime == Regime::even_dc ? 2 : 1; }

// a b^j for 0 <= b < 1 and a > 0, without b^j underflowing before the product does.
double times_power(double a, double b, int j) {
    const double p = std::pow(b, j);
    if (p >= smallest_normal || b == 0) return a * p;
    return static_cast<double>(a * std::pow(static_cast<long double>(b), j));
}

// Where the coefficients come from the nome: k <= 1/sqrt2 on the odd branch, 1/k <=
// 1/sqrt2 on even_dc. There exp(-n decay) would multiply the rounding of decay by
// n decay (690 for n = 1 at k = 1e-300); above, decay <= π/2.
bool nome_branch(const SpectralParams& p) {
    return p.kind.regime == Regime::even_dc ? p.kp2 <= -1 : p.k2 <= p.kp2;
}

// The nome of k (odd) or of 1/k (even_dc).
Nome comb_nome(const SpectralParams& p) {
    if (p.kind.regime != Regime::even_dc) return small_modulus_nome(p.k2, p.kp2);
    const auto [m2, mp2] = detail::reciprocal_modulus(p);
    return small_modulus_nome(m2, mp2);
}

// Harmonic n's coefficient without its denominator 1 ± q^n: 4Ω0/ζ q^(n/2), on the odd
// branch as 4 a (Ω0/Ω_L) (sqrt(q)/k) q^((n-1)/2) with the amplitude a (4Ω0/ζ = 2πa/(K k)),
// which stays accurate where k and q underflow.
double nome_numerator(const SpectralParams& p, const Nome& q, int n) {
    if (p.kind.regime == Regime::even_dc) return times_power(4 * p.Omega0 / p.zeta, q.q, n / 2);
    const double first = 4 * detail::amplitude(p) * (p.Omega0 / p.Omega_L) * q.root_over_k;
    return times_power(first, q.q, (n - 1) / 2);
}

}  // namespace

namespace detail {

UnitParams build_params(const Quartic& u, const Units& n, double E, const Discriminant& d,
                        Classification kind, double E_phys) {
    if (kind.regime == Regime::equilibrium) return build_equilibrium(u, n, E, d, kind, E_phys, 0.0);
    const Quartic v = n.quartic(u);
    SpectralParams q = blank(v, E, kind);
    // ζ' = sqrt(2|c4'|), from the physical ζ (c4' may be subnormal).
    q.zeta = std::ldexp(std::sqrt(2 * std::abs(u.c4)), n.es - n.el);
    std::optional<Roots> R;
    if (u.c4 != 0 && d.sign >= 0) R = roots(u, n, v, E, d.root);
    switch (kind.regime) {
    case Regime::odd:
    case Regime::even_dc: set_periodic(q, u, n, *R, d.root, E_phys); break;
    case Regime::separatrix: set_separatrix(q, *R, d.root); break;
    case Regime::harmonic: set_harmonic(q); break;
    default:
        if (R) set_amplitudes(q, *R);  // unbound
        break;
    }
    return {n, to_physical(q, R, u, n, E_phys), q};
}

UnitParams build_equilibrium(const Quartic& u, const Units& n, double E, const Discriminant& d,
                             Classification kind, double E_phys, double x_rest) {
    const Quartic v = n.quartic(u);
    SpectralParams q = blank(v, E, kind);
    q.kind.regime = Regime::equilibrium;
    q.zeta = std::ldexp(std::sqrt(2 * std::abs(u.c4)), n.es - n.el);
    std::optional<Roots> R;
    if (u.c4 != 0 && d.sign >= 0) {
        R = roots(u, n, v, E, d.root);
        set_amplitudes(q, *R);
    } else if (u.c4 == 0 && u.c2 > 0) {
        q.A1 = E / v.c2;
    }
    q.dc = n.position(x_rest);
    SpectralParams p = to_physical(q, R, u, n, E_phys);
    p.dc = x_rest;
    return {n, p, q};
}

UnitParams canonical_params(const Quartic& u, double E) {
    const Classification kind = classify(u, E);
    const Units n = units_of_energy(u, E);
    const Quartic v = n.quartic(u);
    const double En = n.energy(E);
    // At the doubles that stand for the (-1,+1) barrier top and the (+1,-1) well bottom
    // the roots coincide: D = 0 there, whatever rounding left in c2² + 4 c4 E.
    const bool roots_meet = (kind.regime == Regime::separatrix && u.c4 < 0) ||
                            (kind.regime == Regime::equilibrium && u.c2 < 0);
    const Discriminant d = roots_meet ? Discriminant{} : discriminant(v, En);
    if (kind.regime != Regime::equilibrium) return build_params(u, n, En, d, kind, E);
    // The canonical rest point: the bottom of the right well, or the centre.
    const double rest =
        u.c2 < 0 ? n.physical_position(std::sqrt(roots(u, n, v, En, 0.0).normalized.A1)) : 0.0;
    return build_equilibrium(u, n, En, d, kind, E, rest);
}

namespace {

// D given in physical units, moved to the units of E.
Discriminant scaled_discriminant(const Units& n, double D) {
    const double value = std::ldexp(D, -4 * n.el);
    return {(D > 0) - (D < 0), value, std::sqrt(std::abs(value))};
}

}  // namespace

SpectralParams spectral_params(const Quartic& u, double E, double D, Classification kind) {
    const Units n = units_of_energy(u, E);
    return build_params(u, n, n.energy(E), scaled_discriminant(n, D), kind, E).physical;
}

SpectralParams spectral_params_from_root(const Quartic& u, double E, double r,
                                         Classification kind) {
    const Units n = units_of_energy(u, E);
    const double root = std::ldexp(r, -2 * n.el);
    const Discriminant d{r > 0 ? 1 : 0, root * root, root};
    return build_params(u, n, n.energy(E), d, kind, E).physical;
}

SpectralParams equilibrium_params(const Quartic& u, double E, double D, Classification kind,
                                  double x_rest) {
    const Units n = units_of_energy(u, E);
    return build_equilibrium(u, n, n.energy(E), scaled_discriminant(n, D), kind, E, x_rest)
        .physical;
}

ModulusPair reciprocal_modulus(const SpectralParams& p) {
    const double m2 = 1 / p.k2;
    return {m2, m2 <= 0.5 ? 1 - m2 : -p.kp2 / p.k2};
}

double amplitude(const SpectralParams& p) {
    if (p.A1 >= smallest_normal) return std::sqrt(p.A1);
    if (p.kind.regime == Regime::harmonic)
        return std::sqrt(std::max(p.energy, 0.0)) / std::sqrt(p.quartic.c2);
    if (p.k > 0 && p.zeta > 0 && std::isfinite(p.Omega_L)) return p.k * p.Omega_L / p.zeta;
    return std::sqrt(p.A1);
}

}  // namespace detail

Amplitudes amplitudes(const Quartic& u, double E) {
    detail::check_quartic("quartic::core::amplitudes", u);
    const auto refuse = [&](const char* why) {
        return detail::domain_error("quartic::core::amplitudes", why, "; got c4 =", u.c4,
                                    ", c2 =", u.c2, ", E =", E);
    };
    if (u.c4 == 0 || !std::isfinite(E)) throw refuse("needs c4 != 0 and c2^2 + 4 c4 E >= 0");
    const Units n = detail::units_of_energy(u, E);
    const Quartic v = n.quartic(u);
    const Discriminant d = detail::discriminant(v, n.energy(E));
    if (d.sign < 0) throw refuse("needs c4 != 0 and c2^2 + 4 c4 E >= 0");
    const Amplitudes a = roots(u, n, v, n.energy(E), d.root).physical;
    if (!std::isfinite(a.A1) || !std::isfinite(a.A2) || !std::isfinite(a.A1_minus_A2))
        throw refuse("overflow: the roots leave the doubles");
    return a;
}

SpectralParams spectral_params(const Quartic& u, double E) {
    return detail::canonical_params(u, E).physical;
}

std::vector<std::string_view> overflowing_fields(const SpectralParams& p) {
    std::vector<std::string_view> out;
    const Regime r = p.kind.regime;
    if (r == Regime::unbound) return out;
    const auto need = [&](std::string_view name, double value) {
        if (!std::isfinite(value)) out.push_back(name);
    };
    const bool quartic = p.quartic.c4 != 0;
    need("A0", p.A0);
    if (quartic || p.quartic.c2 > 0) need("A1", p.A1);
    if (quartic) need("A2", p.A2);
    need("zeta", p.zeta);
    if (r != Regime::equilibrium) {
        need("Omega_L", p.Omega_L);
        need("k", p.k);
        if (r != Regime::separatrix) {
            need("T", p.T);
            need("period", p.period);
            need("Omega0", p.Omega0);
        }
        if (r != Regime::harmonic) need("kappa", p.kappa);
    }
    need("dc", p.dc);
    return out;
}

Kind harmonic_kind(const SpectralParams& p) {
    return p.kind.spectral_class == 2 ? Kind::sin : Kind::cos;
}

double harmonic_coefficient(const SpectralParams& p, int n) {
    if (n < 1)
        throw detail::domain_error("quartic::core::harmonic_coefficient",
                                   "needs n >= 1; got n =", double(n));
    if (p.kind.regime == Regime::harmonic) return n == 1 ? detail::amplitude(p) : 0.0;
    if (!periodic_series(p) || (n - first_harmonic(p)) % 2 != 0) return 0.0;
    // eq:proof_freq_sols: c_n = 2Ω0/(ζ cosh(n decay)), s_n = 2Ω0/(ζ sinh(n decay)), i.e.
    // 4Ω0/ζ q^(n/2)/(1 ± q^n) in the nome q = e^{-2 decay} (DLMF 22.11).
    const bool sine = harmonic_kind(p) == Kind::sin;
    if (!nome_branch(p)) {
        const double x = n * p.decay;
        return 4 * p.Omega0 / p.zeta * (sine ? half_csch(x) : half_sech(x));
    }
    const Nome q = comb_nome(p);
    const double qn = std::pow(q.q, n);
    return nome_numerator(p, q, n) / (sine ? 1 - qn : 1 + qn);
}

double line_envelope(const SpectralParams& p, double frequency) {
    const Regime r = p.kind.regime;
    const int cls = p.kind.spectral_class;
    if ((r != Regime::odd && r != Regime::even_dc) || cls == 0 || !(p.Omega0 > 0)) return 0;
    const double x = std::abs(p.decay * frequency / p.Omega0);  // κΩ/Ω_L
    const double e = std::exp(-x);
    double kernel;  // 1/cosh x = 2e/(1 + e²), 1/sinh x = 2e/(1 - e²)
    if (cls == 1)
        kernel = 2 * e / (1 + e * e);
    else
        kernel = x == 0 ? std::numeric_limits<double>::infinity() : 2 * e / -std::expm1(-2 * x);
    return 2 * p.Omega0 / p.zeta * kernel;
}

double tail_bound(const SpectralParams& p, int n) {
    if (p.kind.regime == Regime::harmonic) return n <= 1 ? detail::amplitude(p) : 0.0;
    if (!periodic_series(p)) return 0.0;
    n = std::max(n, first_harmonic(p));
    if ((n - first_harmonic(p)) % 2 != 0) ++n;
    const bool sine = harmonic_kind(p) == Kind::sin;
    double bound = 0;
    if (nome_branch(p)) {
        // c_m <= numerator_m, s_m <= numerator_m/(1 - q^n) for m >= n; the numerators
        // fall by q from one to the next.
        const Nome q = comb_nome(p);
        bound = nome_numerator(p, q, n) / (1 - q.q);
        if (sine) bound /= 1 - std::pow(q.q, n);
    } else {
        // 1/cosh x <= 2e^{-x}, 1/sinh x <= 2e^{-x}/(1 - e^{-2 decay}) for x >= decay.
        const double gap = -std::expm1(-2 * p.decay);  // 1 - e^{-2 decay}
        bound = 4 * p.Omega0 / p.zeta * std::exp(-n * p.decay) / gap;
        if (sine) bound /= gap;
    }
    // Far down the comb the bound is tight (cosh x = e^x/2 in double): a margin far
    // above rounding keeps it a bound on the computed coefficients too.
    return bound * (1 + 1e-12);
}

std::vector<Harmonic> harmonics(const SpectralParams& p, double tol) {
    if (!(tol >= 0) || !std::isfinite(tol))
        throw detail::domain_error("quartic::core::harmonics", "needs a finite tol >= 0; got", tol);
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
