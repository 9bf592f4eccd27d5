// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A drawn solution compared with its RK4 reference at the same times.
#include <functional>
#include <vector>

#include "core/rk4.hpp"
#include "core/taxonomy.hpp"

namespace quartic::report::detail {

// A drawn solution against its RK4 reference at the same times.
struct Comparison {
    std::vector<double> t;          // every sample compared, ascending
    std::vector<double> reference;  // the drawn solution there
    core::Trajectory1D rk4;         // RK4 there
    double max_error = 0;           // max |reference - rk4.x|; +inf when RK4 ran away
    // The first |t| at which RK4 was no longer finite (an unbound motion it followed off
    // to infinity, e.g. off the (-1,+1) separatrix); NaN when it stayed finite. Samples
    // from there on are not compared.
    double runaway_after = 0;
};

// RK4 from (x0, v0) at every time of `times` (any order), compared with `solution`.
Comparison compare_with_rk4(const core::Quartic& u, double x0, double v0, std::vector<double> times,
                            double dt, const std::function<double(double)>& solution);

// The RK4 values of `c` at those of `times` that it compared.
struct Samples {
    std::vector<double> t, x;
};
Samples rk4_at(const Comparison& c, const std::vector<double>& times);

}  // namespace quartic::report::detail
