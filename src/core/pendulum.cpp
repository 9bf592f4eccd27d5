// SPDX-License-Identifier: BSD-3-Clause
// The plane pendulum: exact motion, its Fourier series and RK4 reference
// (docs/design.md §2, "The pendulum"; DLMF §22.5, §22.11, §22.16).
#include "core/pendulum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/detail/jacobi.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/rk4_grid.hpp"
#include "core/elliptic.hpp"

namespace quartic::core {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;

// The energy in units of the separatrix energy, e = E/(2ω0²), with its distance to the
// separatrix 1 - e given separately (formed without cancellation by the caller).
struct Reduced {
    double e = 0;
    double gap = 0;  // 1 - e
};

// ω0 > 0 with the separatrix energy 2ω0² a normal double.
void require_omega0(double omega0, const char* fn) {
    const double sep = 2 * omega0 * omega0;
    if (!(omega0 > 0) || !std::isfinite(sep) || !(sep >= std::numeric_limits<double>::min()))
        throw detail::domain_error(fn, "needs omega0 > 0 with 2 omega0² within the doubles; got",
                                   omega0);
}

PendulumParams params_from(double omega0, double energy, Reduced r) {
    PendulumParams p;
    p.omega0 = omega0;
    p.energy = energy;
    if (r.e == 0) {
        p.regime = PendulumRegime::rest;
        p.T = p.period = p.Omega0 = p.K = p.K_prime = p.decay = p.root_nome = nan;
        return p;
    }
    if (r.gap == 0) {
        p.regime = PendulumRegime::separatrix;
        p.k = p.k2 = 1;
        p.kp2 = 0;
        p.K = p.T = p.period = inf;
        p.K_prime = pi / 2;
        p.theta_max = pi;
        p.root_nome = 1;
        return p;
    }
    const bool libration = r.gap > 0;
    p.regime = libration ? PendulumRegime::libration : PendulumRegime::rotation;
    // libration: k² = e, k'² = 1 - e; rotation: k² = 1/e, k'² = (e - 1)/e.
    p.k2 = libration ? r.e : 1 / r.e;
    p.kp2 = libration ? r.gap : -r.gap / r.e;
    if (!(p.kp2 >= std::numeric_limits<double>::min()))
        throw detail::domain_error("quartic::core::pendulum_params",
                                   "the motion is closer to its separatrix than doubles resolve: "
                                   "E =",
                                   energy);
    p.k = std::sqrt(p.k2);
    p.K = complete_K(p.k2, p.kp2);
    p.K_prime = complete_K_prime(p.k2);
    p.period = libration ? 4 * p.K / omega0 : 2 * p.K * p.k / omega0;
    p.T = libration ? p.period : 2 * p.period;
    p.Omega0 = 2 * pi / p.T;
    p.decay = pi * p.K_prime / (2 * p.K);
    // Where k² <= k'², e^{-decay} from the nome series (docs/design.md §2, "Coefficients").
    p.root_nome =
        p.k2 <= p.kp2 ? small_modulus_nome(p.k2, p.kp2).root_over_k * p.k : std::exp(-p.decay);
    p.theta_max = libration ? 2 * std::atan2(p.k, std::sqrt(p.kp2)) : pi;
    p.rate_dc = libration ? 0 : 2 * p.Omega0;
    return p;
}

// sech(n decay) = 2 r^n/(1 + r^{2n}), r = e^{-decay}.
double sech_line(const PendulumParams& p, int n) {
    const double rn = std::pow(p.root_nome, n);
    return 2 * rn / (1 + rn * rn);
}

bool has_comb(const PendulumParams& p) {
    return p.regime == PendulumRegime::libration || p.regime == PendulumRegime::rotation;
}
int first_line(const PendulumParams& p) { return p.regime == PendulumRegime::rotation ? 2 : 1; }

// Σ over m = n, n + 2, ... of sech(m decay) <= 2 r^n/(1 - r²).
double sech_tail(const PendulumParams& p, int n) {
    return 2 * std::pow(p.root_nome, n) / -std::expm1(2 * std::log(p.root_nome));
}

void require_comb(const PendulumParams& p, const char* fn, double tol) {
    if (!(tol >= 0) || !std::isfinite(tol))
        throw detail::domain_error(fn, "needs a finite tol >= 0; got", tol);
    if (!has_comb(p))
        throw detail::domain_error(fn, "there is no Fourier series for a", to_string(p.regime),
                                   "motion at E =", p.energy);
}

}  // namespace

