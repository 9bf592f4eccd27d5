// SPDX-License-Identifier: BSD-3-Clause
// spacecraft: torque-free rotation of a rigid body (paper Section 4 and its Method): the
// shared clock, branch and per-axis spectra, or with times the spectral ω(t) next to an
// RK4 integration of Euler's equations.
#include <array>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "api/commands.hpp"
#include "api/detail/body.hpp"
#include "api/detail/require_finite.hpp"
#include "core/rigid_body.hpp"

namespace quartic::api {

namespace {

// The RK4 integration of Euler's equations at the times; without it (rk4 off) NaN
// throughout.
core::TrajectoryBody reference(const TimeArgs& f, const core::Vec3& I, const core::Vec3& w0,
                               const std::vector<double>& times, std::optional<double> step,
                               bool rk4) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (!rk4)
        return {.t = times,
                .omega = std::vector<core::Vec3>(times.size(), {nan, nan, nan}),
                .dt = nan,
                .energy_drift = nan,
                .momentum_drift = nan};
    const double dt = step ? *step : core::default_rk4_step(I, w0);
    check_step_count(f, times, dt);
    return core::rk4_rigid_body(I, w0, times, dt);
}

// The JSON of the body, or with times its rates beside the reference.
std::variant<report::Json, BodyRates> solve_body(const TimeArgs& f, const core::Vec3& I,
                                                 const core::Vec3& w0,
                                                 const std::optional<std::vector<double>>& times,
                                                 std::optional<double> step, bool rk4) {
    const core::TorqueFreeBody body(I, w0);
    if (!times) return report::body_json(body);
    core::TrajectoryBody ref = reference(f, I, w0, *times, step, rk4);
    BodyRates rates{std::move(ref.t),  {}, std::move(ref.omega), ref.dt, ref.energy_drift,
                    ref.momentum_drift};
    rates.spectral.reserve(rates.t.size());
    for (std::size_t i = 0; i < rates.t.size(); ++i) {
        const core::Vec3 w = body.omega(rates.t[i]);
        const core::Vec3& r = rates.rk4[i];
        if (rk4)
            detail::require_finite(std::array{rates.t[i], w[0], w[1], w[2], r[0], r[1], r[2]},
                                   "t,w1_spectral,w2_spectral,w3_spectral,w1_rk4,w2_rk4,w3_rk4");
        else
            detail::require_finite(std::array{rates.t[i], w[0], w[1], w[2]},
                                   "t,w1_spectral,w2_spectral,w3_spectral");
        rates.spectral.push_back(w);
    }
    return rates;
}

}  // namespace

std::variant<report::Json, BodyRates> spacecraft(const SpacecraftArgs& a) {
    const detail::BodyArgs body = detail::read_body(a.inertia, a.omega);
    const auto times = read_times(a.times);
    const std::optional<double> step = read_dt(a.times);
    if (!times && step)
        throw UsageError(fmt::format("{}: needs sample times ({}, or {} and {})", a.times.dt.name,
                                     a.times.t.name, a.times.t_end.name, a.times.samples.name));
    refuse_unused_step(a.times, a.rk4);
    return detail::about_body(a.inertia, a.omega, [&] {
        return solve_body(a.times, body.inertia, body.omega, times, step, a.rk4);
    });
}

}  // namespace quartic::api
