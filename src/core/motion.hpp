// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A bound motion of U(x) = c4 x^4 + c2 x^2 from any initial state, built on the
// canonical spectral solution by a time shift and an overall sign (paper Section 3,
// Appendix B: x(t) -> ±x(t - t0)).
#include <optional>

#include <quartic/core/series.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

namespace detail {
struct UnitParams;
}

class QUARTIC_API Motion {
public:
    // The paper's canonical initial condition at energy E: class 1 (sqrt A1, 0),
    // class 2 (0, sqrt(2E)), harmonic (sqrt(E/c2), 0). Throws DomainError for
    // energies with no motion or with unbound motion.
    static Motion canonical(const Quartic& u, double E, double tol = 1e-16);

    // The motion through (x0, v0) at t = 0. The energy picks archetype and regime; the
    // time shift comes from the incomplete integral F(φ, k), the signs from x0 and v0
    // (trapped k > 1 branch: sign(x0) picks the well). Separatrix energies give the
    // sech/tanh closed forms; resting states give an equilibrium. Throws DomainError
    // for unbound motion (including a start outside the (-1,+1) barriers).
    //
    // The regime is that of the state itself, from its exact invariants E = v0²/2 + U(x0)
    // and D = (c2 + 2 c4 x0²)² + 2 c4 v0² (each rounded once), never from a rounded
    // energy: a state 1e-22 below the (-1,+1) barrier is the periodic motion it is.
    //   v0 = 0 at a stationary point (x0 = 0, x0² = -c2/(2 c4) exactly, any x0 when
    //     c4 = c2 = 0): equilibrium, x(t) = x0, for every archetype (also the unstable
    //     barrier tops and the origin of the runaway archetypes).
    //   c4 > 0: E > 0 odd (cn, sign +1); E = 0 separatrix (sech, sign = sgn x0);
    //     E < 0 even_dc (dn, sign = sgn x0).
    //   c4 < 0, c2 > 0, inside the barriers (x0² < c2/(2|c4|)): D > 0 odd (sn, sign +1),
    //     D = 0 separatrix (tanh, sign = sgn v0), D < 0 unbound; outside: unbound.
    //   c4 = 0, c2 > 0: harmonic (cos, sign +1).   Every other case: unbound.
    // The periodic time shift lies in [-T/2, T/2].
    static Motion from_state(const Quartic& u, double x0, double v0, double tol = 1e-16);

    // Accuracy (tests/core/test_motion.cpp): within 1e-13 of the amplitude, and velocity
    // within 1e-13 of max |v|, up to 20 periods; the rounding of T to a double makes the
    // error grow in proportion to t/T beyond that.
    double position(double t) const;
    double velocity(double t) const;

    // The largest |x(t)|: sqrt(A1) (the outer turning point on even_dc, the top of the
    // sech, the limit of the tanh), the harmonic amplitude, |x0| for an equilibrium.
    double extent() const;

    const SpectralParams& params() const { return params_; }
    Regime regime() const { return params_.kind.regime; }
    // x(t) = sign * canonical(t + time_shift).
    double time_shift() const { return shift_; }
    int sign() const { return sign_; }
    // The series behind a periodic motion (absent for separatrix and equilibrium).
    const std::optional<SpectralSeries>& series() const { return series_; }
    // The time the series reads for t: t reduced by whole periods, plus time_shift, so
    // that x(t) = sign · series()->value(series_time(t)) (periodic motions).
    double series_time(double t) const;

private:
    Motion() = default;
    // Parameters, series and checks from parameters built in power-of-two units.
    QUARTIC_NO_EXPORT void assemble(const detail::UnitParams& built, double tol);
    SpectralParams params_;
    SpectralParams normalized_;  // the same motion in units x = 2^es_ y, t = 2^-el_ τ
    int es_ = 0;
    int el_ = 0;
    std::optional<SpectralSeries> series_;
    double shift_ = 0;
    int sign_ = 1;
    double rest_ = 0;  // the position of an equilibrium
};

}  // namespace quartic::core
