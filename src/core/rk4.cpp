// SPDX-License-Identifier: BSD-3-Clause
#include "core/rk4.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/detail/rk4_grid.hpp"
#include "core/detail/units.hpp"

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

// |x| <= limit with x and v finite: the region of rk4_quartic_within (NaN fails both).
struct Within {
    double limit;
    bool operator()(const std::array<double, 2>& s) const {
        return std::abs(s[0]) <= limit && std::isfinite(s[1]);
    }
};

// The run in the units n (v = n.quartic(u), the state and times scaled), its samples
// and drift scaled back to physical units; a sample beyond the region is NaN.
template <class Stepper, class Inside>
Trajectory1D integrate(const detail::Units& n, const Quartic& v, const std::array<double, 2>& start,
                       std::span<const double> taus, double dtau, const Inside& inside) {
    const QuarticSystem system{v.c4, v.c2};
    const double e0 = system.energy(start);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    Trajectory1D out;
    out.x.assign(taus.size(), nan);
    out.v.assign(taus.size(), nan);
    double drift = 0;
    const detail::Departures left = detail::sample_rk4_within<Stepper>(
        system, start, taus, dtau, inside, [&](std::size_t i, const std::array<double, 2>& s) {
            out.x[i] = n.physical_position(s[0]);
            out.v[i] = n.physical_velocity(s[1]);
            drift = std::max(drift, std::abs(system.energy(s) - e0));
        });
    out.energy_drift = n.physical_energy(drift);
    out.left_forward = n.physical_time(left.forward);
    out.left_backward = n.physical_time(left.backward);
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
// the motion is unbound (u, x0 and E in the units of the state; the physical x0 and E
// name it).
double largest_x2(const Quartic& u, double x0, double E, double x0_phys, double E_phys) {
    const auto unbound = [&] {
        return DomainError("default_rk4_step: the motion through x0 = " + std::to_string(x0_phys) +
                           " at E = " + std::to_string(E_phys) + " is unbound");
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

// Both references, in the power-of-two units of the state (detail/units.hpp): x = 2^es y,
// t = 2^-el τ, exact scalings, so the steps are those of the physical run, bit for bit,
// wherever its numbers stay normal (docs/design.md §2, "Power-of-two units").
template <class Region>
Trajectory1D reference(const Quartic& u, double x0, double v0, std::span<const double> times,
                       double dt, const Region& region) {
    detail::require_step(dt, "rk4_quartic");
    if (!std::isfinite(x0) || !std::isfinite(v0))
        throw DomainError("rk4: the start must be finite, got (x0, v0) = (" + std::to_string(x0) +
                          ", " + std::to_string(v0) + ")");
    const detail::Units n = detail::units_of_state(u, x0, v0);
    const Quartic v = n.quartic(u);
    const std::array<double, 2> start{n.position(x0), n.velocity(v0)};
    const double dtau = std::ldexp(dt, n.el);
    if (!(dtau >= std::numeric_limits<double>::min()) || !std::isfinite(dtau))
        throw DomainError("rk4_quartic: the step dt = " + std::to_string(dt) +
                          " is beyond the doubles on the motion's time scale");
    std::vector<double> taus(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) taus[i] = std::ldexp(times[i], n.el);
    const bool near =
        separatrix_distance(v, QuarticSystem{v.c4, v.c2}.energy(start)) < compensate_within;
    Trajectory1D out = near ? integrate<detail::CompensatedRK4<std::array<double, 2>>>(
                                  n, v, start, taus, dtau, region(n))
                            : integrate<detail::PlainRK4<std::array<double, 2>>>(n, v, start, taus,
                                                                                 dtau, region(n));
    out.compensated = near;
    out.t.assign(times.begin(), times.end());
    out.dt = dt;
    return out;
}

}  // namespace

Trajectory1D rk4_quartic(const Quartic& u, double x0, double v0, std::span<const double> times,
                         double dt) {
    const Trajectory1D out =
        reference(u, x0, v0, times, dt, [](const detail::Units&) { return detail::Anywhere{}; });
    // Non-finite in the units (the run stopped there), or a sample that overflows only
    // in physical ones.
    for (const double t : {out.left_forward, out.left_backward})
        if (!std::isnan(t)) detail::throw_not_finite(t);
    for (std::size_t i = 0; i < out.t.size(); ++i)
        detail::require_finite(std::array{out.x[i], out.v[i]}, out.t[i]);
    return out;
}

Trajectory1D rk4_quartic_within(const Quartic& u, double x0, double v0,
                                std::span<const double> times, double dt, double extent) {
    if (!(extent >= 0) || !std::isfinite(extent))
        throw DomainError("rk4_quartic_within: the extent must be finite and >= 0, got " +
                          std::to_string(extent));
    return reference(u, x0, v0, times, dt, [&](const detail::Units& n) {
        return Within{n.position(extent) * (1 + rk4_region_margin)};
    });
}

double default_rk4_step(const Quartic& u, double x0, double v0) {
    if (!std::isfinite(x0) || !std::isfinite(v0))
        throw DomainError("default_rk4_step: the initial state must be finite");
    // No time scale at a rest where U' = U'' = 0: x(t) = x0 exactly, whatever the step.
    if (v0 == 0 && u.c2 == 0 && (x0 == 0 || u.c4 == 0)) return rk4_rest_step;
    // In the units of the state, where x0 = 1e-200 of U = c4 x^4 is of order one; every
    // formula below is homogeneous, so the step is the physical one scaled exactly.
    const detail::Units n = detail::units_of_state(u, x0, v0);
    const Quartic v = n.quartic(u);
    const double y0 = n.position(x0), w0 = n.velocity(v0);
    const double E = w0 * w0 / 2 + (v.c4 * y0 * y0 + v.c2) * y0 * y0;
    if (!std::isfinite(E) || !std::isfinite(n.physical_energy(E)))
        throw DomainError("default_rk4_step: the energy of the initial state overflows");
    // A rest at x = 0 (U'(0) = 0 in every archetype, also atop a runaway's hill) reaches
    // no other x.
    const bool rest_at_origin = x0 == 0 && v0 == 0;
    const double x2 =
        rest_at_origin ? 0.0 : std::max(largest_x2(v, y0, E, x0, n.physical_energy(E)), y0 * y0);
    // |U''| = |12 c4 x² + 2 c2| is linear in x²: its largest value on the orbit is at
    // x² = 0 or at the largest x².
    const double curvature = std::max(std::abs(2 * v.c2), std::abs(12 * v.c4 * x2 + 2 * v.c2));
    if (!(curvature > 0) || !std::isfinite(curvature))
        throw DomainError("default_rk4_step: the motion through x0 = " + std::to_string(x0) +
                          " has no time scale in doubles");
    // Calibrated by measurement against a compensated RK4 at a fifth of the step, over
    // ten periods: c = 0.0045 gives 1e-10 of the amplitude away from separatrices. Near
    // one the phase error grows like T/δ (δ: separatrix_distance; the energy error
    // feeds the period through dT/dE ∝ 1/δ), so the step shrinks like δ^(1/4) below
    // δ0 = 0.2: (+1,-1) then stays near 1e-10, (-1,+1) near 1e-11.
    // On a separatrix itself (δ = 0) the step stays that of δ = 1e-10.
    constexpr double step_per_radian = 0.0045;
    constexpr double delta0 = 0.2;
    const double delta = std::clamp(separatrix_distance(v, E), 1e-10, delta0);
    const double near = std::pow(delta / delta0, 0.25);
    return n.physical_time(step_per_radian * near / std::sqrt(curvature));
}

}  // namespace quartic::core
