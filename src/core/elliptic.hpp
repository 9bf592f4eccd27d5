// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Complete and incomplete elliptic integrals of the first kind, taken from k² and
// k'² = 1 - k² as the caller computed them (never by forming 1 - k² here), through
// Carlson's symmetric integral R_F (boost::math::ellint_rf).

#include <quartic/export.hpp>

namespace quartic::core {

// Re K(k) for any k² >= 0 given with its k'² = 1 - k² (negative when k > 1).
// k < 1: K = R_F(0, k'², 1) (DLMF 19.25.1); k > 1: Re K(k) = K(1/k)/k = R_F(0, -k'², k²)
// by the homogeneity of R_F (DLMF 19.20.1). Infinite at k = 1.
QUARTIC_API double complete_K(double k2, double kp2);

// K'(k) = K(k') = R_F(0, k², 1) for k < 1; for k > 1 the analytic continuation
// K(sqrt(1 - 1/k²))/k equals the same R_F(0, k², 1). Infinite at k = 0.
QUARTIC_API double complete_K_prime(double k2);

// F(φ, k) for k < 1 and any real φ: sinφ R_F(cos²φ, cos²φ + k'² sin²φ, 1) on
// |φ| <= π/2 (DLMF 19.25.5), extended by F(φ + mπ) = F(φ) + 2mK (DLMF 19.2.10).
QUARTIC_API double incomplete_F(double phi, double k2, double kp2);

// F(φ, k) for φ in [-π, π] given by its sine and cosine (s² + c² = 1), so that no
// digits are lost to rounding φ itself near ±π/2 where F is steep (k' small):
// s R_F(c², c² + k'² s², 1) for c >= 0, and ±2K - s R_F(c², c² + k'² s², 1) for c < 0
// (DLMF 19.25.5, 19.2.10). This is what a time shift from a state (x0, v0) needs.
QUARTIC_API double incomplete_F_at(double s, double c, double k2, double kp2);

// The nome q = exp(-πK'/K) of a modulus k <= 1/sqrt2 (k² <= k'², both given), and
// sqrt(q)/k, which tends to 1/4 as k -> 0 and stays accurate where q underflows.
// With ε = (1 - sqrt k')/(2(1 + sqrt k')) = k² ρ², ρ = 1/(sqrt(2(1 + k')) (1 + sqrt k'))
// (formed without cancellation), q = ε (1 + 2ε⁴ + 15ε⁸ + 150ε¹² + 1707ε¹⁶ + ...)
// (A&S 17.3.21): ε <= 0.0433 here, so the series is exact to 1e-23 relative, and each
// result errs by a few units in the last place. (exp(-πK'/(2K)) would multiply the
// rounding of its exponent by the exponent itself, ln(4/k): 690 at k = 1e-300.)
struct Nome {
    double q = 0;            // exp(-πK'/K)
    double root_over_k = 0;  // sqrt(q)/k
};
QUARTIC_API Nome small_modulus_nome(double k2, double kp2);

}  // namespace quartic::core
