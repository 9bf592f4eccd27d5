// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The torque-free body's arguments, shared by spacecraft and attitude: each refused with
// a UsageError naming the argument (docs/design.md §3, "The command layer").
#include <vector>

#include "api/arguments.hpp"
#include "core/error.hpp"
#include "core/rigid_body.hpp"

namespace quartic::api::detail {

// Given, else "NAME: required".
void require_given(const Param<std::vector<double>>& arg);
// Three positive moments that a body can have (the triangle inequality), any order.
core::Vec3 read_inertia(const Param<std::vector<double>>& arg);
// Three rates, not all zero.
core::Vec3 read_omega(const Param<std::vector<double>>& arg);

// The body the two arguments set: each given, read_inertia and read_omega.
struct BodyArgs {
    core::Vec3 inertia, omega;
};
BodyArgs read_body(const Param<std::vector<double>>& inertia,
                   const Param<std::vector<double>>& omega);

// compute(), what the core refuses about the body (core::DomainError) reported against the
// arguments that set it: UsageError("inertia, omega: <the core's message>").
[[noreturn]] void refuse_body(const Param<std::vector<double>>& inertia,
                              const Param<std::vector<double>>& omega, const core::DomainError& e);
template <class Compute>
auto about_body(const Param<std::vector<double>>& inertia, const Param<std::vector<double>>& omega,
                Compute&& compute) {
    try {
        return compute();
    } catch (const core::DomainError& e) {
        refuse_body(inertia, omega, e);
    }
}

}  // namespace quartic::api::detail
