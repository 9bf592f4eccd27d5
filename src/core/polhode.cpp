// SPDX-License-Identifier: BSD-3-Clause
// Polhodes on the momentum sphere (polhode.hpp; Landau & Lifshitz §37).
#include "core/polhode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/detail/messages.hpp"
#include "core/error.hpp"

namespace quartic::core {
namespace {

void check_sorted(const char* fn, const Vec3& I) {
    const bool finite = std::isfinite(I[0]) && std::isfinite(I[1]) && std::isfinite(I[2]);
    if (!finite || !(I[0] > I[1] && I[1] > I[2] && I[2] > 0))
        throw detail::domain_error(fn, "needs moments I1 > I2 > I3 > 0, got", I[0], I[1], I[2]);
}

// The largest deviations of the points from the unit sphere and from the ellipsoid
// Σ L_i²/I_i = 2E.
void deviations(const Vec3& I, Polhode& p) {
    const double twoE = 2 * p.energy;
    for (const Vec3& L : p.L) {
        const double s = L[0] * L[0] + L[1] * L[1] + L[2] * L[2];
        const double e = L[0] * L[0] / I[0] + L[1] * L[1] / I[1] + L[2] * L[2] / I[2];
        p.sphere_deviation = std::max(p.sphere_deviation, std::abs(s - 1));
        p.ellipsoid_deviation = std::max(p.ellipsoid_deviation, std::abs(e - twoE) / twoE);
    }
}

}  // namespace

PolhodeRange polhode_range(const Vec3& I) {
    check_sorted("quartic::core::polhode_range", I);
    return {I[1] / I[0] - 1, I[1] / I[2] - 1};
}

namespace {

// One period of the body's L(t)/|L| (moments sorted I1 > I2 > I3).
Polhode trace(const char* fn, const Vec3& I, const Vec3& omega0, const TorqueFreeBody& body,
              int samples) {
    if (!(std::isfinite(body.T()) && body.T() > 0))
        throw detail::domain_error(fn, "needs a body with a finite period, got ω(0) =", omega0[0],
                                   omega0[1], omega0[2]);
    // A steady spin about axis 1 or 3 (C3 = 0 or C1 = 0) has a period but stays put.
    if (!(body.C1() > 0 && body.C3() > 0))
        throw detail::domain_error(fn,
                                   "needs a motion off the steady spins (its polhode is a "
                                   "point), got ω(0) =",
                                   omega0[0], omega0[1], omega0[2]);
    const double L = std::sqrt(body.L2());
    Polhode p;
    p.branch = body.branch();
    p.delta = 2 * I[1] * body.E() / body.L2() - 1;
    p.energy = body.E() / body.L2();  // E for |L| = 1 (E scales as L²)
    // The axis carrying the DC term: the even_dc one (docs/design.md §2, "Branches and
    // clock"), 1 when C1 > C3, 3 when C3 > C1.
    for (int a = 0; a < 3; ++a)
        if (!body.axes()[std::size_t(a)].odd_parity) p.dc_axis = a + 1;
    // T scales as 1/|ω| ∝ 1/|L| at fixed moments: the body with |L| = 1.
    p.T = body.T() * L;
    p.C1 = body.C1() / body.L2();
    p.C3 = body.C3() / body.L2();
    p.t.resize(std::size_t(samples) + 1);
    p.L.resize(p.t.size());
    for (int j = 0; j <= samples; ++j) {
        const double t = body.T() * j / samples;
        const Vec3 w = body.omega(t);
        p.t[std::size_t(j)] = t * L;
        p.L[std::size_t(j)] = {I[0] * w[0] / L, I[1] * w[1] / L, I[2] * w[2] / L};
    }
    p.dc_sign = p.L.front()[std::size_t(p.dc_axis - 1)] > 0 ? 1 : -1;
    deviations(I, p);
    const Vec3 &a = p.L.front(), &b = p.L.back();
    p.closure = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    return p;
}

void check_samples(const char* fn, int samples) {
    if (samples < 2) throw detail::domain_error(fn, "needs at least 2 samples, got", samples);
}

}  // namespace

Polhode polhode(const Vec3& I, const Vec3& omega0, int samples) {
    constexpr const char* fn = "quartic::core::polhode";
    check_sorted(fn, I);
    check_samples(fn, samples);
    // The curve on the unit sphere, T|L| and C/L² do not depend on |ω|: ω is divided by
    // the power of two at or below its largest component (exact; the body's own
    // normalization gives the same bits), so that L² = |Iω|² cannot overflow or underflow.
    const double rate = std::max({std::abs(omega0[0]), std::abs(omega0[1]), std::abs(omega0[2])});
    const double unit = rate > 0 && std::isfinite(rate) ? std::ldexp(1.0, std::ilogb(rate)) : 1;
    const TorqueFreeBody body(I, {omega0[0] / unit, omega0[1] / unit, omega0[2] / unit});
    return trace(fn, I, omega0, body, samples);
}

Polhode polhode_at(const Vec3& I, double delta, int samples, int sign) {
    constexpr const char* fn = "quartic::core::polhode_at";
    const PolhodeRange r = polhode_range(I);
    if (!(delta > r.lo && delta < r.hi) || delta == 0)
        throw detail::domain_error(fn, "needs δ = 2 I2 E/L² - 1 in (", r.lo, ",", r.hi,
                                   ") and not 0 (the separatrix), got", delta);
    check_samples(fn, samples);
    // I2 - (1 + δ) I3 and (1 + δ) I1 - I2 with δ itself: 1 + δ in doubles would move δ
    // by up to 1.1e-16 (1.1e-4 relative at δ = -1e-12). The body takes C1 - C3 from δ
    // too (TorqueFreeBody::at_distance), not from the rounded start.
    const double d = I[1] * (I[0] - I[2]);
    Vec3 L{std::sqrt(I[0] * ((I[1] - I[2]) - delta * I[2]) / d), 0,
           std::sqrt(I[2] * ((I[0] - I[1]) + delta * I[0]) / d)};
    L[delta < 0 ? 0 : 2] *= sign < 0 ? -1 : 1;
    const Vec3 w0{L[0] / I[0], 0, L[2] / I[2]};
    Polhode p = trace(fn, I, w0, TorqueFreeBody::at_distance(I, w0, delta), samples);
    p.delta = delta;
    p.energy = (1 + delta) / (2 * I[1]);
    p.sphere_deviation = p.ellipsoid_deviation = 0;
    deviations(I, p);
    return p;
}

std::array<Polhode, 2> separatrix_polhodes(const Vec3& I, int samples) {
    constexpr const char* fn = "quartic::core::separatrix_polhodes";
    check_sorted(fn, I);
    if (samples < 2) throw detail::domain_error(fn, "needs at least 2 samples, got", samples);
    const double d = I[1] * (I[0] - I[2]);
    const double a1 = std::sqrt(I[0] * (I[1] - I[2]) / d), a3 = std::sqrt(I[2] * (I[0] - I[1]) / d);
    std::array<Polhode, 2> out;
    for (int c = 0; c < 2; ++c) {
        Polhode& p = out[std::size_t(c)];
        p.energy = 1 / (2 * I[1]);
        p.C1 = p.C3 = (I[0] - I[1]) * (I[1] - I[2]) / (I[0] * I[1] * I[1] * I[2]);
        p.T = std::numeric_limits<double>::infinity();
        const double s3 = c == 0 ? 1 : -1;
        const int n = 2 * samples;
        p.L.resize(std::size_t(n) + 1);
        for (int j = 0; j <= n; ++j) {
            // φ from -π/2 to 3π/2; cos and sin of multiples of π/2 exact at the ends and
            // at the middle.
            const double phi = -0.5 + 2.0 * j / n;  // in units of π
            const double cp = std::cos(std::numbers::pi * phi),
                         sp = std::sin(std::numbers::pi * phi);
            const bool end = j == 0 || 2 * j == n || j == n;
            const double C = end ? 0 : cp, S = end ? (2 * j == n ? 1 : -1) : sp;
            p.L[std::size_t(j)] = {a1 * C, S, s3 * a3 * C};
        }
        deviations(I, p);
    }
    return out;
}

}  // namespace quartic::core
