// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Input checks of a torque-free body (internal to the core layer).
#include "core/rigid_body.hpp"

namespace quartic::core::detail {

// Throws DomainError unless every moment is positive and finite and ω(0) is a finite,
// nonzero vector.
void check_body(const char* fn, const Vec3& I, const Vec3& w);

}  // namespace quartic::core::detail
