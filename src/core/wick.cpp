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
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "core/detail/jacobi.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"

namespace quartic::core {
namespace {

using detail::Jacobi;
using detail::jacobi;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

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

// The image equation Q'' = -U'(Q), U = c4 Q⁴ + c2 Q², with the state (Q - origin, Q'):
// about an equilibrium q_e of U (origin = q_e ≠ 0), the force -4 c4 Q y (Q + q_e) and the
// energy above U(q_e), c4 (y (2 q_e + y))², come from y = Q - q_e without cancellation.
struct ImageSystem {
    double c4, c2;
    double origin = 0;  // 0, or an equilibrium of U: ±sqrt(-c2/(2 c4))
    double position(const State& s) const { return origin == 0 ? s[0] : origin + s[0]; }
    void operator()(const State& s, State& ds, double) const {
        ds[0] = s[1];
        if (origin == 0) {
            ds[1] = -s[0] * (4 * c4 * s[0] * s[0] + 2 * c2);
        } else {
            const double y = s[0];
            ds[1] = -4 * c4 * (origin + y) * y * (2 * origin + y);
        }
    }
    // The energy, above U(origin) when origin ≠ 0.
    double energy(const State& s) const {
        if (origin != 0) {
            const double p = s[0] * (2 * origin + s[0]);  // Q² - q_e²
            return s[1] * s[1] / 2 + c4 * p * p;
        }
        const double x2 = s[0] * s[0];
        return s[1] * s[1] / 2 + (c4 * x2 + c2) * x2;
    }
    // v²/2 + |U|: the size the energy's rounding is measured against.
    double scale(const State& s) const {
        const double q = position(s), x2 = q * q;
        return s[1] * s[1] / 2 + std::abs((c4 * x2 + c2) * x2);
    }
    // The step: step_factor over the local frequency sqrt(12|c4| Q² + 2|c2|).
    double step(const State& s, double factor) const {
        const double q = position(s);
        const double curvature = 12 * std::abs(c4) * q * q + 2 * std::abs(c2);
        return curvature > 0 ? factor / std::sqrt(curvature) : factor;
    }
};

// The origin of the image's state: its barrier top ±sqrt(-c2/(2 c4)) when the start lies
// nearer to it than to 0, else 0. An image whose energy is near the barrier's lingers
// there, and Q itself would keep only part of the digits of Q - q_e (9 of them at
// ε = -1/2 + 1e-13, Q ≈ 1 + 2.2e-7), which every RK4 step rounds again.
double image_origin(const Quartic& u, double q0) {
    if (u.c4 == 0) return 0;
    const double e2 = -u.c2 / (2 * u.c4);
    if (!(e2 > 0)) return 0;
    const double e = std::copysign(std::sqrt(e2), q0);
    return std::abs(q0 - e) < std::abs(q0) ? e : 0;
}

using Stepper = boost::numeric::odeint::runge_kutta4<State, double, State, double,
                                                     boost::numeric::odeint::array_algebra>;

// More steps than this to the escape mean the image does not run away (far more than a
// bound motion's image needs: h shrinks geometrically near the pole, ~2e4 steps from
// |Q| = 1 to 1e8 at the default factor).
constexpr std::size_t max_steps = 100'000'000;

struct ImageSample {
    std::size_t i;
    State s;
};

// The indices of the times on one side of τ = 0 (τ >= 0 forward, τ < 0 backward), by
// increasing |τ|.
std::vector<std::size_t> side_indices(std::span<const double> times, bool forward) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < times.size(); ++i)
        if ((times[i] >= 0) == forward && (forward || times[i] < 0)) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](std::size_t x, std::size_t y) {
        return std::abs(times[x]) < std::abs(times[y]);
    });
    return idx;
}

// One direction of rk4_wick_image: RK4 from the start, the samples at idx below the
// escape level into `taken` (each a partial step branched off the trajectory), and,
// forward, the time and step count of the escape.
struct ImageSide {
    const ImageSystem& sys;
    std::span<const double> times;
    double escape_level, step_factor;

