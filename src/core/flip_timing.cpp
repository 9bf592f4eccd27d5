// SPDX-License-Identifier: BSD-3-Clause
#include "core/flip_timing.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/detail/bracketed_root.hpp"
#include "core/detail/messages.hpp"
#include "core/series.hpp"
#include "core/spacecraft_setup.hpp"

namespace quartic::core {

namespace {

void check_level(const char* fn, double level) {
    if (!(level > 0 && level < 1))
        throw detail::domain_error(fn, "needs a plateau level strictly between 0 and 1; got",
                                   level);
}

// The user axis of the intermediate moment of an asymmetric body (DomainError otherwise).
int intermediate_axis(const char* fn, const Vec3& I) {
    std::array<int, 3> idx{0, 1, 2};
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return I[a] > I[b]; });
    if (!(I[idx[0]] > I[idx[1]] && I[idx[1]] > I[idx[2]]))
        throw detail::domain_error(fn,
                                   "needs three distinct moments (a symmetric top has no "
                                   "intermediate axis); got I = (",
                                   I[0], ",", I[1], ",", I[2], ")");
    return idx[1];
}

// ω_mid and its derivative from Euler's equations at one sample.
struct Sample {
    double t = 0, w = 0, dw = 0;
};

// Cubic Hermite interpolation between two samples, s ∈ [0, 1].
double hermite(const Sample& a, const Sample& b, double s) {
    const double h = b.t - a.t, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * a.w + (s3 - 2 * s2 + s) * h * a.dw + (-2 * s3 + 3 * s2) * b.w +
           (s3 - s2) * h * b.dw;
}

// The time in [a.t, b.t] where σ·(interpolant) = target, given a sign change there.
double crossing(const Sample& a, const Sample& b, double sigma, double target) {
    auto f = [&](double s) { return sigma * hermite(a, b, s) - target; };
    const double fa = sigma * a.w - target, fb = sigma * b.w - target;
    if (fa == 0) return a.t;
    if (fb == 0) return b.t;
    return a.t + (b.t - a.t) * detail::bracketed_root(f, 0.0, 1.0, fa, fb);
}

std::vector<Sample> rk4_samples(const Vec3& I, const Vec3& w0, double dt, double t_end, int mid,
                                FlipTiming& out) {
    const std::size_t n = static_cast<std::size_t>(std::floor(t_end / dt));
    std::vector<double> t(n + 1);
    for (std::size_t j = 0; j <= n; ++j) t[j] = static_cast<double>(j) * dt;
    const TrajectoryBody traj = rk4_rigid_body(I, w0, t, dt);
    out.dt = dt;
    out.energy_drift = traj.energy_drift;
    // ω_mid' = (I_j - I_k)/I_mid ω_j ω_k with (mid, j, k) cyclic.
    const int j = (mid + 1) % 3, k = (mid + 2) % 3;
    const double alpha = (I[j] - I[k]) / I[mid];
    std::vector<Sample> s(n + 1);
    for (std::size_t i = 0; i <= n; ++i)
        s[i] = {t[i], traj.omega[i][mid], alpha * traj.omega[i][j] * traj.omega[i][k]};
    return s;
}

}  // namespace

FlipTiming spectral_flip_timing(const Vec3& inertia, const Vec3& omega0, double level) {
    constexpr const char* fn = "quartic::core::spectral_flip_timing";
    check_level(fn, level);
    const int mid = intermediate_axis(fn, inertia);
    const TorqueFreeBody body(inertia, omega0);
    const SpectralParams& p = body.axes()[mid].params;
    if (!std::isfinite(body.T()) || p.kind.regime != Regime::odd)
        throw detail::domain_error(fn,
                                   "needs a periodic motion that flips; the intermediate axis "
                                   "is in the",
                                   to_string(p.kind.regime), "regime, T =", body.T());
    // The class-2 series from its canonical start (0, +): rising on [0, T/4] to its top.
    const SpectralSeries y2(p);
    const double quarter = body.T() / 4;
    const double target = level * y2.value(quarter);
    auto f = [&](double t) { return y2.value(t) - target; };
    const double t_star = detail::bracketed_root(f, 0.0, quarter, f(0.0), f(quarter));
    FlipTiming out;
    out.flip_interval = body.T() / 2;
    out.plateau_fraction = 1 - 4 * t_star / body.T();
    return out;
}

FlipTiming rk4_flip_timing(const Vec3& inertia, const Vec3& omega0, double dt, double t_end,
                           double level) {
    constexpr const char* fn = "quartic::core::rk4_flip_timing";
    check_level(fn, level);
    const int mid = intermediate_axis(fn, inertia);
    if (!(t_end > dt) || !std::isfinite(t_end))
        throw detail::domain_error(fn, "needs a finite t_end above the step; got t_end =", t_end,
                                   "dt =", dt);
    FlipTiming out;
    const std::vector<Sample> s = rk4_samples(inertia, omega0, dt, t_end, mid, out);
    double top = 0;
    for (const Sample& x : s) top = std::max(top, std::abs(x.w));
    const double target = level * top;

    std::vector<double> zeros;
    double plateau = 0, rise = 0;
    bool rising = false;  // inside a plateau that began after the first zero
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
        const Sample &a = s[i], &b = s[i + 1];
        if (a.w == 0 || (a.w < 0) != (b.w < 0)) {
            if (b.w != 0 || a.w == 0) zeros.push_back(crossing(a, b, 1.0, 0.0));
            continue;
        }
        const double sigma = a.w < 0 ? -1.0 : 1.0;
        const bool above_a = sigma * a.w >= target, above_b = sigma * b.w >= target;
        if (above_a == above_b || zeros.empty() || zeros.size() >= 3) continue;
        const double t = crossing(a, b, sigma, target);
        if (above_b) {
            rise = t;
            rising = true;
        } else if (rising) {
            plateau += t - rise;
            rising = false;
        }
    }
    out.zero_crossings = static_cast<int>(zeros.size());
    if (zeros.size() < 3)
        throw detail::domain_error(fn, "found", static_cast<double>(zeros.size()),
                                   "sign changes of the intermediate rate before t_end =", t_end,
                                   "; a period needs three");
    out.flip_interval = (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
    out.plateau_fraction = plateau / (zeros[2] - zeros[0]);
    return out;
}

std::vector<FlipTimingPoint> flip_timing_curve(std::span<const double> distances,
                                               const FlipTimingOptions& options) {
    std::vector<FlipTimingPoint> out;
    for (double delta : distances) {
        const NormalizedBody b =
            normalized_body_at_gap(options.C1, delta, options.moments, StartPhase::plateau);
        FlipTimingPoint pt;
        pt.distance = delta;
        pt.T = b.T;
        pt.spectral = spectral_flip_timing(b.inertia, b.omega0, options.level);
        if (options.steps_per_period > 0) {
            // From the middle of a plateau the sign changes come at T/4, 3T/4, 5T/4.
            const double dt = b.T / static_cast<double>(options.steps_per_period);
            pt.rk4 = rk4_flip_timing(b.inertia, b.omega0, dt, 1.4 * b.T, options.level);
        }
        out.push_back(pt);
    }
    return out;
}

}  // namespace quartic::core
