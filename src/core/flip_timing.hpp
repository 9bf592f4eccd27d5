// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The timing of the Dzhanibekov flip (sec:spacecraft, "The intermediate component has no
// DC bias"): the intermediate rate ω2 changes sign every half period, so the flip
// interval is T/2 (eq:Dzhanibekov_period), and near the separatrix it lingers on its
// plateau. The plateau fraction is defined here as the fraction of one period during
// which |ω2(t)| >= level · max|ω2| (level 0.9 by default); for y2 = √Cmin sn(√Cmax t, k)
// it is 1 - F(arcsin level, k)/K(k), which tends to 1 at the separatrix.
//
//   const FlipTiming s = spectral_flip_timing(b.inertia, b.omega0);  // T/2, the fraction
//   const FlipTiming r = rk4_flip_timing(b.inertia, b.omega0, T / 16384, 1.3 * T);
#include <span>
#include <vector>

#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

struct FlipTiming {
    double flip_interval = 0;     // time between successive sign changes of ω2
    double plateau_fraction = 0;  // of the period, with |ω2| >= level · max|ω2|
    // RK4 only: the step, the energy drift, and how many sign changes were found.
    double dt = 0;
    double energy_drift = 0;
    int zero_crossings = 0;
};

// From the intermediate axis's series (eq:spectral_osc, class 2): T/2 by construction,
// and the plateau from the root t* of y2(t*) = level · y2(T/4) on [0, T/4] (the series
// rises monotonically there), fraction = 1 - 4 t*/T. Throws DomainError for a body
// without an intermediate axis (symmetric top), without a period (the separatrix), or a
// level outside (0, 1).
QUARTIC_API FlipTiming spectral_flip_timing(const Vec3& inertia, const Vec3& omega0,
                                            double level = 0.9);

// From rk4_rigid_body sampled at every step over [0, t_end]: the sign changes of ω2 and
// the crossings of |ω2| = level · max|ω2| (max over the samples) are located by cubic
// Hermite interpolation between steps (values and Euler's-equation derivatives), then
// refined by TOMS 748 on the cubic. The flip interval is the mean spacing of the sign
// changes and the plateau fraction is measured between the first and the third of them
// (one full period). Throws DomainError when t_end holds fewer than three sign changes.
QUARTIC_API FlipTiming rk4_flip_timing(const Vec3& inertia, const Vec3& omega0, double dt,
                                       double t_end, double level = 0.9);

// One point of the flip-timing curve: a normalized body (spacecraft_setup.hpp, started on
// the plateau) at distance δ = 1 - C3/C1 from the separatrix.
struct FlipTimingPoint {
    double distance = 0;  // δ
    double T = 0;
    FlipTiming spectral;
    FlipTiming rk4;  // zero when not asked for
};

struct FlipTimingOptions {
    double C1 = 1;
    Vec3 moments{8, 5, 3};
    double level = 0.9;
    long steps_per_period = 0;  // RK4 steps per period; 0: no RK4
};

// The curve over the distances δ given (each in (0, 1)).
QUARTIC_API std::vector<FlipTimingPoint> flip_timing_curve(std::span<const double> distances,
                                                           const FlipTimingOptions& options = {});

}  // namespace quartic::core