std::string_view to_string(PendulumRegime r) {
    switch (r) {
    case PendulumRegime::rest: return "rest";
    case PendulumRegime::libration: return "libration";
    case PendulumRegime::separatrix: return "separatrix";
    case PendulumRegime::rotation: return "rotation";
    }
    return "?";
}

PendulumParams pendulum_params(double omega0, double energy) {
    require_omega0(omega0, "quartic::core::pendulum_params");
    if (!(energy >= 0) || !std::isfinite(energy))
        throw detail::domain_error("quartic::core::pendulum_params",
                                   "needs a finite energy >= 0; got", energy);
    const double sep = 2 * omega0 * omega0;
    // 1 - E/(2ω0²) from 2ω0² - E with one rounding (fma).
    return params_from(omega0, energy, {energy / sep, std::fma(2 * omega0, omega0, -energy) / sep});
}

double pendulum_rate_line(const PendulumParams& p, int n) {
    if (n < 1 || !has_comb(p) || (n - first_line(p)) % 2 != 0) return 0;
    return 4 * p.Omega0 * sech_line(p, n);  // DLMF 22.11.2 (cn), 22.11.3 (dn)
}

double pendulum_line_envelope(const PendulumParams& p, double frequency) {
    if (!(frequency >= 0))
        throw detail::domain_error("quartic::core::pendulum_line_envelope",
                                   "needs a frequency >= 0; got", frequency);
    if (!has_comb(p)) return 0;
    const double e = std::exp(-p.decay * frequency / p.Omega0);
    return 8 * p.Omega0 * e / (1 + e * e);  // 4Ω0 sech(decay ω/Ω0)
}

double pendulum_angle_line(const PendulumParams& p, int n) {
    if (n < 1 || p.regime != PendulumRegime::libration || n % 2 == 0) return 0;
    return 4 * sech_line(p, n) / n;
}

SpectralSeries pendulum_rate_series(const PendulumParams& p, double tol) {
    require_comb(p, "quartic::core::pendulum_rate_series", tol);
    const bool libration = p.regime == PendulumRegime::libration;
    const double amplitude =
        libration ? 2 * p.k * p.omega0 : p.omega0 * p.k / (1 + std::sqrt(p.kp2));
    std::vector<Harmonic> lines;
    for (int n = first_line(p);; n += 2) {
        const double tail = 4 * p.Omega0 * sech_tail(p, n);
        if (!(tail >= tol * amplitude) || tail == 0) break;
        lines.push_back({n, Kind::cos, pendulum_rate_line(p, n)});
    }
    return SpectralSeries::from_lines(p.Omega0, p.rate_dc, std::move(lines));
}

SpectralSeries pendulum_angle_series(const PendulumParams& p, double tol) {
    require_comb(p, "quartic::core::pendulum_angle_series", tol);
    if (p.regime != PendulumRegime::libration)
        throw detail::domain_error("quartic::core::pendulum_angle_series",
                                   "θ has a Fourier series in libration only; E =", p.energy);
    std::vector<Harmonic> lines;
    for (int n = 1;; n += 2) {
        const double tail = 4 * sech_tail(p, n) / n;
        if (!(tail >= tol * p.theta_max) || tail == 0) break;
        lines.push_back({n, Kind::sin, pendulum_angle_line(p, n)});
    }
    return SpectralSeries::from_lines(p.Omega0, 0, std::move(lines));
}

