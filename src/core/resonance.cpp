// SPDX-License-Identifier: BSD-3-Clause
#include "core/resonance.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "core/detail/messages.hpp"
#include "core/detail/rk4_grid.hpp"

namespace quartic::core {

std::string_view to_string(Drive d) {
    switch (d) {
    case Drive::rate: return "rate";
    case Drive::acceleration: return "acceleration";
    case Drive::centrifugal: break;
    }
    return "centrifugal";
}

namespace {

constexpr const char* series_fn = "quartic::core::drive_series";

// The highest harmonic any axis keeps at tol (TorqueFreeBody's truncation).
int highest_harmonic(const TorqueFreeBody& body) {
    int n = 1;
    for (const BodyAxis& a : body.axes())
        for (const Harmonic& h : a.harmonics) n = std::max(n, h.n);
    return n;
}

// Drops the top harmonics whose terms are below tol of the largest.
void truncate(FourierCoefficients& g, double tol) {
    const double floor = tol * g.largest();
    std::size_t n = g.cos_part.size();
    while (n > 2 && std::abs(g.cos_part[n - 1]) < floor && std::abs(g.sin_part[n - 1]) < floor) --n;
    g.cos_part.resize(n);
    g.sin_part.resize(n);
}

const FourierCoefficients& axis_series(const BodySpectrum& body, int axis) {
    if (axis < 1 || axis > 3)
        throw detail::domain_error(series_fn, "needs body axes 1, 2 or 3; got",
                                   static_cast<double>(axis));
    return body.axes[std::size_t(axis - 1)];
}

// Euler's equations I ω' = (Iω) × ω: ω_i' = (I_j − I_k)/I_i ω_j ω_k, (i, j, k) cyclic.
Vec3 euler_rate(const Vec3& I, const Vec3& w) {
    return {(I[1] - I[2]) / I[0] * w[1] * w[2], (I[2] - I[0]) / I[1] * w[2] * w[0],
            (I[0] - I[1]) / I[2] * w[0] * w[1]};
}

double load_of(const Load& load, const Vec3& w, const Vec3& dw) {
    const std::size_t a = std::size_t(load.axes[0] - 1), b = std::size_t(load.axes[1] - 1);
    switch (load.drive) {
    case Drive::rate: return w[a];
    case Drive::acceleration: return dw[a];
    case Drive::centrifugal: break;
    }
    return w[a] * w[b];
}

double energy(const Vec3& I, const Vec3& w) {
    return 0.5 * (I[0] * w[0] * w[0] + I[1] * w[1] * w[1] + I[2] * w[2] * w[2]);
}

using State = std::array<double, 5>;  // ω1, ω2, ω3, η, η'

}  // namespace

BodySpectrum body_series(const Vec3& inertia, const Vec3& omega0, double tol) {
    const TorqueFreeBody body(inertia, omega0, tol);
    return analytic_spectrum(inertia, omega0, highest_harmonic(body));
}

FourierCoefficients derivative(const FourierCoefficients& g) {
    FourierCoefficients d = FourierCoefficients::zeros(g.period, g.n_max());
    const double w = 2 * std::numbers::pi / g.period;
    for (int n = 1; n <= g.n_max(); ++n) {
        d.cos_part[std::size_t(n)] = n * w * g.sin_part[std::size_t(n)];
        d.sin_part[std::size_t(n)] = -n * w * g.cos_part[std::size_t(n)];
    }
    return d;
}

// cos n·cos m = ½[cos(n+m) + cos(n−m)], sin n·sin m = ½[cos(n−m) − cos(n+m)],
// cos n·sin m = ½[sin(n+m) − sin(n−m)], sin n·cos m = ½[sin(n+m) + sin(n−m)], with the
// dc terms as the cosines of n = 0 and sin(−k) = −sin k.
FourierCoefficients product(const FourierCoefficients& a, const FourierCoefficients& b,
                            double tol) {
    if (a.period != b.period)
        throw detail::domain_error("quartic::core::product", "needs series of one period; got",
                                   a.period, "and", b.period);
    const int N = a.n_max(), M = b.n_max();
    FourierCoefficients p = FourierCoefficients::zeros(a.period, N + M);
    auto cos_of = [](const FourierCoefficients& s, int n) {
        return n == 0 ? s.dc : s.cos_part[std::size_t(n)];
    };
    auto sin_of = [](const FourierCoefficients& s, int n) {
        return n == 0 ? 0.0 : s.sin_part[std::size_t(n)];
    };
    std::vector<double> c(std::size_t(N + M + 1), 0.0), s(c.size(), 0.0);
    for (int n = 0; n <= N; ++n)
        for (int m = 0; m <= M; ++m) {
            const double an = cos_of(a, n), bn = sin_of(a, n);
            const double cm = cos_of(b, m), dm = sin_of(b, m);
            const std::size_t sum = std::size_t(n) + std::size_t(m),
                              diff = std::size_t(std::abs(n - m));
            const double flip = n >= m ? 1.0 : -1.0;  // sin(n − m) = flip · sin|n − m|
            c[sum] += 0.5 * (an * cm - bn * dm);
            c[diff] += 0.5 * (an * cm + bn * dm);
            s[sum] += 0.5 * (an * dm + bn * cm);
            s[diff] += 0.5 * flip * (bn * cm - an * dm);
        }
    p.dc = c[0];
    for (std::size_t k = 1; k < c.size(); ++k) {
        p.cos_part[k] = c[k];
        p.sin_part[k] = s[k];
    }
    truncate(p, tol);
    return p;
}

FourierCoefficients drive_series(const BodySpectrum& body, const Load& load, double tol) {
    const FourierCoefficients& a = axis_series(body, load.axes[0]);
    switch (load.drive) {
    case Drive::rate: return a;
    case Drive::acceleration: return derivative(a);
    case Drive::centrifugal: break;
    }
    return product(a, axis_series(body, load.axes[1]), tol);
}

std::complex<double> mode_response(double Omega, const Mode& m) {
    const double w = m.omega_s;
    return 1.0 / std::complex<double>((w - Omega) * (w + Omega), 2 * m.zeta * w * Omega);
}

double SteadyState::value(double tau) const {
    const double w = 2 * std::numbers::pi / period, theta = w * std::remainder(tau, period);
    double v = dc;
    for (std::size_t n = 1; n < Z.size(); ++n) {
        const double x = double(n) * theta;
        v += Z[n].real() * std::cos(x) - Z[n].imag() * std::sin(x);
    }
    return v;
}

double SteadyState::rate(double tau) const {
    const double w = 2 * std::numbers::pi / period, theta = w * std::remainder(tau, period);
    double v = 0;
    for (std::size_t n = 1; n < Z.size(); ++n) {
        const double x = double(n) * theta;
        v -= double(n) * w * (Z[n].real() * std::sin(x) + Z[n].imag() * std::cos(x));
    }
    return v;
}

double SteadyState::rms() const {
    double s = dc * dc;
    for (std::size_t n = 1; n < Z.size(); ++n) s += 0.5 * std::norm(Z[n]);
    return std::sqrt(s);
}

SteadyState steady_state(const FourierCoefficients& g, const Mode& mode) {
    SteadyState eta;
    eta.period = g.period;
    eta.dc = g.dc / (mode.omega_s * mode.omega_s);
    eta.Z.assign(std::size_t(g.n_max()) + 1, 0.0);
    const double w = 2 * std::numbers::pi / g.period;
    for (int n = 1; n <= g.n_max(); ++n) {
        const std::complex<double> drive(g.cos_part[std::size_t(n)], -g.sin_part[std::size_t(n)]);
        eta.Z[std::size_t(n)] = drive * mode_response(n * w, mode);
    }
    return eta;
}

double steady_rms(const FourierCoefficients& g, const Mode& mode) {
    const double eta0 = g.dc / (mode.omega_s * mode.omega_s);
    const double w = 2 * std::numbers::pi / g.period;
    double s = eta0 * eta0;
    for (int n = 1; n <= g.n_max(); ++n) {
        const double a = g.cos_part[std::size_t(n)], b = g.sin_part[std::size_t(n)];
        if (a == 0 && b == 0) continue;
        s += 0.5 * (a * a + b * b) * std::norm(mode_response(n * w, mode));
    }
    return std::sqrt(s);
}

ReferencePlan reference_plan(const Vec3& inertia, const Vec3& omega0, double epoch,
                             const SteadyState& eta, const Mode& mode, double tol) {
    const double target = tol / 10;
    // The rigid body's step keeps 1e-10 of |ω| over ten periods; RK4's error falls like h⁴.
    const double relax = std::pow(std::max(target, 1e-10) / 1e-10, 0.25);
    const double body_step = default_rk4_step(inertia, omega0) * relax;
    const double mode_step = std::pow(12 * mode.zeta * tol, 0.25) / mode.omega_s;
    ReferencePlan plan;
    plan.steps_per_period = long(std::ceil(eta.period / std::min(body_step, mode_step)));
    plan.dt = eta.period / double(plan.steps_per_period);
    const double x0 = -eta.value(-epoch), v0 = -eta.rate(-epoch);
    const double wd = mode.omega_s * std::sqrt(1 - mode.zeta * mode.zeta);
    const double rms = eta.rms();
    // A / rms: the start's mismatch relative to the steady state.
    const double transient = std::hypot(x0, (v0 + mode.zeta * mode.omega_s * x0) / wd) / rms;
    const double decay = std::max(0.0, std::log(transient / target)) / (mode.zeta * mode.omega_s);
    plan.periods = long(std::ceil(decay / eta.period)) + 1;
    return plan;
}

ResonanceRK4 rk4_resonance(const Vec3& inertia, const Vec3& omega0, const Load& load,
                           const Mode& mode, const ReferencePlan& plan) {
    namespace odeint = boost::numeric::odeint;
    detail::require_step(plan.dt, "quartic::core::rk4_resonance");
    const double w2 = mode.omega_s * mode.omega_s, damp = 2 * mode.zeta * mode.omega_s;
    auto rhs = [&](const State& s, State& ds, double) {
        const Vec3 w{s[0], s[1], s[2]};
        const Vec3 dw = euler_rate(inertia, w);
        ds = {dw[0], dw[1], dw[2], s[4], load_of(load, w, dw) - damp * s[4] - w2 * s[3]};
    };
    detail::CompensatedRK4<State> stepper;
    detail::Compensated<State> s;
    detail::assign(s, State{omega0[0], omega0[1], omega0[2], 0, 0});
    const std::size_t M = std::size_t(plan.steps_per_period);
    const std::size_t before = M * std::size_t(plan.periods - 1);
    odeint::integrate_n_steps(std::ref(stepper), rhs, s, 0.0, plan.dt, before);
    ResonanceRK4 out;
    double sum = 0;
    for (std::size_t j = 0; j < M; ++j) {
        const double t = double(before + j) * plan.dt;
        const State v = detail::value_of(s);
        detail::require_finite(v, t);
        out.t.push_back(t);
        out.eta.push_back(v[3]);
        sum += v[3] * v[3];
        stepper.do_step(rhs, s, t, plan.dt);
    }
    out.rms = std::sqrt(sum / double(M));
    const State end = detail::value_of(s);
    const double E0 = energy(inertia, omega0);
    out.energy_drift = std::abs(energy(inertia, {end[0], end[1], end[2]}) - E0) / E0;
    return out;
}

}  // namespace quartic::core
