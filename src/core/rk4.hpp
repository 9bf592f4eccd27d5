#pragma once
// Numerical references: classical fourth-order Runge-Kutta with fixed steps
// (Boost.Odeint runge_kutta4, integrate_n_steps; design.md §2).
#include <span>
#include <vector>

#include "core/taxonomy.hpp"

namespace quartic::core {

struct Trajectory1D {
    std::vector<double> t, x, v;  // at the requested times, in the order given
    double dt = 0;                // the step used (magnitude)
    double energy_drift = 0;      // max |E(t) - E(0)| over the samples
    bool compensated = false;     // the state update used compensated summation
                                  // (within 0.1 of the barrier height of a separatrix)
};

// x'' = -U'(x) from (x0, v0) at t = 0, sampled at `times` (any order, negative times
// integrated backwards). dt > 0. Throws DomainError for a non-positive or non-finite dt.
Trajectory1D rk4_quartic(const Quartic& u, double x0, double v0,
                         std::span<const double> times, double dt);

// A step that keeps the RK4 global error near 1e-10 of the amplitude over ten periods
// of the motion through (x0, v0), from the fastest local frequency on the orbit.
double default_rk4_step(const Quartic& u, double x0, double v0);

}  // namespace quartic::core
