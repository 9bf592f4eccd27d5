// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fourier coefficients of sampled periodic data, for comparing a numerical trajectory
// with the coefficients of eq:spectral_osc. The projection is the trapezoid rule on a
// uniform periodic grid: for data of period T it is exact to round-off for a
// trigonometric polynomial of degree below N/2, and for smooth periodic data its error
// is the aliased tail Σ_{m≠0} c_{n+mN} (geometrically small for the quartic's series).
//
//   const auto t = periodic_grid(T, 512);
//   std::vector<double> f(t.size());  // f[j] = x(t[j])
//   const FourierCoefficients c = fourier_fit(f, T, 100);
//   c.cos_part[3];  // a_3 of x(t) ≈ dc + Σ a_n cos(nΩ0 t) + b_n sin(nΩ0 t)
#include <span>
#include <vector>

#include <quartic/export.hpp>

namespace quartic::core {

// x(τ) = dc + Σ_{n=1}^{n_max} [a_n cos(nΩ0 τ) + b_n sin(nΩ0 τ)], Ω0 = 2π/period, τ the
// time since the first sample; a_n = cos_part[n], b_n = sin_part[n] (index 0 is 0).
struct QUARTIC_API FourierCoefficients {
    double period = 0;
    double dc = 0;
    std::vector<double> cos_part;
    std::vector<double> sin_part;

    // Zero coefficients up to n_max.
    static FourierCoefficients zeros(double period, int n_max);
    int n_max() const { return static_cast<int>(cos_part.size()) - 1; }
    // sqrt(a_n² + b_n²) for n >= 1; |dc| for n = 0.
    double amplitude(int n) const;
    // The largest of |dc|, |a_n|, |b_n|.
    double largest() const;
};

// The uniform periodic grid t_j = t0 + j·period/samples, j = 0 .. samples-1.
QUARTIC_API std::vector<double> periodic_grid(double period, int samples, double t0 = 0);

// The trapezoid projection of f_j = x(t0 + j·period/N), j = 0 .. N-1:
// dc = (1/N) Σ f_j, a_n = (2/N) Σ f_j cos(2πnj/N), b_n = (2/N) Σ f_j sin(2πnj/N), for
// 1 <= n <= n_max. The angles are reduced exactly (nj mod N) and the sums compensated.
// Throws DomainError unless N >= 3, 0 <= n_max < N/2 and the period is positive.
QUARTIC_API FourierCoefficients fourier_fit(std::span<const double> samples, double period,
                                            int n_max);

// How a numerical spectrum agrees with a reference, term by term (dc, every a_n, b_n up
// to the smaller n_max):
//   max_error    = max |reference - got| / largest, largest = reference.largest();
//   max_relative = max |reference - got| / |reference| over the terms whose reference
//                  is at least significant · largest (the "significant" terms).
struct SpectrumAgreement {
    double largest = 0;
    double max_error = 0;
    int worst_error_n = 0;  // the harmonic of max_error (0: the dc term)
    double max_relative = 0;
    int worst_relative_n = 0;  // the harmonic of max_relative
    int significant_terms = 0;
};
QUARTIC_API SpectrumAgreement compare_spectra(const FourierCoefficients& reference,
                                              const FourierCoefficients& got,
                                              double significant = 1e-6);

}  // namespace quartic::core
