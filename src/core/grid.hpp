// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Sample grids: n values from lo to hi, both ends exact.
//
//   linear_grid(0, 1, 5) == {0, 0.25, 0.5, 0.75, 1}
//   linear_grid(2, 3, 1) == {2}      (one point: lo)
//   linear_grid(2, 3, 0) == {}
//   log_grid(1e-8, 1, 9): evenly spaced in log, 1e-8 ... 1
#include <vector>

#include <quartic/export.hpp>

namespace quartic::core {

// Throws DomainError for n < 0 or a non-finite end.
QUARTIC_API std::vector<double> linear_grid(double lo, double hi, int n);
// The same in log: lo and hi must be positive.
QUARTIC_API std::vector<double> log_grid(double lo, double hi, int n);

}  // namespace quartic::core
