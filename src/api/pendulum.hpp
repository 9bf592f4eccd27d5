// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// pendulum: the plane pendulum θ'' + ω0² sin θ = 0 (docs/design.md §2, "The pendulum"):
// core::PendulumMotion behind the command `quartic-report pendulum` and the Python
// module's quartic.pendulum.
//
//   PendulumArgs a;
//   a.omega0 = {"omega0", 1.0};
//   a.energy = {"energy", 1.5};
//   const report::Json doc = std::get<report::Json>(pendulum(a));  // the parameters
#include <variant>
#include <vector>

#include "api/arguments.hpp"
#include "api/equation.hpp"
#include "report/json.hpp"

namespace quartic::api {

struct PendulumArgs {
    Param<double> omega0{}, energy{}, theta0{}, dtheta0{};
    Param<double> tol{};  // lines down to this size relative to the largest, in (0, 1)
    TimeArgs times;
    bool rk4 = true;  // false: the exact motion alone (the RK4 columns, dt and drift NaN)
};

// The exact θ and θ' at the times beside RK4 from the same start.
struct PendulumSamples {
    std::vector<double> t, theta, dtheta, theta_rk4, dtheta_rk4;
    double dt = 0, energy_drift = 0;
};

// Without times the parameters as JSON (omega0, energy, regime, k, k2, kp2, K, K_prime,
// T, period, Omega0, decay, theta_max, rate_dc, shift, rate_harmonics, angle_harmonics);
// with them the samples.
std::variant<report::Json, PendulumSamples> pendulum(const PendulumArgs& a);

}  // namespace quartic::api
