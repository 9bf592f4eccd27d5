// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The torque-free body's arguments, shared by spacecraft and attitude: each refused with
// a UsageError naming the argument (docs/design.md §3, "The command layer").
#include <vector>

#include "api/arguments.hpp"
#include "core/rigid_body.hpp"

namespace quartic::api::detail {

// Given, else "NAME: required".
void require_given(const Param<std::vector<double>>& arg);
// Three positive moments that a body can have (the triangle inequality), any order.
core::Vec3 read_inertia(const Param<std::vector<double>>& arg);
// Three rates, not all zero.
core::Vec3 read_omega(const Param<std::vector<double>>& arg);

}  // namespace quartic::api::detail
