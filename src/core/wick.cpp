// SPDX-License-Identifier: BSD-3-Clause
// The Wick rotation t → iτ of the bound motions (docs/design.md §2, "Wick rotation to
// imaginary time"; DLMF 22.6(iv), Jacobi's imaginary transformation).
#include "core/wick.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

// g++ 12 can warn -Wmaybe-uninitialized inside odeint's runge_kutta4 with a std::array
// state; the warning is false (docs/design.md §2). Silenced around odeint only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/math/policies/policy.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"

namespace quartic::core {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Boost's Jacobi functions without the promotion to long double (~0.3 µs a call against
// ~2 µs, docs/design.md §2).
using Fast = boost::math::policies::policy<boost::math::policies::promote_double<false>>;

struct Jacobi {
    double sn = 0, cn = 1, dn = 1;
};

// The descending AGM of A&S 16.4 from a0 = 1, b0 = mc, c0 = m, to c_N below ε.
struct Agm {
    std::array<double, 64> a{}, b{}, c{};
    std::size_t n = 0;
};
Agm agm(double m, double mc) {
    Agm g;
    g.a[0] = 1;
    g.b[0] = mc;
    g.c[0] = m;
    while (g.n + 1 < g.a.size() && std::abs(g.c[g.n]) > std::numeric_limits<double>::epsilon()) {
        const std::size_t i = g.n++;
        g.a[i + 1] = (g.a[i] + g.b[i]) / 2;
        g.b[i + 1] = std::sqrt(g.a[i] * g.b[i]);
        g.c[i + 1] = (g.a[i] - g.b[i]) / 2;
    }
    return g;
}

// χ - asin(r sin χ) for |χ| <= π and r = c1/a1 = (1 - mc)/(1 + mc), without the
// cancellation of the two near r = 1: with θ = asin(r sin χ), cos θ = Q =
// hypot(√(1 - r²), r cos χ) (1 - r² = b1²/a1², exact from mc), sin(χ - θ) =
// sin χ (Q - r cos χ), Q - r cos χ formed as (1 - r²)/(Q + r cos χ) where cos χ >= 0,
// and cos(χ - θ) = cos χ Q + r sin²χ; χ - θ lies in (-π, π].
double last_landen_step(const Agm& g, double chi) {
    const double r = g.c[1] / g.a[1], root = g.b[1] / g.a[1];
    const double s = std::sin(chi), c = std::cos(chi);
    const double Q = std::hypot(root, r * c);
    const double gap = c >= 0 ? root * root / (Q + r * c) : Q - r * c;
    return std::atan2(s * gap, c * Q + r * s * s);
}

// sn and cn by the descending AGM started from b0 = mc: φ_N = 2^N a_N u,
// φ_{n-1} = (φ_n + asin(c_n/a_n sin φ_n))/2, sn = sin φ_0, cn = cos φ_0. Where φ_0 > π/4
// (toward the pole u = K) cos φ_0 loses its digits: cn ≈ mc (K - u) is small (near the
// harmonic limit mc = k ~ 1e-5) while φ_0 carries an absolute error, and the last step
// adds φ_1 > π/2 to an asin near π - φ_1 (2e-10 relative at 0.999 τ*, ε = 1e-10). There
// the recurrence runs on χ_n = 2^n π/2 - φ_n instead, exact rewritings: χ_N = 2^N (π/2 -
// a_N u) (one fma against π/2 in two parts), χ_{n-1} = (χ_n + asin(c_n/a_n sin χ_n))/2
// for n >= 2 (2^n π/2 a multiple of 2π), χ_0 = (χ_1 - asin(c_1/a_1 sin χ_1))/2 by
// last_landen_step, and cn = sin χ_0, sn = cos χ_0.
Jacobi jacobi_agm(double u, double m, double mc) {
    const Agm g = agm(m, mc);
    const std::size_t n = g.n;
    double phi = std::ldexp(g.a[n] * u, int(n));
    for (std::size_t i = n; i >= 1; --i)
        phi = (phi + std::asin(g.c[i] / g.a[i] * std::sin(phi))) / 2;
    if (!(phi > std::numbers::pi / 4) || n == 0) return {std::sin(phi), std::cos(phi), 1};
    constexpr double half_pi_hi = std::numbers::pi / 2;
    constexpr double half_pi_lo = 6.123233995736766e-17;  // π/2 - half_pi_hi
    double chi = std::ldexp(std::fma(-g.a[n], u, half_pi_hi) + half_pi_lo, int(n));
    for (std::size_t i = n; i >= 2; --i)
        chi = (chi + std::asin(g.c[i] / g.a[i] * std::sin(chi))) / 2;
    chi = std::abs(chi) <= std::numbers::pi
              ? last_landen_step(g, chi) / 2
              : (chi - std::asin(g.c[1] / g.a[1] * std::sin(chi))) / 2;
    return {std::cos(chi), std::sin(chi), 1};
}

// sn, cn, dn(u, m) for the modulus m with complement mc = sqrt(1 - m²) given separately.
// Boost's jacobi_elliptic forms the complement itself from m (sqrt(2(1-m) - (1-m)²)),
// which for m near 1 carries the rounding of m divided by mc²: at mc = 7e-4 ((+1,+1) at
// ε = 1e-6, where the image has m = k' and mc = k) the pole K(m) moves by 2e-10: measured
// against mpmath, 4.5e-11 relative at 0.9τ* and 1.2e-8 at 0.999τ*. Below mc = 1/2 the
// arithmetic-geometric mean of A&S 16.4 (the algorithm Boost uses) is therefore started
// from the exact complement b0 = mc instead: 4.3e-14 and 1.7e-12 there.
// dn is formed as sqrt(mc² + m² cn²) in both cases: Boost 1.74's dn is wrong near odd
// multiples of K (up to 15% at 1 - k = 1e-12, docs/design.md §2), which is where the
// image's pole lies.
Jacobi jacobi(double u, double m, double mc) {
    Jacobi j;
    if (mc >= 0.5) {
        j.sn = boost::math::jacobi_elliptic(m, u, &j.cn, &j.dn, Fast());
    } else {
        j = jacobi_agm(u, m, mc);
    }
    j.dn = std::sqrt(mc * mc + m * m * j.cn * j.cn);
    return j;
}

// The modulus whose functions the image takes and its complement, and the factor g of
// the argument g τ: class 1 and 2, modulus k' (complement k), g = Ω_L; even_dc, modulus
// k1' = sqrt(1 - 1/k²) (complement 1/k), g = kΩ_L = ζ sqrt(A1).
struct ImageModulus {
    double m = 0, mc = 0, g = 0;
};
ImageModulus image_modulus(const SpectralParams& p) {
    if (p.kind.regime == Regime::even_dc) {
        const detail::ModulusPair r = detail::reciprocal_modulus(p);
        return {std::sqrt(r.mp2), std::sqrt(r.m2), p.k * p.Omega_L};
    }
    return {std::sqrt(p.kp2), p.k, p.Omega_L};
}

bool periodic(Regime r) {
    return r == Regime::odd || r == Regime::even_dc || r == Regime::harmonic;
}

}  // namespace

