// SPDX-License-Identifier: BSD-3-Clause
// pendulum: the parameters, lines and motion of the plane pendulum (docs/design.md §2,
// "The pendulum"; DLMF §22.19(i)).
#include "api/pendulum.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "api/detail/require_finite.hpp"
#include "core/error.hpp"
#include "core/pendulum.hpp"

namespace quartic::api {

namespace {

// The motion the arguments ask for: ω0 with the energy or the state (θ0, θ'0).
core::PendulumMotion read_motion(const PendulumArgs& a) {
    if (!a.omega0.given()) throw UsageError(fmt::format("{}: required", a.omega0.name));
    const double w = finite(a.omega0);
    if (!(w > 0 && std::isfinite(2 * w * w) && 2 * w * w >= 0x1p-1022))
        throw UsageError(
            fmt::format("{}: expected a number > 0 with 2 omega0^2 a normal double, got {}",
                        a.omega0.name, shown(a.omega0)));
    const bool state = a.theta0.given() || a.dtheta0.given();
    if (state && a.energy.given())
        throw UsageError(
            fmt::format("{}: cannot be combined with {} (give the energy or the initial state)",
                        a.theta0.given() ? a.theta0.name : a.dtheta0.name, a.energy.name));
    if (state) {
        const Param<double>& missing = a.theta0.given() ? a.dtheta0 : a.theta0;
        if (!missing.given())
            throw UsageError(fmt::format("{}: required with {}", missing.name,
                                         a.theta0.given() ? a.theta0.name : a.dtheta0.name));
    } else if (!a.energy.given()) {
        throw UsageError(fmt::format("{}: required (or {} and {}) to give the energy",
                                     a.energy.name, a.theta0.name, a.dtheta0.name));
    }
    const std::string& named = state ? a.theta0.name : a.energy.name;
    try {
        if (!state) {
            const double E = finite(a.energy);
            if (!(E >= 0))
                throw UsageError(fmt::format(
                    "{}: expected a number >= 0 (the energy of the rest at the bottom), got {}",
                    a.energy.name, shown(a.energy)));
            return core::PendulumMotion::canonical(w, E);
        }
        return core::PendulumMotion::from_state(w, finite(a.theta0), finite(a.dtheta0));
    } catch (const core::DomainError& e) {
        throw UsageError(fmt::format("{}: {}", named, e.what()));
    }
}

// The lines of a series as [{n, kind, coefficient}], [] where there is none.
report::Json lines_json(const core::PendulumParams& p, bool angle, double tol) {
    report::Json out = report::Json::array();
    const bool comb = p.regime == core::PendulumRegime::libration ||
                      (!angle && p.regime == core::PendulumRegime::rotation);
    if (!comb) return out;
    const core::SpectralSeries s =
        angle ? core::pendulum_angle_series(p, tol) : core::pendulum_rate_series(p, tol);
    for (const core::Harmonic& h : s.terms())
        out.push_back(report::Json::object({{"n", std::int64_t(h.n)},
                                            {"kind", h.kind == core::Kind::sin ? "sin" : "cos"},
                                            {"coefficient", h.coefficient}}));
    return out;
}

report::Json params_json(const core::PendulumMotion& m, double tol) {
    const core::PendulumParams& p = m.params();
    return report::Json::object({{"omega0", p.omega0},
                                 {"energy", p.energy},
                                 {"regime", core::to_string(p.regime)},
                                 {"k", p.k},
                                 {"k2", p.k2},
                                 {"kp2", p.kp2},
                                 {"K", p.K},
                                 {"K_prime", p.K_prime},
                                 {"T", p.T},
                                 {"period", p.period},
                                 {"Omega0", p.Omega0},
                                 {"decay", p.decay},
                                 {"theta_max", p.theta_max},
                                 {"rate_dc", p.rate_dc},
                                 {"shift", m.shift()},
                                 {"rate_harmonics", lines_json(p, false, tol)},
                                 {"angle_harmonics", lines_json(p, true, tol)}});
}

// The exact motion at the times, and RK4 with the step dt unless dt is nullopt.
PendulumSamples sample(const core::PendulumMotion& m, std::vector<double> times,
                       std::optional<double> dt) {
    const core::PendulumParams& p = m.params();
    const double theta0 = m.theta(0), dtheta0 = m.dtheta(0);
    PendulumSamples s;
    s.t = std::move(times);
    const std::size_t n = s.t.size();
    s.theta.resize(n);
    s.dtheta.resize(n);
    s.theta_rk4.assign(n, NAN);
    s.dtheta_rk4.assign(n, NAN);
    s.dt = s.energy_drift = NAN;
    for (std::size_t i = 0; i < n; ++i) {
        s.theta[i] = m.theta(s.t[i]);
        s.dtheta[i] = m.dtheta(s.t[i]);
        detail::require_finite(std::array{s.t[i], s.theta[i], s.dtheta[i]}, "t,theta,dtheta");
    }
    if (!dt) return s;
    const core::Trajectory1D ref = core::rk4_pendulum(p.omega0, theta0, dtheta0, s.t, *dt);
    s.theta_rk4 = ref.x;
    s.dtheta_rk4 = ref.v;
    s.dt = ref.dt;
    s.energy_drift = ref.energy_drift;
    return s;
}

}  // namespace

std::variant<report::Json, PendulumSamples> pendulum(const PendulumArgs& a) {
    const core::PendulumMotion m = read_motion(a);
    const double tol = read_tol(a.tol);
    auto times = read_times(a.times);
    if (!times) return params_json(m, tol);
    std::optional<double> dt = read_dt(a.times);
    refuse_unused_step(a.times, a.rk4);
    if (!a.rk4) return sample(m, std::move(*times), std::nullopt);
    if (!dt) dt = core::default_pendulum_step(m.params().omega0, m.theta(0), m.dtheta(0));
    check_step_count(a.times, *times, *dt);
    return sample(m, std::move(*times), dt);
}

}  // namespace quartic::api