double pendulum_continuum_kernel(double omega0, double frequency) {
    require_omega0(omega0, "quartic::core::pendulum_continuum_kernel");
    const double x = std::abs(pi * frequency / (2 * omega0));
    const double e = std::exp(-x);
    return 4 * pi * e / (1 + e * e);  // 2π sech x
}

PendulumMotion PendulumMotion::canonical(double omega0, double energy) {
    PendulumMotion m;
    m.p_ = pendulum_params(omega0, energy);
    return m;
}

PendulumMotion PendulumMotion::from_state(double omega0, double theta0, double dtheta0) {
    constexpr const char* fn = "quartic::core::PendulumMotion::from_state";
    require_omega0(omega0, fn);
    if (!std::isfinite(theta0) || !std::isfinite(dtheta0))
        throw detail::domain_error(fn, "needs a finite state; got", theta0, dtheta0);
    PendulumMotion m;
    const double a = std::remainder(theta0, 2 * pi);  // θ0 - centre, in [-π, π]
    m.centre_ = theta0 - a;
    m.sign_ = dtheta0 < 0 ? -1 : 1;
    const double s = std::sin(a / 2), c = std::cos(a / 2), w = std::abs(dtheta0) / (2 * omega0);
    // e = sin²(a/2) + w², 1 - e = (c - w)(c + w): E/(2ω0²) and its gap without cancellation.
    const double e = s * s + w * w;
    const double energy = 2 * omega0 * omega0 * e;
    m.p_ = params_from(omega0, energy, {e, (c - w) * (c + w)});
    const PendulumParams& p = m.p_;
    if (p.regime == PendulumRegime::rest || (p.regime == PendulumRegime::separatrix && w == 0)) {
        m.p_.regime = PendulumRegime::rest;  // at the bottom, or balanced at the top
        m.rest_ = theta0;
        return m;
    }
    if (p.regime == PendulumRegime::separatrix) {
        // θ = 2 gd(ω0 t'), sinh(ω0 t') = tan(a/2) (DLMF 4.23.39)
        m.shift_ = std::asinh(m.sign_ * s / c) / omega0;
    } else if (p.regime == PendulumRegime::libration) {
        // sn(u0) = s/k, cn(u0) = θ'0/(2kω0): u0 = F(φ0, k) (DLMF 22.15, 19.2.4)
        m.sign_ = 1;
        m.shift_ = incomplete_F_at(s / p.k, dtheta0 / (2 * omega0) / p.k, p.k2, p.kp2) / omega0;
    } else {
        // am(u0) = sign·a/2 in [-π/2, π/2], u = ω0 t/k
        m.shift_ = incomplete_F_at(m.sign_ * s, c, p.k2, p.kp2) * p.k / omega0;
    }
    return m;
}

double PendulumMotion::theta(double t) const {
    const PendulumParams& p = p_;
    if (p.regime == PendulumRegime::rest) return rest_;
    const double tc = t + shift_;
    if (p.regime == PendulumRegime::separatrix)
        return centre_ + sign_ * 2 * std::atan(std::sinh(p.omega0 * tc));
    const double kp = std::sqrt(p.kp2);
    if (p.regime == PendulumRegime::libration) {
        // cos(θ/2) = dn, so θ = 2 atan2(k sn, dn) keeps its digits at the turning points
        const detail::Jacobi j = detail::jacobi(std::remainder(p.omega0 * tc, 4 * p.K), p.k, kp);
        return centre_ + 2 * std::atan2(p.k * j.sn, j.dn);
    }
    // am(u) = jπ + am(r), u = 2jK + r, |r| <= K, am(r) = atan2(sn, cn) with cn >= 0
    const double u = p.omega0 * tc / p.k;
    const double turns = std::nearbyint(u / (2 * p.K));
    const detail::Jacobi j = detail::jacobi(std::fma(-turns, 2 * p.K, u), p.k, kp);
    return centre_ + sign_ * 2 * (turns * pi + std::atan2(j.sn, j.cn));
}

