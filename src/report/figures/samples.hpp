// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Sample grids of the figure builders: merged grids, a function sampled on one, the
// largest difference of two samplings.
#include <functional>
#include <span>
#include <vector>

#include "core/grid.hpp"

namespace quartic::report::detail {

// The union of two sample grids, sorted, without repeats.
std::vector<double> merged(std::vector<double> a, const std::vector<double>& b);

// f at every x.
std::vector<double> sampled(const std::vector<double>& x, const std::function<double(double)>& f);

// max |a[i] - b[i]|.
double max_abs_difference(std::span<const double> a, std::span<const double> b);

}  // namespace quartic::report::detail