double tau_star(const SpectralParams& p) {
    switch (p.kind.regime) {
    case Regime::odd:
    case Regime::even_dc:
    case Regime::separatrix: return p.kappa / p.Omega_L;
    case Regime::harmonic: return inf;
    default: return nan;
    }
}

Archetype image_archetype(Archetype real, WickBranch branch) {
    return branch == WickBranch::bounce ? Archetype{-real.sigma, -real.gamma}
                                        : Archetype{real.sigma, -real.gamma};
}

WickImage wick_image(const Quartic& u, double E, std::optional<WickBranch> branch) {
    const char* fn = "quartic::core::wick_image";
    WickImage w;
    w.real = spectral_params(u, E);
    const SpectralParams& p = w.real;
    if (!periodic(p.kind.regime))
        throw detail::domain_error(fn, "needs a bound periodic motion (a period and a spectrum);",
                                   "the", std::string(to_string(p.kind.regime)).c_str(),
                                   "regime at E =", E, "with c4 =", u.c4, "c2 =", u.c2, "has none");
    const WickBranch own = p.kind.spectral_class == 2 ? WickBranch::transit : WickBranch::bounce;
    w.branch = branch.value_or(own);
    if (p.kind.regime != Regime::harmonic && w.branch != own)
        throw detail::domain_error(
            fn,
            own == WickBranch::bounce
                ? "the canonical motion of class 1 is even: its image is a bounce; got c4 ="
                : "the canonical motion of class 2 is odd: its image is a transit; got c4 =",
            u.c4);
    const double a = detail::amplitude(p);
    if (w.branch == WickBranch::bounce) {
        w.image = {-u.c4, -u.c2};
        w.image_energy = -E;
        w.q0 = a;
        w.v0 = 0;
    } else {
        w.image = {u.c4, -u.c2};
        w.image_energy = E;
        w.q0 = 0;
        w.v0 = std::sqrt(2 * E);
    }
    w.tau_star = tau_star(p);
    return w;
}

