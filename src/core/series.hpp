// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Fourier series of eq:spectral_osc, summed by Clenshaw's recurrence.
#include <span>
#include <vector>

#include <quartic/core/spectral.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// q(t) = dc + Σ a_n cos(nΩ0 t) or Σ b_n sin(nΩ0 t), from the paper's canonical
// initial condition (class 1: (sqrt A1, 0); class 2: (0, sqrt(2E))). The number of
// harmonics follows from tol (>= 0): the neglected tail is below tol times the
// amplitude, sqrt(A1), or on the even_dc branch half the swing (sqrt A1 - sqrt A2)/2
// about the dc term. An equilibrium gives the constant series dc; a separatrix or an
// unbound motion has no series (DomainError).
class QUARTIC_API SpectralSeries {
public:
    SpectralSeries(const SpectralParams& p, double tol = 1e-16);

    // A comb given by its lines at Ω0 > 0: either odd n = 1, 3, 5, ... all cos or all sin
    // (dc = 0), or even n = 2, 4, 6, ... cosines about dc; in order, without gaps (a
    // coefficient may be 0). Other systems' exact series (core/pendulum.hpp) are summed
    // by the same recurrence. Throws DomainError for any other layout.
    static SpectralSeries from_lines(double Omega0, double dc, std::vector<Harmonic> terms);

    double value(double t) const;       // q(t)
    double derivative(double t) const;  // dq/dt

    // q and dq/dt at many times, out[i] at t[i] (equal sizes): the same numbers as
    // value and derivative, several times per recurrence for throughput.
    void values(std::span<const double> t, std::span<double> out) const;
    void derivatives(std::span<const double> t, std::span<double> out) const;

    double Omega0() const { return omega0_; }
    double dc() const { return dc_; }
    const std::vector<Harmonic>& terms() const { return terms_; }

    // The same series in the units x = 2^ex y, t = 2^-et τ: coefficients times 2^ex,
    // Ω0 times 2^et; exact while the results are normal doubles.
    SpectralSeries rescaled(int ex, int et) const;

private:
    SpectralSeries() = default;
    void lay_out();  // a_ and da_ from terms_, odd_ and dc_

    double omega0_ = 0;
    double period_ = 0;
    double dc_ = 0;
    std::vector<Harmonic> terms_;
    // Coefficients laid out for the recurrence (implementation detail).
    std::vector<double> a_;
    std::vector<double> da_;
    bool odd_ = true;
    bool sine_ = false;
};

}  // namespace quartic::core
