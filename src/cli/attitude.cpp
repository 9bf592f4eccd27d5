// SPDX-License-Identifier: BSD-3-Clause
// quartic-report attitude: the exact orientation of a torque-free body (api::attitude;
// docs/design.md §2, "Attitude of a torque-free body"): without times its precession as
// JSON, with them the quaternion, the rotation matrix and the body rates as CSV.
#include <array>
#include <memory>
#include <string>
#include <variant>

#include <CLI/CLI.hpp>

#include "api/attitude.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "cli/text.hpp"
#include "report/json.hpp"

namespace quartic::cli {

namespace {

struct AttitudeFlags {
    api::AttitudeArgs args;
    ValueFlags flags;
};

void print_samples(const api::AttitudeSamples& s) {
    std::string csv = "t,qx,qy,qz,qw,r11,r12,r13,r21,r22,r23,r31,r32,r33,w1,w2,w3\n";
    for (std::size_t i = 0; i < s.t.size(); ++i) {
        const auto& q = s.quaternion[i];
        const auto& R = s.rotation[i];
        const auto& w = s.omega[i];
        append_csv_row(
            csv, std::array{s.t[i], q.x, q.y, q.z, q.w, R[0][0], R[0][1], R[0][2], R[1][0], R[1][1],
                            R[1][2], R[2][0], R[2][1], R[2][2], w[0], w[1], w[2]});
    }
    write_stdout(csv);
}

void run_attitude(const AttitudeFlags& f) {
    f.flags.read();
    const auto result = api::attitude(f.args);
    if (const auto* doc = std::get_if<report::Json>(&result))
        write_stdout(report::dump(*doc) + "\n");
    else
        print_samples(std::get<api::AttitudeSamples>(result));
}

}  // namespace

Subcommand add_attitude(CLI::App& app) {
    auto flags = std::make_shared<AttitudeFlags>();
    CLI::App* sub = app.add_subcommand(
        "attitude",
        "Torque-free rigid body: the exact orientation at any times as CSV, or its "
        "precession as JSON");
    sub->footer(
        "Without times: JSON of L (|L|), reference_axis, mean_precession_rate and "
        "precession_rate_period. With --t or --t-end/--samples: CSV of the unit quaternion "
        "(qx,qy,qz,qw, scalar last, qw >= 0), the rotation matrix r11..r33 (body to "
        "inertial, by rows; the inertial Z axis along the angular momentum L) and the body "
        "rates w1..w3.");
    add_body_flags(*sub, flags->flags, flags->args.inertia, flags->args.omega);
    add_time_flags(*sub, flags->flags, flags->args.times, false);
    return {sub, [flags] { run_attitude(*flags); }};
}

}  // namespace quartic::cli
