// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// attitude: the exact orientation of a torque-free body at any times (docs/design.md §3,
// "The command layer"; §2, "Attitude of a torque-free body"): core::TorqueFreeAttitude
// behind the command `quartic-report attitude` and the Python module's quartic.attitude.
//
//   AttitudeArgs a;
//   a.inertia = {"inertia", std::vector{3.0, 8.0, 5.0}};
//   a.omega = {"omega", std::vector{1.0, 0.1, 0.2}};
//   a.times.t = {"t", std::vector{0.0, 1.5}};
//   const auto samples = std::get<AttitudeSamples>(attitude(a));
#include <variant>
#include <vector>

#include "api/arguments.hpp"
#include "api/equation.hpp"
#include "core/attitude.hpp"
#include "report/json.hpp"

namespace quartic::api {

struct AttitudeArgs {
    Param<std::vector<double>> inertia{}, omega{};
    TimeArgs times;
};

// At each time t[i]: the rotation R (body -> inertial, the inertial Z axis along the
// angular momentum L, the inertial X axis the line of nodes at t = 0, as the attitude
// figures draw it: R · (I ω) = |L| e_Z), its unit quaternion (w >= 0) and the body rates
// ω in the user's order of the axes.
struct AttitudeSamples {
    std::vector<double> t;
    std::vector<core::Matrix3> rotation;
    std::vector<core::Quaternion> quaternion;
    std::vector<core::Vec3> omega;
};

// Without times the object `quartic-report attitude` prints (|L|, the reference axis, the
// precession's mean rate and period), with them the samples.
std::variant<report::Json, AttitudeSamples> attitude(const AttitudeArgs& a);

}  // namespace quartic::api
