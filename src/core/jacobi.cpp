// SPDX-License-Identifier: BSD-3-Clause
// Jacobi's sn, cn, dn from a modulus and its exact complement (docs/design.md §2).
#include "core/detail/jacobi.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include <boost/math/policies/policy.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

namespace quartic::core::detail {
namespace {

// Boost's Jacobi functions without the promotion to long double (~0.3 µs a call against
// ~2 µs, docs/design.md §2).
using Fast = boost::math::policies::policy<boost::math::policies::promote_double<false>>;

// The descending AGM of A&S 16.4 from a0 = 1, b0 = mc, c0 = m, to c_N below ε.
struct Agm {
    std::array<double, 64> a{}, b{}, c{};
    std::size_t n = 0;
};
Agm agm(double m, double mc) {
    Agm g;
    g.a[0] = 1;
    g.b[0] = mc;
    g.c[0] = m;
    while (g.n + 1 < g.a.size() && std::abs(g.c[g.n]) > std::numeric_limits<double>::epsilon()) {
        const std::size_t i = g.n++;
        g.a[i + 1] = (g.a[i] + g.b[i]) / 2;
        g.b[i + 1] = std::sqrt(g.a[i] * g.b[i]);
        g.c[i + 1] = (g.a[i] - g.b[i]) / 2;
    }
    return g;
}

// χ - asin(r sin χ) for |χ| <= π and r = c1/a1 = (1 - mc)/(1 + mc), without the
// cancellation of the two near r = 1: with θ = asin(r sin χ), cos θ = Q =
// hypot(√(1 - r²), r cos χ) (1 - r² = b1²/a1², exact from mc), sin(χ - θ) =
// sin χ (Q - r cos χ), Q - r cos χ formed as (1 - r²)/(Q + r cos χ) where cos χ >= 0,
// and cos(χ - θ) = cos χ Q + r sin²χ; χ - θ lies in (-π, π].
double last_landen_step(const Agm& g, double chi) {
    const double r = g.c[1] / g.a[1], root = g.b[1] / g.a[1];
    const double s = std::sin(chi), c = std::cos(chi);
    const double Q = std::hypot(root, r * c);
    const double gap = c >= 0 ? root * root / (Q + r * c) : Q - r * c;
    return std::atan2(s * gap, c * Q + r * s * s);
}

// sn and cn by the descending AGM started from b0 = mc: φ_N = 2^N a_N u,
// φ_{n-1} = (φ_n + asin(c_n/a_n sin φ_n))/2, sn = sin φ_0, cn = cos φ_0. Where φ_0 > π/4
// (toward the pole u = K) cos φ_0 loses its digits: cn ≈ mc (K - u) is small (near the
// harmonic limit mc = k ~ 1e-5) while φ_0 carries an absolute error, and the last step
// adds φ_1 > π/2 to an asin near π - φ_1 (2e-10 relative at 0.999 τ*, ε = 1e-10). There
// the recurrence runs on χ_n = 2^n π/2 - φ_n instead, exact rewritings: χ_N = 2^N (π/2 -
// a_N u) (one fma against π/2 in two parts), χ_{n-1} = (χ_n + asin(c_n/a_n sin χ_n))/2
// for n >= 2 (2^n π/2 a multiple of 2π), χ_0 = (χ_1 - asin(c_1/a_1 sin χ_1))/2 by
// last_landen_step, and cn = sin χ_0, sn = cos χ_0.
Jacobi jacobi_agm(double u, double m, double mc) {
    const Agm g = agm(m, mc);
    const std::size_t n = g.n;
    double phi = std::ldexp(g.a[n] * u, int(n));
    for (std::size_t i = n; i >= 1; --i)
        phi = (phi + std::asin(g.c[i] / g.a[i] * std::sin(phi))) / 2;
    if (!(phi > std::numbers::pi / 4) || n == 0) return {std::sin(phi), std::cos(phi), 1};
    constexpr double half_pi_hi = std::numbers::pi / 2;
    constexpr double half_pi_lo = 6.123233995736766e-17;  // π/2 - half_pi_hi
    double chi = std::ldexp(std::fma(-g.a[n], u, half_pi_hi) + half_pi_lo, int(n));
    for (std::size_t i = n; i >= 2; --i)
        chi = (chi + std::asin(g.c[i] / g.a[i] * std::sin(chi))) / 2;
    chi = std::abs(chi) <= std::numbers::pi
              ? last_landen_step(g, chi) / 2
              : (chi - std::asin(g.c[1] / g.a[1] * std::sin(chi))) / 2;
    return {std::cos(chi), std::sin(chi), 1};
}

}  // namespace

// sn, cn, dn(u, m) for the modulus m with complement mc = sqrt(1 - m²) given separately.
// Boost's jacobi_elliptic forms the complement itself from m (sqrt(2(1-m) - (1-m)²)),
// which for m near 1 carries the rounding of m divided by mc²: at mc = 7e-4 ((+1,+1) at
// ε = 1e-6, where the image has m = k' and mc = k) the pole K(m) moves by 2e-10: measured
// against mpmath, 4.5e-11 relative at 0.9τ* and 1.2e-8 at 0.999τ*. Below mc = 1/2 the
// arithmetic-geometric mean of A&S 16.4 (the algorithm Boost uses) is therefore started
// from the exact complement b0 = mc instead: 4.3e-14 and 1.7e-12 there.
// dn is formed as sqrt(mc² + m² cn²) in both cases: Boost 1.74's dn is wrong near odd
// multiples of K (up to 15% at 1 - k = 1e-12, docs/design.md §2), which is where the
// image's pole lies.
Jacobi jacobi(double u, double m, double mc) {
    Jacobi j;
    if (mc >= 0.5) {
        j.sn = boost::math::jacobi_elliptic(m, u, &j.cn, &j.dn, Fast());
    } else {
        j = jacobi_agm(u, m, mc);
    }
    j.dn = std::sqrt(mc * mc + m * m * j.cn * j.cn);
    return j;
}

}  // namespace quartic::core::detail
