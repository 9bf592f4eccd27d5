#include "core/rk4.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "core/detail/rk4_grid.hpp"

namespace quartic::core {
namespace {

// x'' = -U'(x) = -(4 c4 x³ + 2 c2 x) as a first-order system (eq:quartic_physical),
// inline here so the stepper's inner loop is not a call into another unit.
struct QuarticSystem {
    double c4, c2;
    void operator()(const std::array<double, 2>& s, std::array<double, 2>& ds) const {
        const double x = s[0];
        ds[0] = s[1];
        ds[1] = -x * (4 * c4 * x * x + 2 * c2);
    }
    double energy(const std::array<double, 2>& s) const {
        const double x2 = s[0] * s[0];
        return s[1] * s[1] / 2 + (c4 * x2 + c2) * x2;
    }
};

template <class Stepper>
Trajectory1D integrate(const Quartic& u, double x0, double v0, std::span<const double> times,
                       double dt) {
    const QuarticSystem system{u.c4, u.c2};
    const std::array<double, 2> start{x0, v0};
    const double e0 = system.energy(start);
    Trajectory1D out;
    out.t.assign(times.begin(), times.end());
    out.x.resize(times.size());
    out.v.resize(times.size());
    out.dt = dt;
    detail::sample_rk4<Stepper>(system, start, times, dt,
                                [&](std::size_t i, const std::array<double, 2>& s) {
                                    out.x[i] = s[0];
                                    out.v[i] = s[1];
                                    const double drift = std::abs(system.energy(s) - e0);
                                    out.energy_drift = std::max(out.energy_drift, drift);
                                });
    return out;
}

// |E - E_sep| in units of the barrier height c2²/(4|c4|): (+1,-1) has its separatrix at
// E = 0, (-1,+1) at the barrier top E = c2²/(4|c4|); +inf for the other archetypes.
double separatrix_distance(const Quartic& u, double E) {
    const double barrier = u.c2 * u.c2 / (4 * std::abs(u.c4));
    if (u.c4 > 0 && u.c2 < 0) return std::abs(E) / barrier;
    if (u.c4 < 0 && u.c2 > 0) return std::abs(E - barrier) / barrier;
    return std::numeric_limits<double>::infinity();
}

// The largest x² on the bound orbit of energy E: the turning point of eq:roots_physical
// that the motion reaches, in the form without cancellation. Throws DomainError when
// the motion is unbound.
double largest_x2(const Quartic& u, double x0, double E) {
    const auto unbound = [&] {
        return DomainError("default_rk4_step: the motion through x0 = " + std::to_string(x0) +
                           " at E = " + std::to_string(E) + " is unbound");
    };
    if (u.c4 == 0) {
        if (!(u.c2 > 0)) throw unbound();
        return E / u.c2;
    }
    const double disc = u.c2 * u.c2 + 4 * u.c4 * E;
    if (u.c4 > 0) {
        const double s = std::sqrt(std::max(disc, 0.0));
        return u.c2 > 0 ? 2 * E / (u.c2 + s) : (s - u.c2) / (2 * u.c4);
    }
    // c4 < 0: bound only inside the barriers x² <= c2/(2|c4|), up to their top (the
    // separatrix, disc = 0, also where E rounds a few ulps above the barrier height,
    // and the state resting on the top).
    const double barrier = u.c2 / (-2 * u.c4);
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * u.c2 * u.c2;
    if (!(u.c2 > 0) || !(disc >= -rounding) || !(x0 * x0 <= barrier)) throw unbound();
    return 2 * E / (u.c2 + std::sqrt(std::max(disc, 0.0)));
}

// Within this distance of a separatrix the state update is compensated: a double
// RK4 there has a round-off floor above 1e-10 over ten periods (3e-11 to 2e-10 at
// 0.1 to 0.01 of the barrier height, 5e-6 at 1e-6; rk4_grid.hpp).
constexpr double compensate_within = 0.1;

}  // namespace

Trajectory1D rk4_quartic(const Quartic& u, double x0, double v0, std::span<const double> times,
                         double dt) {
    detail::require_step(dt, "rk4_quartic");
    const std::array<double, 2> start{x0, v0};
    if (separatrix_distance(u, QuarticSystem{u.c4, u.c2}.energy(start)) < compensate_within) {
        Trajectory1D out =
            integrate<detail::CompensatedRK4<std::array<double, 2>>>(u, x0, v0, times, dt);
        out.compensated = true;
        return out;
    }
    return integrate<detail::PlainRK4<std::array<double, 2>>>(u, x0, v0, times, dt);
}

double default_rk4_step(const Quartic& u, double x0, double v0) {
    if (!std::isfinite(x0) || !std::isfinite(v0))
        throw DomainError("default_rk4_step: the initial state must be finite");
    const double E = v0 * v0 / 2 + (u.c4 * x0 * x0 + u.c2) * x0 * x0;
    if (!std::isfinite(E))
        throw DomainError("default_rk4_step: the energy of the initial state overflows");
    const double x2 = std::max(largest_x2(u, x0, E), x0 * x0);
    // |U''| = |12 c4 x² + 2 c2| is linear in x²: its largest value on the orbit is at
    // x² = 0 or at the largest x².
    const double curvature = std::max(std::abs(2 * u.c2), std::abs(12 * u.c4 * x2 + 2 * u.c2));
    if (!(curvature > 0))
        throw DomainError("default_rk4_step: the motion at rest at x = 0 has no time scale");
    // Calibrated by measurement against a compensated RK4 at a fifth of the step, over
    // ten periods: c = 0.0045 gives 1e-10 of the amplitude away from separatrices. Near
    // one the phase error grows like T/δ (δ: separatrix_distance; the energy error
    // feeds the period through dT/dE ∝ 1/δ), so the step shrinks like δ^(1/4) below
    // δ0 = 0.2: (+1,-1) then stays near 1e-10, (-1,+1) near 1e-11.
    // On a separatrix itself (δ = 0) the step stays that of δ = 1e-10.
    constexpr double step_per_radian = 0.0045;
    constexpr double delta0 = 0.2;
    const double delta = std::clamp(separatrix_distance(u, E), 1e-10, delta0);
    const double near = std::pow(delta / delta0, 0.25);
    return step_per_radian * near / std::sqrt(curvature);
}

}  // namespace quartic::core