double WickImage::value(double tau) const {
    const double a = detail::amplitude(real);
    const bool bounce = branch == WickBranch::bounce;
    if (real.kind.regime == Regime::harmonic)
        return bounce ? a * std::cosh(real.Omega0 * tau) : a * std::sinh(real.Omega0 * tau);
    if (!(std::abs(tau) < tau_star)) return nan;
    const ImageModulus im = image_modulus(real);
    const Jacobi j = jacobi(im.g * std::abs(tau), im.m, im.mc);
    if (!(j.cn > 0)) return nan;  // the argument rounded onto or past the pole
    if (!bounce) return std::copysign(a * j.sn / j.cn, tau);          // sc
    if (real.kind.regime == Regime::even_dc) return a * j.dn / j.cn;  // dc
    return a / j.cn;                                                  // nc
}

double WickImage::derivative(double tau) const {
    const double a = detail::amplitude(real);
    const bool bounce = branch == WickBranch::bounce;
    const double w0 = real.Omega0;
    if (real.kind.regime == Regime::harmonic)
        return bounce ? a * w0 * std::sinh(w0 * tau) : a * w0 * std::cosh(w0 * tau);
    if (!(std::abs(tau) < tau_star)) return nan;
    const ImageModulus im = image_modulus(real);
    const Jacobi j = jacobi(im.g * std::abs(tau), im.m, im.mc);
    if (!(j.cn > 0)) return nan;
    const double c2 = j.cn * j.cn;
    // d sc/du = dc nc, d nc/du = sc dc, d dc/du = mc² sc nc (DLMF 22.13).
    if (!bounce) return a * im.g * j.dn / c2;
    const double s = std::copysign(1.0, tau);
    if (real.kind.regime == Regime::even_dc) return s * a * im.g * im.mc * im.mc * j.sn / c2;
    return s * a * im.g * j.sn * j.dn / c2;
}

namespace {

using State = std::array<double, 2>;

struct ImageSystem {
    double c4, c2;
    void operator()(const State& s, State& ds, double) const {
        ds[0] = s[1];
        ds[1] = -s[0] * (4 * c4 * s[0] * s[0] + 2 * c2);
    }
    double energy(const State& s) const {
        const double x2 = s[0] * s[0];
        return s[1] * s[1] / 2 + (c4 * x2 + c2) * x2;
    }
    // v²/2 + |U|: the size the energy's rounding is measured against.
    double scale(const State& s) const {
        const double x2 = s[0] * s[0];
        return s[1] * s[1] / 2 + std::abs((c4 * x2 + c2) * x2);
    }
    // The step: step_factor over the local frequency sqrt(12|c4| Q² + 2|c2|).
    double step(const State& s, double factor) const {
        const double curvature = 12 * std::abs(c4) * s[0] * s[0] + 2 * std::abs(c2);
        return curvature > 0 ? factor / std::sqrt(curvature) : factor;
    }
};

using Stepper = boost::numeric::odeint::runge_kutta4<State, double, State, double,
                                                     boost::numeric::odeint::array_algebra>;

// More steps than this to the escape mean the image does not run away (far more than a
// bound motion's image needs: h shrinks geometrically near the pole, ~2e4 steps from
// |Q| = 1 to 1e8 at the default factor).
constexpr std::size_t max_steps = 100'000'000;

constexpr const char* wick_fn = "quartic::core::rk4_wick_image";

// A sample of the image: its position in `times` and the state there.
struct Sample {
    std::size_t i;
    State s;
};

// The positions in `times` of one direction of τ (τ >= 0 forward, τ < 0 backward), in
// order of |τ|.
std::vector<std::size_t> samples_of(std::span<const double> times, bool forward) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < times.size(); ++i)
        if ((times[i] >= 0) == forward && (forward || times[i] < 0)) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](std::size_t x, std::size_t y) {
        return std::abs(times[x]) < std::abs(times[y]);
    });
    return idx;
}

// Where between t (state a) and t + h (state b) |Q| reaches the level: 1/Q is linear in
// τ at a simple pole (Q ≈ 1/(ζ(τ* - τ))).
double escape_between(const State& a, const State& b, double t, double h, double level) {
    const double ra = 1 / std::abs(a[0]);
    const double rb = std::isfinite(b[0]) ? 1 / std::abs(b[0]) : 0;
    const double r = 1 / level;
    return t + h * std::clamp((ra - r) / (ra - rb), 0.0, 1.0);
}

