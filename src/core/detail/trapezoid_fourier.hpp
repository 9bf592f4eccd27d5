// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fourier coefficients of a periodic function from N equispaced samples (internal to the
// core layer): the trapezoid rule over one period, a_n = (2/N) Σ f_j cos(2πnj/N),
// b_n = (2/N) Σ f_j sin(2πnj/N), a_0 = (1/N) Σ f_j, for 0 <= n < N/2, summed by an
// iterative radix-2 FFT (N a power of two). For a periodic function analytic in a strip
// the rule converges geometrically: the error of a_n is the aliased a_{N-n} + a_{N+n} + ...
// (Trefethen & Weideman, SIAM Review 56 (2014), eq. 3.9).
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <vector>

namespace quartic::core::detail {

struct TrapezoidCoefficients {
    std::vector<double> a, b;  // a[n], b[n] for n = 0 .. N/2 - 1 (b[0] = 0)
};

// Bit-reversed, in-place Cooley-Tukey, X_n = Σ x_j e^{-2πinj/N}. The twiddles come from
// cos and sin directly (no recurrence), so each carries one rounding.
inline void fft_in_place(std::vector<std::complex<double>>& x) {
    const std::size_t n = x.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(x[i], x[j]);
    }
    std::vector<std::complex<double>> w(n / 2);
    for (std::size_t k = 0; k < n / 2; ++k) {
        const double angle = -2 * std::numbers::pi * double(k) / double(n);
        w[k] = {std::cos(angle), std::sin(angle)};
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const std::size_t stride = n / len;
        for (std::size_t i = 0; i < n; i += len)
            for (std::size_t k = 0; k < len / 2; ++k) {
                const std::complex<double> u = x[i + k], v = x[i + k + len / 2] * w[k * stride];
                x[i + k] = u + v;
                x[i + k + len / 2] = u - v;
            }
    }
}

inline TrapezoidCoefficients trapezoid_coefficients(const std::vector<double>& f) {
    const std::size_t n = f.size();
    std::vector<std::complex<double>> x(f.begin(), f.end());
    fft_in_place(x);
    TrapezoidCoefficients c;
    c.a.resize(n / 2);
    c.b.resize(n / 2);
    const double scale = 2.0 / double(n);
    for (std::size_t k = 0; k < n / 2; ++k) {
        c.a[k] = x[k].real() * scale;
        c.b[k] = -x[k].imag() * scale;
    }
    c.a[0] /= 2;
    c.b[0] = 0;
    return c;
}

}  // namespace quartic::core::detail