    void integrate(const State& start, const std::vector<std::size_t>& idx, bool forward,
                   WickTrajectory& out, std::vector<ImageSample>& taken) const {
        Stepper stepper;
        State s = start;
        double t = 0;
        std::size_t next = 0, steps = 0;
        const double dir = forward ? 1 : -1;
        while (true) {
            const double h = sys.step(s, step_factor);
            // Samples within this step: a partial step branched off the trajectory.
            while (next < idx.size() && std::abs(times[idx[next]]) <= std::abs(t) + h) {
                const double rest = times[idx[next]] - t;
                State b = s;
                if (rest != 0) stepper.do_step(sys, b, t, rest);
                const double q = sys.position(b);
                if (std::abs(q) < escape_level && std::isfinite(q)) taken.push_back({idx[next], b});
                ++next;
            }
            const bool done_samples = next == idx.size();
            if (!forward && done_samples) break;
            if (forward && done_samples && std::isfinite(out.escape_time)) break;
            State b = s;
            stepper.do_step(sys, b, t, dir * h);
            ++steps;
            const double qb = sys.position(b);
            if (!std::isfinite(qb) || std::abs(qb) >= escape_level) {
                if (forward) escaped(s, b, t, h, steps, out);
                break;  // later samples lie past the escape
            }
            s = b;
            t += dir * h;
            if (steps > max_steps)
                throw detail::domain_error("quartic::core::rk4_wick_image",
                                           "the image did not reach |Q| =", escape_level, "within",
                                           double(max_steps), "steps; at tau =", t);
        }
    }

    // 1/Q is linear in τ at a simple pole (Q ≈ 1/(ζ(τ* - τ))): the escape between the
    // states a (at t) and b (at t + h).
    void escaped(const State& a, const State& b, double t, double h, std::size_t steps,
                 WickTrajectory& out) const {
        const double qa = sys.position(a), qb = sys.position(b);
        const double ra = 1 / std::abs(qa);
        const double rb = std::isfinite(qb) ? 1 / std::abs(qb) : 0;
        const double r = 1 / escape_level;
        out.escape_time = t + h * std::clamp((ra - r) / (ra - rb), 0.0, 1.0);
        out.steps = steps;
    }
};

}  // namespace

WickTrajectory rk4_wick_image(const WickImage& w, std::span<const double> times,
                              double escape_level, double step_factor) {
    const char* fn = "quartic::core::rk4_wick_image";
    if (!(escape_level > 0) || !std::isfinite(escape_level))
        throw detail::domain_error(fn, "needs a positive finite escape level; got", escape_level);
    if (!(step_factor > 0) || !(step_factor <= 0.1))
        throw detail::domain_error(fn, "needs a step factor in (0, 0.1]; got", step_factor);
    for (double t : times)
        if (!std::isfinite(t)) throw detail::domain_error(fn, "needs finite times; got", t);
    const double origin = image_origin(w.image, w.q0);
    const ImageSystem sys{w.image.c4, w.image.c2, origin};
    const State start{origin == 0 ? w.q0 : w.q0 - origin, w.v0};
    const double e0 = sys.energy(start);

    WickTrajectory out;
    out.escape_level = escape_level;
    out.step_factor = step_factor;
    out.escape_time = inf;
    std::vector<ImageSample> taken;
    const ImageSide side{sys, times, escape_level, step_factor};
    for (bool forward : {true, false}) {
        const std::vector<std::size_t> idx = side_indices(times, forward);
        if (!forward && idx.empty()) break;
        side.integrate(start, idx, forward, out, taken);
    }
    std::sort(taken.begin(), taken.end(),
              [](const ImageSample& x, const ImageSample& y) { return x.i < y.i; });
    for (const ImageSample& sm : taken) {
        out.index.push_back(sm.i);
        out.t.push_back(times[sm.i]);
        out.q.push_back(sys.position(sm.s));
        out.v.push_back(sm.s[1]);
        const double scale = std::max(sys.scale(sm.s), std::abs(e0));
        if (scale > 0)
            out.energy_drift = std::max(out.energy_drift, std::abs(sys.energy(sm.s) - e0) / scale);
    }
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
