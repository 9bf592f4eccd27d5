// SPDX-License-Identifier: BSD-3-Clause
#include "core/motion.hpp"

#include <algorithm>
#include <cmath>

#include "core/detail/invariants.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/period.hpp"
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
                               double v0) {
    if (v0 != 0) return false;
    if (x0 == 0) return true;
    if (u.c4 == 0) return u.c2 == 0;  // U = 0: every point
    return s.w == 0;                  // x0² = -c2/(2 c4) exactly: a well bottom or barrier top
}

// The regime of the motion through a state, from the signs of u and the exact
// invariants of the state (in normalized units): the state says exactly which side of
// a separatrix it is on, so nothing is rounded to one.
Regime state_regime(const Quartic& u, const detail::StateInvariants& s, double x0, double v0) {
    if (rests_at_stationary_point(u, s, x0, v0)) return Regime::equilibrium;
    if (u.c4 == 0) return u.c2 > 0 ? Regime::harmonic : Regime::unbound;
    if (u.c4 > 0) {
        if (s.E_sign > 0) return Regime::odd;
        return s.E_sign == 0 ? Regime::separatrix : Regime::even_dc;
    }
    // c4 < 0: bound only inside the (-1,+1) barriers (w > 0 there: x0² < c2/(2|c4|)).
    if (u.c2 <= 0 || s.w <= 0 || s.D_sign < 0) return Regime::unbound;
    return s.D_sign == 0 ? Regime::separatrix : Regime::odd;
}

[[noreturn]] void throw_unbound(const Quartic& u, const detail::StateInvariants& s, double E,
                                double x0, double v0) {
    const bool outside = u.c4 < 0 && u.c2 > 0 && s.w <= 0 && s.D_sign >= 0;
    throw detail::domain_error(from_state_fn, "the motion through (x0, v0) = (", x0, ",", v0,
                               ") is unbound", outside ? "(it starts outside the barriers)" : "",
                               "; E =", E, "for U = c4 x^4 + c2 x^2 with c4 =", u.c4,
                               "and c2 =", u.c2);
}

// d1 = x0² - A1 and d2 = x0² - A2, from 2 c4 d1 = w - sqrt D, 2 c4 d2 = w + sqrt D
// (v² = A0 (x² - A1)(x² - A2)): the one free of cancellation directly, the other from
// d1 d2 = -v0²/(2 c4) as v0 (v0/(w ± sqrt D)), which neither divides by c4 (it may
// underflow in normalized units) nor squares v0 (it may underflow at a well bottom).
// d2 is only formed where it is needed (even_dc, c4 of order one).
struct Differences {
    double d1 = 0;
    double d2 = 0;
};

Differences differences(const Quartic& v, const detail::StateInvariants& s, double w0,
                        bool need_d2) {
    const double r = s.root_D;
    Differences d;
    if (s.w >= 0) {
        d.d1 = s.w + r != 0 ? -w0 * (w0 / (s.w + r)) : 0.0;
        if (need_d2) d.d2 = (s.w + r) / (2 * v.c4);
    } else {
        d.d1 = (s.w - r) / (2 * v.c4);
        d.d2 = w0 * (w0 / (r - s.w));
    }
    return d;
}

double root(double a) { return std::sqrt(std::max(a, 0.0)); }

// F at the point (c, s) of a circle of radius hypot(s, c).
double F_at_point(double s, double c, double k2, double kp2) {
    const double r = std::hypot(s, c);
    return incomplete_F_at(s / r, c / r, k2, kp2);
}

// Where a state sits on the canonical motion: x(t) = sign * canonical(t + shift).
struct Placement {
    double shift = 0;
    int sign = 1;
};

// x = a cos(Ω0 (t + t0)): cos(Ω0 t0) ∝ x0, sin(Ω0 t0) ∝ -v0/Ω0.
Placement place_harmonic(const SpectralParams& p, double x0, double v0) {
    return {std::atan2(-v0 / p.Omega0, x0) / p.Omega0, 1};
}

// asinh(a b) for a product that may overflow: ln(2|ab|) = ln 2|a| + ln|b| beyond 1e150,
// where asinh z = ln 2z to double precision.
double asinh_of_product(double a, double b) {
    const double z = a * b;
    if (std::abs(z) < 1e150) return std::asinh(z);
    return std::copysign(std::log(2 * std::abs(a)) + std::log(std::abs(b)), z);
}

