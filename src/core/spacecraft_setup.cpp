// SPDX-License-Identifier: BSD-3-Clause
#include "core/spacecraft_setup.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include <boost/math/tools/roots.hpp>

#include "core/detail/messages.hpp"
#include "core/elliptic.hpp"

namespace quartic::core {

namespace {

constexpr const char* setup_fn = "quartic::core::normalized_body";

void check_C1(const char* fn, double C1) {
    if (!(C1 > 0) || !std::isfinite(C1))
        throw detail::domain_error(fn, "needs a positive finite C1; got", C1);
}

void check_moments(const Vec3& I) {
    for (double m : I)
        if (!(m > 0) || !std::isfinite(m))
            throw detail::domain_error(setup_fn, "needs positive finite moments; got I = (", I[0],
                                       ",", I[1], ",", I[2], ")");
    if (!(I[0] > I[1] && I[1] > I[2]))
        throw detail::domain_error(setup_fn, "needs the moments sorted I1 > I2 > I3; got I = (",
                                   I[0], ",", I[1], ",", I[2], ")");
}

// k = sqrt(1 - k'²) as 1 - k'²/(1 + sqrt(1 - k'²)): one rounding at the end, so k near 1
// is the double nearest the exact value (to within an ulp).
double modulus_from_gap(double kp2) { return 1 - kp2 / (1 + std::sqrt(1 - kp2)); }

NormalizedBody build(double C1, double kp2, double T, const Vec3& moments, StartPhase phase) {
    check_moments(moments);
    NormalizedBody b;
    b.C1 = C1;
    b.kp2 = kp2;
    b.k = modulus_from_gap(kp2);
    b.C3 = C1 * b.k * b.k;
    b.T = T;
    b.inertia = moments;
    const double r = std::sqrt(C1);
    b.y0 = phase == StartPhase::paper ? Vec3{r, 0, r * b.k} : Vec3{r * std::sqrt(kp2), r * b.k, 0};
    const Vec3 s = scaled_rate_factors(moments);
    for (int i = 0; i < 3; ++i) b.omega0[i] = b.y0[i] / s[i] + 0.0;  // + 0: no -0
    return b;
}

}  // namespace

Vec3 scaled_rate_factors(const Vec3& I) {
    return {std::sqrt((I[0] - I[2]) * (I[0] - I[1]) / (I[1] * I[2])),
            -std::sqrt((I[1] - I[2]) * (I[0] - I[1]) / (I[0] * I[2])),
            std::sqrt((I[1] - I[2]) * (I[0] - I[2]) / (I[0] * I[1]))};
}

double dzhanibekov_gap(double C1, double T) {
    constexpr const char* fn = "quartic::core::dzhanibekov_gap";
    check_C1(fn, C1);
    const double shortest = 2 * std::numbers::pi / std::sqrt(C1);
    if (!(T > shortest) || !std::isfinite(T))
        throw detail::domain_error(fn, "needs a finite period T above 2π/√C1 =", shortest,
                                   "(the clock of C3 -> 0, eq:Dzhanibekov_period); got T =", T);
    // K = T√C1/4 > π/2. K(k'²) = R_F(0, k'², 1) falls from +inf (k'² -> 0) to π/2 (k'² = 1).
    const double K = T * std::sqrt(C1) / 4;
    auto residual = [K](double kp2) { return complete_K(1 - kp2, kp2) - K; };
    // K ≈ ln(4/k') near k'² = 0, so at k'² = e^{-2K} the integral is about K + ln 4:
    // the root lies above it (checked), unless that underflows.
    double lo = std::max(std::exp(-2 * K), 1e-300);
    if (residual(lo) < 0)
        throw detail::domain_error(fn, "the period T =", T, "needs k'² below", lo,
                                   ", closer to the separatrix than a double can resolve");
    std::uintmax_t iterations = 200;
    const auto [a, b] = boost::math::tools::toms748_solve(
        residual, lo, 1.0, boost::math::tools::eps_tolerance<double>(52), iterations);
    return a + (b - a) / 2;
}

NormalizedBody normalized_body(double C1, double T, const Vec3& moments, StartPhase phase) {
    return build(C1, dzhanibekov_gap(C1, T), T, moments, phase);
}

NormalizedBody normalized_body_at_gap(double C1, double kp2, const Vec3& moments,
                                      StartPhase phase) {
    constexpr const char* fn = "quartic::core::normalized_body_at_gap";
    check_C1(fn, C1);
    if (!(kp2 > 0 && kp2 < 1)) throw detail::domain_error(fn, "needs 0 < 1 - C3/C1 < 1; got", kp2);
    const double T = 4 * complete_K(1 - kp2, kp2) / std::sqrt(C1);
    return build(C1, kp2, T, moments, phase);
}

}  // namespace quartic::core
