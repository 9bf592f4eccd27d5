// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pieces of the NAME.json data shared by the kinds (docs/design.md §3, "The JSON of a
// figure").
#include <array>
#include <vector>

#include "report/json.hpp"

namespace quartic::report::detail {

// The NAME.json data of a figure with cases: `head` (the kind's own settings), then
// samples, markers, tolerance and the cases.
Json cases_data(Json::Object head, int samples, int markers, double tolerance, Json cases);

// {"x0": .., "v0": ..}.
Json state_json(double x0, double v0);

// [x0, x1, ...]: a sampled curve.
Json numbers_json(const std::vector<double>& v);

// [v0, v1, v2]: a core::Vec3 (moments, ω, a size) as the figures' JSON gives it.
Json vec_json(const std::array<double, 3>& v);

}  // namespace quartic::report::detail