// The image integrated in one direction of τ from `start`: the samples at times[idx]
// before the escape go to `taken`, each by a partial step branched off the trajectory;
// forward, the integration goes on to the escape, whose time and step count go to `out`.
void integrate_image(const ImageSystem& sys, const State& start, std::span<const double> times,
                     const std::vector<std::size_t>& idx, bool forward, WickTrajectory& out,
                     std::vector<Sample>& taken) {
    Stepper stepper;
    State s = start;
    double t = 0;
    std::size_t next = 0, steps = 0;
    const double dir = forward ? 1 : -1;
    while (true) {
        const double h = sys.step(s, out.step_factor);
        while (next < idx.size() && std::abs(times[idx[next]]) <= std::abs(t) + h) {
            const double rest = times[idx[next]] - t;
            State b = s;
            if (rest != 0) stepper.do_step(sys, b, t, rest);
            if (std::abs(b[0]) < out.escape_level && std::isfinite(b[0]))
                taken.push_back({idx[next], b});
            ++next;
        }
        const bool done_samples = next == idx.size();
        if (!forward && done_samples) break;
        if (forward && done_samples && std::isfinite(out.escape_time)) break;
        State b = s;
        stepper.do_step(sys, b, t, dir * h);
        ++steps;
        if (!std::isfinite(b[0]) || std::abs(b[0]) >= out.escape_level) {
            if (forward) {
                out.escape_time = escape_between(s, b, t, h, out.escape_level);
                out.steps = steps;
            }
            break;  // later samples lie past the escape
        }
        s = b;
        t += dir * h;
        if (steps > max_steps)
            throw detail::domain_error(wick_fn, "the image did not reach |Q| =", out.escape_level,
                                       "within", double(max_steps), "steps; at tau =", t);
    }
}

// The samples in the order of `times`, and the largest energy drift among them relative
// to v²/2 + |U| (ImageSystem::scale) or |E(0)|, whichever is larger.
void record_samples(WickTrajectory& out, std::vector<Sample>& taken, std::span<const double> times,
                    const ImageSystem& sys, double e0) {
    std::sort(taken.begin(), taken.end(),
              [](const Sample& x, const Sample& y) { return x.i < y.i; });
    for (const Sample& sm : taken) {
        out.index.push_back(sm.i);
        out.t.push_back(times[sm.i]);
        out.q.push_back(sm.s[0]);
        out.v.push_back(sm.s[1]);
        const double scale = std::max(sys.scale(sm.s), std::abs(e0));
        if (scale > 0)
            out.energy_drift = std::max(out.energy_drift, std::abs(sys.energy(sm.s) - e0) / scale);
    }
}

}  // namespace

WickTrajectory rk4_wick_image(const WickImage& w, std::span<const double> times,
                              double escape_level, double step_factor) {
    const char* fn = wick_fn;
    if (!(escape_level > 0) || !std::isfinite(escape_level))
        throw detail::domain_error(fn, "needs a positive finite escape level; got", escape_level);
    if (!(step_factor > 0) || !(step_factor <= 0.1))
        throw detail::domain_error(fn, "needs a step factor in (0, 0.1]; got", step_factor);
    for (double t : times)
        if (!std::isfinite(t)) throw detail::domain_error(fn, "needs finite times; got", t);
    const ImageSystem sys{w.image.c4, w.image.c2};
    const State start{w.q0, w.v0};

    WickTrajectory out;
    out.escape_level = escape_level;
    out.step_factor = step_factor;
    out.escape_time = inf;
    std::vector<Sample> taken;
    for (bool forward : {true, false}) {
        const std::vector<std::size_t> idx = samples_of(times, forward);
        if (!forward && idx.empty()) break;
        integrate_image(sys, start, times, idx, forward, out, taken);
    }
    record_samples(out, taken, times, sys, sys.energy(start));
    return out;
}

DecayReading spectral_decay_rate(const SpectralParams& p, double floor, double second) {
    DecayReading r;
    r.rate = nan;
    const std::vector<Harmonic> hs = harmonics(p, floor);
    if (hs.size() < 2) {
        r.strict = false;
        r.harmonics_used = int(hs.size());
        return r;
    }
    const auto rate = [&](std::size_t i, std::size_t j) {
        return -(std::log(std::abs(hs[j].coefficient)) - std::log(std::abs(hs[i].coefficient))) /
               (hs[j].n - hs[i].n);
    };
    // e^{-2nd} < second with d from the last two harmonics (the most asymptotic pair).
    const double d = rate(hs.size() - 2, hs.size() - 1);
    const double needed = -std::log(second) / (2 * d);
    std::size_t first = hs.size();
    for (std::size_t i = 0; i < hs.size(); ++i)
        if (hs[i].n > needed) {
            first = i;
            break;
        }
    std::size_t i0 = first, i1 = hs.size() - 1;
    r.strict = first + 1 < hs.size();
    if (!r.strict) {
        i0 = 0;
        i1 = 1;
    }
    r.rate = rate(i0, i1);
    r.n_first = hs[i0].n;
    r.n_last = hs[i1].n;
    r.harmonics_used = int(i1 - i0 + 1);
    return r;
}

}  // namespace quartic::core

#pragma GCC diagnostic pop
