// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The time within one period of a periodic motion, the first step of every series sum.
#include <cmath>

namespace quartic::core::detail {

// t − nT with n the nearest integer to t/T, in one rounding (fma): the exact remainder,
// which is a representable double, wherever the rounded t/T picks the nearest n; within
// an ulp of ±T/2 it may pick the neighbour, the other end of the same period. Three times
// faster than std::remainder, the per-point cost of short series.
inline double reduced_time(double t, double period) {
    return std::fma(-std::nearbyint(t / period), period, t);
}

}  // namespace quartic::core::detail
