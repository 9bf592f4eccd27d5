// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Accuracy bookkeeping for the core tests: the worst error over a reference table and
// the row it happened at, so that a failing CHECK names its case.
#include <cmath>
#include <limits>
#include <sstream>
#include <functional>
#include <string>

#include <catch2/catch.hpp>

#include "core/taxonomy.hpp"
#include "reference_table.hpp"

namespace quartic::test {

// "<label> t=<t>": where in a motion table a comparison was made.
inline std::string label_and_time(const ReferenceTable& t, std::size_t row) {
    std::string w = t.text(row, "label");
    w.append(" t=").append(t.text(row, "t"));
    return w;
}

struct WorstError {
    double value = 0;
    std::string where;
    void update(double err, const std::string& at) {
        if (!(err <= value)) {  // a NaN counts as the worst
            value = std::isnan(err) ? std::numeric_limits<double>::infinity() : err;
            where = at;
        }
    }
    // "worst 1.2e-16 at <row>", for INFO (Catch prints doubles in fixed notation).
    std::string describe() const {
        std::ostringstream os;
        os.precision(3);
        os << "worst " << value;
        if (!where.empty()) os << " at " << where;
        return os.str();
    }
};

inline double relative_error(double got, double want) {
    if (got == want) return 0;  // also equal infinities
    return std::abs(got - want) / std::abs(want);
}

// The backbone quartic of archetype (σ, γ): c4 = σ/2, c2 = γ.
inline core::Quartic bb(int sigma, int gamma) { return core::backbone_quartic({sigma, gamma}); }

// A motion under test: position and velocity at t, and its period (inf if none).
struct Trajectory {
    std::function<double(double)> x, v;
    double T = 0;
};

// Errors against a motion table (columns label, t, x, v, amplitude, vmax): positions in
// units of the amplitude, velocities in units of the largest |v| on the orbit, within
// three periods (or on a separatrix) and beyond (20.3 periods, where the rounding of T
// has become a phase error ~20 times larger).
struct TrajectoryErrors {
    WorstError x_near, v_near, x_far, v_far;
};

template <class Make>
TrajectoryErrors compare_trajectories(const ReferenceTable& t, Make make) {
    TrajectoryErrors e;
    Trajectory traj;
    std::string last;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t.text(i, "label") != last) {
            last = t.text(i, "label");
            traj = make(t, i);
        }
        const double tt = t.number(i, "t");
        const bool near = !(std::abs(tt) > 3 * traj.T);
        const std::string at = label_and_time(t, i);
        (near ? e.x_near : e.x_far)
            .update(std::abs(traj.x(tt) - t.number(i, "x")) / t.number(i, "amplitude"), at);
        (near ? e.v_near : e.v_far)
            .update(std::abs(traj.v(tt) - t.number(i, "v")) / t.number(i, "vmax"), at);
    }
    return e;
}

inline void check_trajectory_errors(const TrajectoryErrors& e, double tol) {
    INFO("x within 3 T: " << e.x_near.describe());
    INFO("v within 3 T: " << e.v_near.describe());
    INFO("x at 20.3 T: " << e.x_far.describe());
    INFO("v at 20.3 T: " << e.v_far.describe());
    CHECK(e.x_near.value <= tol);
    CHECK(e.v_near.value <= tol);
    CHECK(e.x_far.value <= tol);
    CHECK(e.v_far.value <= tol);
}

}  // namespace quartic::test