double PendulumMotion::dtheta(double t) const {
    const PendulumParams& p = p_;
    if (p.regime == PendulumRegime::rest) return 0;
    const double tc = t + shift_;
    if (p.regime == PendulumRegime::separatrix)
        return sign_ * 2 * p.omega0 / std::cosh(p.omega0 * tc);
    const double kp = std::sqrt(p.kp2);
    if (p.regime == PendulumRegime::libration) {
        const detail::Jacobi j = detail::jacobi(std::remainder(p.omega0 * tc, 4 * p.K), p.k, kp);
        return 2 * p.k * p.omega0 * j.cn;
    }
    const double u = std::remainder(p.omega0 * tc / p.k, 2 * p.K);
    return sign_ * 2 * p.omega0 / p.k * detail::jacobi(u, p.k, kp).dn;
}

namespace {

using State = std::array<double, 2>;

struct PendulumSystem {
    double w2;  // ω0²
    void operator()(const State& s, State& ds) const {
        ds[0] = s[1];
        ds[1] = -w2 * std::sin(s[0]);
    }
    double energy(const State& s) const {
        const double h = std::sin(s[0] / 2);
        return s[1] * s[1] / 2 + 2 * w2 * h * h;  // ω0² (1 - cos θ) = 2ω0² sin²(θ/2)
    }
};

template <class Stepper>
Trajectory1D run(const PendulumSystem& system, const State& start, std::span<const double> times,
                 double dt) {
    Trajectory1D out;
    out.t.assign(times.begin(), times.end());
    out.x.assign(times.size(), nan);
    out.v.assign(times.size(), nan);
    out.dt = dt;
    const double e0 = system.energy(start);
    detail::sample_rk4<Stepper>(system, start, times, dt, [&](std::size_t i, const State& s) {
        out.x[i] = s[0];
        out.v[i] = s[1];
        out.energy_drift = std::max(out.energy_drift, std::abs(system.energy(s) - e0));
    });
    return out;
}

// |E - 2ω0²|/(2ω0²) of the state.
double separatrix_distance(double omega0, double theta0, double dtheta0) {
    const double w = dtheta0 / (2 * omega0), c = std::cos(std::remainder(theta0, 2 * pi) / 2);
    return std::abs((c - std::abs(w)) * (c + std::abs(w)));
}

}  // namespace

Trajectory1D rk4_pendulum(double omega0, double theta0, double dtheta0,
                          std::span<const double> times, double dt) {
    require_omega0(omega0, "quartic::core::rk4_pendulum");
    detail::require_step(dt, "quartic::core::rk4_pendulum");
    const PendulumSystem system{omega0 * omega0};
    const State start{theta0, dtheta0};
    Trajectory1D out = separatrix_distance(omega0, theta0, dtheta0) < 0.1
                           ? run<detail::CompensatedRK4<State>>(system, start, times, dt)
                           : run<detail::PlainRK4<State>>(system, start, times, dt);
    out.compensated = separatrix_distance(omega0, theta0, dtheta0) < 0.1;
    return out;
}

double default_pendulum_step(double omega0, double theta0, double dtheta0) {
    const PendulumMotion m = PendulumMotion::from_state(omega0, theta0, dtheta0);
    const PendulumParams& p = m.params();
    const double delta = std::max(separatrix_distance(omega0, theta0, dtheta0), 1e-10);
    double h = 0.0045 / omega0;
    if (p.regime == PendulumRegime::rotation) h *= p.k;
    if (delta < 0.2) h *= std::pow(delta / 0.2, 0.25);
    return std::min(h, rk4_rest_step / omega0);
}

}  // namespace quartic::core
