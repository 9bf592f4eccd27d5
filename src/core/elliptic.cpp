// SPDX-License-Identifier: BSD-3-Clause
#include "core/elliptic.hpp"

#include <boost/math/special_functions/ellint_rf.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/detail/messages.hpp"

namespace quartic::core {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The modulus pair must be real and finite, with k² >= 0 (k'² may be negative: k > 1).
void check_modulus(const char* fn, double k2, double kp2) {
    if (!std::isfinite(k2) || !std::isfinite(kp2) || k2 < 0 || kp2 > 1)
        throw detail::domain_error(fn, "needs 0 <= k^2 and k'^2 <= 1, both finite; got k^2 =", k2,
                                   "and k'^2 =", kp2);
}

}  // namespace

double complete_K(double k2, double kp2) {
    check_modulus("quartic::core::complete_K", k2, kp2);
    if (kp2 > 0) return boost::math::ellint_rf(0.0, kp2, 1.0);  // DLMF 19.25.1
    if (kp2 == 0) return inf;
    // k > 1: Re K(k) = K(1/k)/k (DLMF 19.7.3) = R_F(0, 1 - 1/k², 1)/k = R_F(0, -k'², k²)
    // by the homogeneity R_F(λx, λy, λz) = R_F(x, y, z)/sqrt(λ) (DLMF 19.20.1 context).
    return boost::math::ellint_rf(0.0, -kp2, k2);
}

double complete_K_prime(double k2) {
    if (!std::isfinite(k2) || k2 < 0)
        throw detail::domain_error("quartic::core::complete_K_prime",
                                   "needs a finite k^2 >= 0; got k^2 =", k2);
    if (k2 == 0) return inf;
    // K'(k) = K(k') = R_F(0, k², 1); for k > 1, K(sqrt(1 - 1/k²))/k = R_F(0, 1/k², 1)/k
    // = R_F(0, 1, k²) = R_F(0, k², 1) (symmetry and homogeneity of R_F).
    return boost::math::ellint_rf(0.0, k2, 1.0);
}

double incomplete_F_at(double s, double c, double k2, double kp2) {
    check_modulus("quartic::core::incomplete_F_at", k2, kp2);
    if (kp2 < 0)
        throw detail::domain_error("quartic::core::incomplete_F_at",
                                   "needs k <= 1; got k'^2 =", kp2);
    const double c2 = c * c;
    const double y = c2 + kp2 * s * s;
    // R_F(c², c² + k'² s², 1) (DLMF 19.25.5); two zero arguments mean F = ±inf (k = 1,
    // φ = ±π/2).
    const double rf = (c2 == 0 && y == 0) ? inf : boost::math::ellint_rf(c2, y, 1.0);
    const double part = s == 0 ? 0.0 : s * rf;
    if (!std::signbit(c)) return part;
    // |φ| > π/2: F(φ) = ±2K - F(±π - φ) (DLMF 19.2.10); φ = π itself gives +2K.
    return std::copysign(2 * complete_K(k2, kp2), s) - part;
}

Nome small_modulus_nome(double k2, double kp2) {
    check_modulus("quartic::core::small_modulus_nome", k2, kp2);
    if (k2 > kp2)
        throw detail::domain_error("quartic::core::small_modulus_nome",
                                   "needs k^2 <= k'^2 (k <= 1/sqrt 2); got k^2 =", k2,
                                   "and k'^2 =", kp2);
    // A&S 17.3.21: ε = (1 - sqrt k')/(2(1 + sqrt k')); 1 - sqrt k' = k²/((1 + k')(1 + sqrt k')).
    const double kp = std::sqrt(kp2);
    const double rho = 1 / (std::sqrt(2 * (1 + kp)) * (1 + std::sqrt(kp)));
    const double eps = k2 * rho * rho;
    const double e4 = (eps * eps) * (eps * eps);
    const double series = 1 + e4 * (2 + e4 * (15 + e4 * (150 + e4 * 1707)));  // q/ε
    return {eps * series, rho * std::sqrt(series)};
}

double incomplete_F(double phi, double k2, double kp2) {
    if (!std::isfinite(phi))
        throw detail::domain_error("quartic::core::incomplete_F", "needs a finite phi; got", phi);
    check_modulus("quartic::core::incomplete_F", k2, kp2);
    if (kp2 < 0)
        throw detail::domain_error("quartic::core::incomplete_F", "needs k <= 1; got k'^2 =", kp2);
    // φ = mπ + ψ with |ψ| <= π/2 (Cody-Waite reduction with a two-part π);
    // F(mπ + ψ) = 2mK + F(ψ) (DLMF 19.2.10).
    constexpr double pi_hi = std::numbers::pi;
    constexpr double pi_lo = 1.2246467991473532e-16;  // π - pi_hi
    const double m = std::nearbyint(phi / pi_hi);
    const double psi = std::fma(-m, pi_hi, phi) - m * pi_lo;
    const double f = incomplete_F_at(std::sin(psi), std::abs(std::cos(psi)), k2, kp2);
    if (m == 0) return f;
    return f + 2 * m * complete_K(k2, kp2);
}

}  // namespace quartic::core
