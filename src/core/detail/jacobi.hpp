// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// sn, cn, dn(u, m) for a modulus m given with its complement mc = sqrt(1 - m²), so that
// nothing is lost to forming mc from m near m = 1 (internal to the core layer; the Wick
// rotation and the pendulum use it; docs/design.md §2).

namespace quartic::core::detail {

struct Jacobi {
    double sn = 0, cn = 1, dn = 1;
};

// Boost's jacobi_elliptic where mc >= 1/2; below, the descending AGM of A&S 16.4
// started from b0 = mc; dn formed as sqrt(mc² + m² cn²) in both cases.
Jacobi jacobi(double u, double m, double mc);

}  // namespace quartic::core::detail
