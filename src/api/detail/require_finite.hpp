// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <span>
#include <string_view>

namespace quartic::api::detail {

// A computed row must be finite: a NaN or infinity there is an internal failure
// (std::runtime_error naming the column of `header` and the time), never data.
void require_finite(std::span<const double> row, std::string_view header);

}  // namespace quartic::api::detail
