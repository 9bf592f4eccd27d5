// SPDX-License-Identifier: BSD-3-Clause
// spacecraft: torque-free rotation of a rigid body (paper Section 4 and its Method): the
// shared clock, branch and per-axis spectra, or with times the spectral ω(t) next to an
// RK4 integration of Euler's equations.
#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "api/commands.hpp"
#include "api/detail/require_finite.hpp"
#include "core/error.hpp"
#include "core/rigid_body.hpp"

namespace quartic::api {

namespace {

using Vector = Param<std::vector<double>>;

core::Vec3 read_vec3(const Vector& arg, std::string_view expected) {
    const std::vector<double>& items = finite_list(arg);
    if (items.size() != 3)
        throw UsageError(fmt::format("{}: expected {}, got {} number{} in {}", arg.name, expected,
                                     items.size(), items.size() == 1 ? "" : "s", shown(arg)));
    return {items[0], items[1], items[2]};
}

core::Vec3 read_inertia(const Vector& arg) {
    constexpr std::string_view expected = "three positive moments I1,I2,I3";
    const core::Vec3 I = read_vec3(arg, expected);
    if (!std::all_of(I.begin(), I.end(), [](double x) { return x > 0; }))
        throw UsageError(fmt::format("{}: expected {}, got {}", arg.name, expected, shown(arg)));
    if (const auto broken = core::triangle_violation(I))
        throw UsageError(
            fmt::format("{}: expected moments a body can have (each at most the sum "
                        "of the other two), got {}: {}",
                        arg.name, shown(arg), *broken));
    return I;
}

core::Vec3 read_omega(const Vector& arg) {
    const core::Vec3 w = read_vec3(arg, "three rates W1,W2,W3");
    if (std::all_of(w.begin(), w.end(), [](double x) { return x == 0; }))
        throw UsageError(
            fmt::format("{}: expected a nonzero angular velocity, got {} (a body at rest)",
                        arg.name, shown(arg)));
    return w;
}

void require_given(const Vector& arg) {
    if (!arg.given()) throw UsageError(fmt::format("{}: required", arg.name));
}

// The JSON of the body, or with times its rates beside RK4.
std::variant<report::Json, BodyRates> solve_body(const TimeArgs& f, const core::Vec3& I,
                                                 const core::Vec3& w0,
                                                 const std::optional<std::vector<double>>& times,
                                                 std::optional<double> step) {
    const core::TorqueFreeBody body(I, w0);
    if (!times) return report::body_json(body);
    const double dt = step ? *step : core::default_rk4_step(I, w0);
    check_step_count(f, *times, dt);
    core::TrajectoryBody rk4 = core::rk4_rigid_body(I, w0, *times, dt);
    BodyRates rates{std::move(rk4.t),  {}, std::move(rk4.omega), rk4.dt, rk4.energy_drift,
                    rk4.momentum_drift};
    rates.spectral.reserve(rates.t.size());
    for (std::size_t i = 0; i < rates.t.size(); ++i) {
        const core::Vec3 w = body.omega(rates.t[i]);
        const core::Vec3& r = rates.rk4[i];
        detail::require_finite(std::array{rates.t[i], w[0], w[1], w[2], r[0], r[1], r[2]},
                               "t,w1_spectral,w2_spectral,w3_spectral,w1_rk4,w2_rk4,w3_rk4");
        rates.spectral.push_back(w);
    }
    return rates;
}

}  // namespace

std::variant<report::Json, BodyRates> spacecraft(const SpacecraftArgs& a) {
    require_given(a.inertia);
    require_given(a.omega);
    const core::Vec3 I = read_inertia(a.inertia);
    const core::Vec3 w0 = read_omega(a.omega);
    const auto times = read_times(a.times);
    const std::optional<double> step = read_dt(a.times);
    if (!times && step)
        throw UsageError(fmt::format("{}: needs sample times ({}, or {} and {})", a.times.dt.name,
                                     a.times.t.name, a.times.t_end.name, a.times.samples.name));
    try {
        return solve_body(a.times, I, w0, times, step);
    } catch (const core::DomainError& e) {
        // What the core refuses about the body is reported against the arguments that set it.
        throw UsageError(fmt::format("{}, {}: {}", a.inertia.name, a.omega.name, e.what()));
    }
}

}  // namespace quartic::api
