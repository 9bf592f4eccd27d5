// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Σ_{j=0}^{N} a_j cos(jφ) and Σ_{j=0}^{N} a_j sin(jφ) from one Clenshaw recurrence
// (internal to the core layer). With b_k = a_k + 2cosφ b_{k+1} - b_{k+2}:
// C = a_0 + b_1 cosφ - b_2, S = b_1 sinφ. Reinsch's modification runs the same
// recurrence on differences, with 2cosφ - 2 = -4 sin²(φ/2) (cosφ >= 0) or
// 2cosφ + 2 = 4 cos²(φ/2) (cosφ < 0) formed from the half angle, which keeps the
// rounding error bounded as φ approaches 0 or π (Stoer & Bulirsch, §2.3.3).
#include <span>

namespace quartic::core::detail {

struct CosSinSums {
    double C = 0;
    double S = 0;
};

// The angle φ = 2θ, given by sinθ and cosθ of the half angle.
struct HalfAngle {
    double s = 0;  // sin θ
    double c = 1;  // cos θ
};

inline CosSinSums clenshaw_plain(std::span<const double> a, HalfAngle h) {
    const double cphi = (h.c - h.s) * (h.c + h.s);
    const double sphi = 2 * h.s * h.c;
    double b1 = 0, b2 = 0;
    for (std::size_t k = a.size(); k-- > 1;) {
        const double b0 = a[k] + 2 * cphi * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    const double a0 = a.empty() ? 0.0 : a[0];
    return {a0 + b1 * cphi - b2, b1 * sphi};
}

// Reinsch's recurrence for L angles at once (the lanes are independent chains, so
// they overlap in the pipeline). Both branches are one recurrence with σ = ±1:
//   cosφ >= 0: σ = +1, λ = -4 sin²θ;  cosφ < 0: σ = -1, λ = 4 cos²θ;
//   d_k = a_k + λ b_{k+1} + σ d_{k+1},  b_k = d_k + σ b_{k+1},
//   C = a_0 + σ d_1 + (λ/2) b_1,  S = b_1 sinφ.
template <std::size_t L>
inline void clenshaw_reinsch_lanes(std::span<const double> a, const HalfAngle* h, CosSinSums* out) {
    double lambda[L], sigma[L], b[L], d[L];
    for (std::size_t i = 0; i < L; ++i) {
        const bool near_zero = h[i].c * h[i].c >= h[i].s * h[i].s;
        sigma[i] = near_zero ? 1.0 : -1.0;
        lambda[i] = near_zero ? -4 * h[i].s * h[i].s : 4 * h[i].c * h[i].c;
        b[i] = d[i] = 0;
    }
    for (std::size_t k = a.size(); k-- > 1;) {
        for (std::size_t i = 0; i < L; ++i) {
            d[i] = a[k] + lambda[i] * b[i] + sigma[i] * d[i];
            b[i] = d[i] + sigma[i] * b[i];
        }
    }
    const double a0 = a.empty() ? 0.0 : a[0];
    for (std::size_t i = 0; i < L; ++i)
        out[i] = {a0 + sigma[i] * d[i] + 0.5 * lambda[i] * b[i], b[i] * (2 * h[i].s * h[i].c)};
}

inline CosSinSums clenshaw_reinsch(std::span<const double> a, HalfAngle h) {
    CosSinSums out;
    clenshaw_reinsch_lanes<1>(a, &h, &out);
    return out;
}

}  // namespace quartic::core::detail
