// SPDX-License-Identifier: BSD-3-Clause
// attitude: the exact orientation of a torque-free body (Landau & Lifshitz §37; docs/design.md
// §2, "Attitude of a torque-free body") at the requested times.
#include "api/attitude.hpp"

#include <array>
#include <cstdint>

#include "api/detail/body.hpp"
#include "api/detail/require_finite.hpp"

namespace quartic::api {

namespace {

report::Json attitude_json(const core::TorqueFreeAttitude& a) {
    return report::Json::object({{"L", a.angular_momentum()},
                                 {"reference_axis", std::int64_t(a.reference_axis())},
                                 {"mean_precession_rate", a.mean_rate()},
                                 {"precession_rate_period", a.rate_period()}});
}

AttitudeSamples sample(const core::TorqueFreeAttitude& a, const std::vector<double>& times) {
    AttitudeSamples s{times, std::vector<core::Matrix3>(times.size()), {}, {}};
    a.rotations(s.t, s.rotation);
    s.quaternion.reserve(times.size());
    s.omega.reserve(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        const core::Matrix3& R = s.rotation[i];
        const core::Quaternion q = core::quaternion_of(R);
        const core::Vec3 w = a.body().omega(times[i]);
        detail::require_finite(std::array{times[i], q.x, q.y, q.z, q.w, w[0], w[1], w[2]},
                               "t,qx,qy,qz,qw,w1,w2,w3");
        detail::require_finite(std::array{times[i], R[0][0], R[0][1], R[0][2], R[1][0], R[1][1],
                                          R[1][2], R[2][0], R[2][1], R[2][2]},
                               "t,r11,r12,r13,r21,r22,r23,r31,r32,r33");
        s.quaternion.push_back(q);
        s.omega.push_back(w);
    }
    return s;
}

}  // namespace

std::variant<report::Json, AttitudeSamples> attitude(const AttitudeArgs& a) {
    const detail::BodyArgs body = detail::read_body(a.inertia, a.omega);
    const auto times = read_times(a.times);
    return detail::about_body(a.inertia, a.omega,
                              [&]() -> std::variant<report::Json, AttitudeSamples> {
                                  const core::TorqueFreeAttitude attitude(body.inertia, body.omega);
                                  if (!times) return attitude_json(attitude);
                                  return sample(attitude, *times);
                              });
}

}  // namespace quartic::api
