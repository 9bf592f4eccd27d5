#include "core/motion.hpp"

#include <algorithm>
#include <cmath>

#include "core/detail/invariants.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"
#include "core/elliptic.hpp"
#include "core/separatrix.hpp"

namespace quartic::core {
namespace {

constexpr const char* from_state_fn = "quartic::core::Motion::from_state";

int sgn(double a) { return (a > 0) - (a < 0); }
// The direction of a velocity for a phase: at a turning point (v = 0) either branch
// names the same state, but a zero would erase the amplitude of the phase point.
int direction(double v) { return v < 0 ? -1 : 1; }

// At rest where U' = 2x (c2 + 2 c4 x²) vanishes: the constant x(t) = x0 is the motion.
bool rests_at_stationary_point(const Quartic& u, const detail::StateInvariants& s, double x0,
                               double v0)
{
    if (v0 != 0) return false;
    if (x0 == 0) return true;
    if (u.c4 == 0) return u.c2 == 0;  // U = 0: every point
    return s.w == 0;                  // x0² = -c2/(2 c4) exactly: a well bottom or barrier top
}

// The regime of the motion through a state, from its exact invariants: the state says
// exactly which side of a separatrix it is on, so nothing is rounded to one.
Regime state_regime(const Quartic& u, const detail::StateInvariants& s, double x0, double v0)
{
    if (rests_at_stationary_point(u, s, x0, v0)) return Regime::equilibrium;
    if (u.c4 == 0) return u.c2 > 0 ? Regime::harmonic : Regime::unbound;
    if (u.c4 > 0) {
        if (s.E > 0) return Regime::odd;
        return s.E == 0 ? Regime::separatrix : Regime::even_dc;
    }
    // c4 < 0: bound only inside the (-1,+1) barriers (w > 0 there: x0² < c2/(2|c4|)).
    if (u.c2 <= 0 || s.w <= 0 || s.D < 0) return Regime::unbound;
    return s.D == 0 ? Regime::separatrix : Regime::odd;
}

[[noreturn]] void throw_unbound(const Quartic& u, const detail::StateInvariants& s, double x0,
                                double v0)
{
    const bool outside = u.c4 < 0 && u.c2 > 0 && s.w <= 0 && s.D >= 0;
    throw detail::domain_error(from_state_fn, "the motion through (x0, v0) = (", x0, ",", v0,
                               ") is unbound", outside ? "(it starts outside the barriers)" : "",
                               "; E =", s.E, "for U = c4 x^4 + c2 x^2 with c4 =", u.c4,
                               "and c2 =", u.c2);
}

// d1 = x0² - A1 and d2 = x0² - A2 = (w ∓ sqrt D)/(2 c4): the one free of cancellation
// directly, the other from d1 d2 = v0²/A0 (v² = A0 (x² - A1)(x² - A2)).
struct Differences {
    double d1 = 0;
    double d2 = 0;
};

Differences differences(const Quartic& u, const detail::StateInvariants& s, double v0)
{
    const double r = std::sqrt(std::max(s.D, 0.0));
    const double product = -(v0 * v0) / (2 * u.c4);
    Differences d;
    if (s.w >= 0) {
        d.d2 = (s.w + r) / (2 * u.c4);
        d.d1 = d.d2 != 0 ? product / d.d2 : 0.0;
    } else {
        d.d1 = (s.w - r) / (2 * u.c4);
        d.d2 = d.d1 != 0 ? product / d.d1 : 0.0;
    }
    return d;
}

double root(double a) { return std::sqrt(std::max(a, 0.0)); }

// F at the point (c, s) of a circle of radius hypot(s, c).
double F_at_point(double s, double c, double k2, double kp2)
{
    const double r = std::hypot(s, c);
    return incomplete_F_at(s / r, c / r, k2, kp2);
}

// Where a state sits on the canonical motion: x(t) = sign * canonical(t + shift).
struct Placement {
    double shift = 0;
    int sign = 1;
};

// x = a cos(Ω0 (t + t0)): cos(Ω0 t0) ∝ x0, sin(Ω0 t0) ∝ -v0/Ω0.
Placement place_harmonic(const SpectralParams& p, double x0, double v0)
{
    return {std::atan2(-v0 / p.Omega0, x0) / p.Omega0, 1};
}

// The asinh forms, well conditioned from the top of the sech to the ends of the tanh.
Placement place_on_separatrix(const SpectralParams& p, double x0, double v0)
{
    const double a = std::sqrt(p.A1);
    if (p.kind.spectral_class == 1) {
        // x = sign sqrt(A1) sech(Ω_L (t + t0)), sign = sgn x0:
        // sinh(Ω_L t0) = -sign v0 sqrt(A1)/(Ω_L x0²).
        const int sign = sgn(x0);
        return {std::asinh(-sign * v0 * a / (p.Omega_L * x0 * x0)) / p.Omega_L, sign};
    }
    // x = sign sqrt(A1) tanh(Ω_L (t + t0)), sign = sgn v0: sech² = |v0|/(sqrt(A1) Ω_L),
    // sinh(Ω_L t0) = sign x0 sqrt(Ω_L/(sqrt(A1) |v0|)).
    const int sign = sgn(v0);
    return {std::asinh(sign * x0 * std::sqrt(p.Omega_L / (a * std::abs(v0)))) / p.Omega_L, sign};
}

// Ω_L t0 = F(φ, k) with φ = am(Ω_L t0) from the stable differences d1, d2.
Placement place_periodic(const Quartic& u, const detail::StateInvariants& s,
                         const SpectralParams& p, double x0, double v0)
{
    const Differences d = differences(u, s, v0);
    if (p.kind.regime == Regime::even_dc) {
        // x = sign sqrt(A1) dn(k Ω_L (t + t0), 1/k) (eq:jacobi_sols) with sign = sgn x0:
        // sin²ψ = -d1/(A1 - A2), cos²ψ = d2/(A1 - A2), ψ = am(k Ω_L t0, 1/k).
        const double spsi = -sgn(x0) * direction(v0) * root(-d.d1);
        const double F = F_at_point(spsi, root(d.d2), (p.A1 - p.A2) / p.A1, p.A2 / p.A1);
        return {F / (p.zeta * std::sqrt(p.A1)), sgn(x0)};
    }
    if (p.kind.spectral_class == 1) {
        // x = sqrt(A1) cn(Ω_L (t + t0), k): cos φ ∝ x0, sin φ ∝ -sgn(v0) sqrt(A1 - x0²).
        return {F_at_point(-direction(v0) * root(-d.d1), x0, p.k2, p.kp2) / p.Omega_L, 1};
    }
    // x = sqrt(A1) sn(Ω_L (t + t0), k): sin φ ∝ x0, cos φ ∝ sgn(v0) sqrt(A1 - x0²).
    return {F_at_point(x0, direction(v0) * root(-d.d1), p.k2, p.kp2) / p.Omega_L, 1};
}

Placement place(const Quartic& u, const detail::StateInvariants& s, const SpectralParams& p,
                double x0, double v0)
{
    switch (p.kind.regime) {
    case Regime::harmonic: return place_harmonic(p, x0, v0);
    case Regime::separatrix: return place_on_separatrix(p, x0, v0);
    default: return place_periodic(u, s, p, x0, v0);
    }
}

}  // namespace

Motion Motion::canonical(const Quartic& u, double E, double tol)
{
    Motion m;
    m.params_ = spectral_params(u, E);
    switch (m.regime()) {
    case Regime::unbound:
        throw detail::domain_error("quartic::core::Motion::canonical", "the motion at E =", E,
                                   "is unbound for U = c4 x^4 + c2 x^2 with c4 =", u.c4,
                                   "and c2 =", u.c2);
    case Regime::equilibrium: m.rest_ = m.params_.dc; break;
    case Regime::separatrix: break;
    default: m.series_.emplace(m.params_, tol);
    }
    return m;
}

Motion Motion::from_state(const Quartic& u, double x0, double v0, double tol)
{
    detail::check_quartic(from_state_fn, u);
    if (!std::isfinite(x0) || !std::isfinite(v0))
        throw detail::domain_error(from_state_fn, "needs a finite state; got (x0, v0) = (", x0,
                                   ",", v0, ")");
    const detail::StateInvariants s = detail::state_invariants(u, x0, v0);
    if (!std::isfinite(s.E) || !std::isfinite(s.D))
        throw detail::domain_error(from_state_fn, "overflow in the energy of (x0, v0) = (", x0,
                                   ",", v0, ")");
    Classification kind;
    kind.archetype = archetype_of(u);
    kind.spectral_class = u.c4 > 0 ? 1 : u.c4 < 0 ? 2 : 0;
    kind.regime = state_regime(u, s, x0, v0);

    Motion m;
    switch (kind.regime) {
    case Regime::unbound: throw_unbound(u, s, x0, v0);
    case Regime::equilibrium:
        m.params_ = detail::equilibrium_params(u, s.E, s.D, kind, x0);
        m.rest_ = x0;
        return m;
    default: break;
    }
    m.params_ = detail::spectral_params(u, s.E, s.D, kind);
    const Placement at = place(u, s, m.params_, x0, v0);
    m.shift_ = at.shift;
    m.sign_ = at.sign;
    if (kind.regime != Regime::separatrix) m.series_.emplace(m.params_, tol);
    return m;
}

double Motion::position(double t) const
{
    switch (regime()) {
    case Regime::equilibrium: return rest_;
    case Regime::separatrix: return sign_ * separatrix_closed_form(params_, t + shift_);
    default: return sign_ * series_->value(std::remainder(t, params_.T) + shift_);
    }
}

double Motion::velocity(double t) const
{
    switch (regime()) {
    case Regime::equilibrium: return 0.0;
    case Regime::separatrix:
        return sign_ * separatrix_closed_form_derivative(params_, t + shift_);
    default: return sign_ * series_->derivative(std::remainder(t, params_.T) + shift_);
    }
}

}  // namespace quartic::core