// The asinh forms, well conditioned from the top of the sech to the ends of the tanh.
Placement place_on_separatrix(const SpectralParams& p, double x0, double v0) {
    const double a = std::sqrt(p.A1);
    if (p.kind.spectral_class == 1) {
        // x = sign sqrt(A1) sech(Ω_L (t + t0)), sign = sgn x0:
        // sinh(Ω_L t0) = -sign v0 sqrt(A1)/(Ω_L x0²).
        const int sign = sgn(x0);
        return {asinh_of_product(-sign * v0 / (p.Omega_L * x0), a / x0) / p.Omega_L, sign};
    }
    // x = sign sqrt(A1) tanh(Ω_L (t + t0)), sign = sgn v0: sech² = |v0|/(sqrt(A1) Ω_L),
    // sinh(Ω_L t0) = sign x0 sqrt(Ω_L/(sqrt(A1) |v0|)).
    const int sign = sgn(v0);
    return {
        asinh_of_product(sign * x0, std::sqrt(p.Omega_L / a) / std::sqrt(std::abs(v0))) / p.Omega_L,
        sign};
}

// Ω_L t0 = F(φ, k) with φ = am(Ω_L t0) from the stable differences d1, d2.
Placement place_periodic(const Quartic& v, const detail::StateInvariants& s,
                         const SpectralParams& p, double x0, double v0) {
    const bool even = p.kind.regime == Regime::even_dc;
    const Differences d = differences(v, s, v0, even);
    if (even) {
        // x = sign sqrt(A1) dn(k Ω_L (t + t0), 1/k) (eq:jacobi_sols) with sign = sgn x0:
        // sin²ψ = -d1/(A1 - A2), cos²ψ = d2/(A1 - A2), ψ = am(k Ω_L t0, 1/k).
        const double spsi = -sgn(x0) * direction(v0) * root(-d.d1);
        const auto [m2, mp2] = detail::reciprocal_modulus(p);
        const double F = F_at_point(spsi, root(d.d2), m2, mp2);
        return {F / (p.zeta * std::sqrt(p.A1)), sgn(x0)};
    }
    if (p.kind.spectral_class == 1) {
        // x = sqrt(A1) cn(Ω_L (t + t0), k): cos φ ∝ x0, sin φ ∝ -sgn(v0) sqrt(A1 - x0²).
        return {F_at_point(-direction(v0) * root(-d.d1), x0, p.k2, p.kp2) / p.Omega_L, 1};
    }
    // x = sqrt(A1) sn(Ω_L (t + t0), k): sin φ ∝ x0, cos φ ∝ sgn(v0) sqrt(A1 - x0²).
    return {F_at_point(x0, direction(v0) * root(-d.d1), p.k2, p.kp2) / p.Omega_L, 1};
}

// In normalized units (v, s, p, y0, w0 all normalized).
Placement place(const Quartic& v, const detail::StateInvariants& s, const SpectralParams& p,
                double y0, double w0) {
    switch (p.kind.regime) {
    case Regime::harmonic: return place_harmonic(p, y0, w0);
    case Regime::separatrix: return place_on_separatrix(p, y0, w0);
    default: return place_periodic(v, s, p, y0, w0);
    }
}

bool finite_positive(double a) { return std::isfinite(a) && a > 0; }

// The motion must fit the doubles in physical units: a finite period and rate, a
// finite series and velocity series (or a finite separatrix amplitude and speed).
bool representable(const SpectralParams& p, const std::optional<SpectralSeries>& series,
                   double amplitude) {
    if (p.kind.regime == Regime::separatrix)
        return finite_positive(p.Omega_L) && std::isfinite(amplitude * p.Omega_L);
    if (!finite_positive(p.T) || !finite_positive(p.Omega0) || !series) return false;
    double sum = std::abs(series->dc());
    int n_max = 1;
    for (const Harmonic& h : series->terms()) {
        sum += std::abs(h.coefficient);
        n_max = h.n;
    }
    return std::isfinite(sum) && std::isfinite(sum * n_max * p.Omega0);
}

}  // namespace

