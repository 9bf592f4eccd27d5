#pragma once
// A bound motion of U(x) = c4 x^4 + c2 x^2 from any initial state, built on the
// canonical spectral solution by a time shift and an overall sign (paper Section 3,
// Appendix B: x(t) -> ±x(t - t0)).
#include <optional>

#include "core/series.hpp"

namespace quartic::core {

class Motion {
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
    static Motion from_state(const Quartic& u, double x0, double v0, double tol = 1e-16);

    double position(double t) const;
    double velocity(double t) const;

    const SpectralParams& params() const { return params_; }
    Regime regime() const { return params_.kind.regime; }
    // x(t) = sign * canonical(t + time_shift).
    double time_shift() const { return shift_; }
    int sign() const { return sign_; }
    // The series behind a periodic motion (absent for separatrix and equilibrium).
    const std::optional<SpectralSeries>& series() const { return series_; }

private:
    Motion() = default;
    SpectralParams params_;
    std::optional<SpectralSeries> series_;
    double shift_ = 0;
    int sign_ = 1;
    double rest_ = 0;  // the position of an equilibrium
};

}  // namespace quartic::core
