// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Numerical references: classical fourth-order Runge-Kutta with fixed steps
// (Boost.Odeint runge_kutta4, integrate_n_steps; docs/design.md §2).
#include <limits>
#include <span>
#include <vector>

#include <quartic/core/taxonomy.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

struct Trajectory1D {
    std::vector<double> t, x, v;  // at the requested times, in the order given
    double dt = 0;                // the step used (magnitude)
    double energy_drift = 0;      // max |E(t) - E(0)| over the samples
    bool compensated = false;     // the state update used compensated summation
                                  // (within 0.1 of the barrier height of a separatrix)
    // Where the run left its region, for t >= 0 and for t < 0: the first time (a grid
    // point or a sample) whose state was outside; NaN while inside. The region of
    // rk4_quartic is the doubles (it throws there), that of rk4_quartic_within the
    // motion's.
    double left_forward = std::numeric_limits<double>::quiet_NaN();
    double left_backward = std::numeric_limits<double>::quiet_NaN();
};

// x'' = -U'(x) from (x0, v0) at t = 0, sampled at `times` (any order, negative times
// integrated backwards, each sample time hit exactly by a last partial step from the
// grid ±n·dt, so a sample does not depend on the other times). dt > 0. Computed in the
// power-of-two units of the motion (docs/design.md §2): the same bits as in physical
// units wherever those stay normal, and motions whose x³ underflows or overflows there
// are followed too. Throws DomainError for a non-positive or non-finite dt (or one
// beyond the doubles in those units), a non-finite time or start, or a solution that
// leaves the doubles (an unbound motion running off to infinity).
QUARTIC_API Trajectory1D rk4_quartic(const Quartic& u, double x0, double v0,
                                     std::span<const double> times, double dt);

// The reference beside an exact motion whose largest |x(t)| is `extent`, kept to the
// motion's region |x| <= (1 + rk4_region_margin) extent with x and v finite, checked at
// every grid point and sample (docs/design.md §3, solve). Where it leaves (an unstable
// separatrix or rest, a runaway, a step too long), that direction stops: its later
// samples are NaN in x and v, the time is left_forward or left_backward, and the energy
// drift is over the samples inside. Throws as rk4_quartic, except for leaving.
inline constexpr double rk4_region_margin = 1e-6;
QUARTIC_API Trajectory1D rk4_quartic_within(const Quartic& u, double x0, double v0,
                                            std::span<const double> times, double dt,
                                            double extent);

// A step that keeps the RK4 global error near 1e-10 of the amplitude over ten periods
// of the motion through (x0, v0), from the fastest local frequency on the orbit,
// sqrt(max |U''|), shrunk like δ^(1/4) within δ < 0.2 of a separatrix (δ = |E - E_sep|
// over the barrier height; δ = 1e-10 on it); in the power-of-two units of the motion,
// so that x0 = 1e-200 in U = c4 x^4 has its step. A rest where U' = U'' = 0 (x = 0 of
// U = c4 x^4, any point of U = 0) has no time scale and RK4 is exact there with any step:
// rk4_rest_step. Throws DomainError for unbound motion, a non-finite state or energy.
inline constexpr double rk4_rest_step = 0.1;  // the cap of every step (docs/design.md §3)
QUARTIC_API double default_rk4_step(const Quartic& u, double x0, double v0);

}  // namespace quartic::core