void Motion::assemble(const detail::UnitParams& built, double tol) {
    params_ = built.physical;
    normalized_ = built.normalized;
    es_ = built.units.es;
    el_ = built.units.el;
    if (regime() == Regime::equilibrium) {
        rest_ = params_.dc;
        return;
    }
    if (regime() != Regime::separatrix)
        series_.emplace(SpectralSeries(normalized_, tol).rescaled(es_, el_));
    const double amplitude = std::ldexp(std::sqrt(normalized_.A1), es_);
    if (!representable(params_, series_, amplitude))
        throw detail::domain_error("quartic::core::Motion", "the motion at E =", params_.energy,
                                   "for U = c4 x^4 + c2 x^2 with c4 =", params_.quartic.c4,
                                   "and c2 =", params_.quartic.c2, "leaves the doubles: amplitude",
                                   amplitude, ", period", params_.T, ", rate", params_.Omega_L);
}

Motion Motion::canonical(const Quartic& u, double E, double tol) {
    const detail::UnitParams built = detail::canonical_params(u, E);
    if (built.physical.kind.regime == Regime::unbound)
        throw detail::domain_error("quartic::core::Motion::canonical", "the motion at E =", E,
                                   "is unbound for U = c4 x^4 + c2 x^2 with c4 =", u.c4,
                                   "and c2 =", u.c2);
    Motion m;
    m.assemble(built, tol);
    return m;
}

Motion Motion::from_state(const Quartic& u, double x0, double v0, double tol) {
    detail::check_quartic(from_state_fn, u);
    if (!std::isfinite(x0) || !std::isfinite(v0))
        throw detail::domain_error(from_state_fn, "needs a finite state; got (x0, v0) = (", x0, ",",
                                   v0, ")");
    // Everything in power-of-two units where the motion has amplitude and rate of order
    // one (detail/units.hpp); the state's invariants there are exact.
    const detail::Units n = detail::units_of_state(u, x0, v0);
    const Quartic v = n.quartic(u);
    const double y0 = n.position(x0), w0 = n.velocity(v0);
    const detail::StateInvariants s = detail::state_invariants(v, y0, w0);
    const double E = n.physical_energy(s.E);
    if (!std::isfinite(E))
        throw detail::domain_error(from_state_fn, "the energy of (x0, v0) = (", x0, ",", v0,
                                   ") overflows a double: E =", E);
    Classification kind;
    kind.archetype = archetype_of(u);
    kind.spectral_class = u.c4 > 0 ? 1 : u.c4 < 0 ? 2 : 0;
    kind.regime = state_regime(u, s, x0, v0);
    const detail::Discriminant d{s.D_sign, s.D, s.root_D};
    if (u.c4 > 0 && s.E == 0 && s.E_sign != 0)
        throw detail::domain_error(from_state_fn, "the state (x0, v0) = (", x0, ",", v0,
                                   ") lies closer to the separatrix E = 0 than doubles resolve "
                                   "(its energy, of sign",
                                   double(s.E_sign), ", underflows)");

    Motion m;
    switch (kind.regime) {
    case Regime::unbound: throw_unbound(u, s, E, x0, v0);
    case Regime::equilibrium:
        m.assemble(detail::build_equilibrium(u, n, s.E, d, kind, E, x0), tol);
        return m;
    default: break;
    }
    const detail::UnitParams built = detail::build_params(u, n, s.E, d, kind, E);
    const Placement at = place(v, s, built.normalized, y0, w0);
    if (!std::isfinite(at.shift))
        throw detail::domain_error(from_state_fn, "the state (x0, v0) = (", x0, ",", v0,
                                   ") has no finite time shift on its motion");
    m.assemble(built, tol);
    m.shift_ = n.physical_time(at.shift);
    m.sign_ = at.sign;
    return m;
}

double Motion::extent() const {
    if (regime() == Regime::equilibrium) return std::abs(rest_);
    return std::ldexp(detail::amplitude(normalized_), es_);
}

double Motion::series_time(double t) const { return detail::reduced_time(t, params_.T) + shift_; }

double Motion::position(double t) const {
    switch (regime()) {
    case Regime::equilibrium: return rest_;
    case Regime::separatrix: {
        // In the normalized units, where sqrt(A1) and Ω_L are of order one.
        const double tau = std::ldexp(t + shift_, el_);
        return sign_ * std::ldexp(separatrix_closed_form(normalized_, tau), es_);
    }
    default: return sign_ * series_->value(series_time(t));
    }
}

double Motion::velocity(double t) const {
    switch (regime()) {
    case Regime::equilibrium: return 0.0;
    case Regime::separatrix: {
        const double tau = std::ldexp(t + shift_, el_);
        return sign_ * std::ldexp(separatrix_closed_form_derivative(normalized_, tau), es_ + el_);
    }
    default: return sign_ * series_->derivative(series_time(t));
    }
}

}  // namespace quartic::core
