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

inline CosSinSums clenshaw_plain(std::span<const double> a, HalfAngle h)
{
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

inline CosSinSums clenshaw_reinsch(std::span<const double> a, HalfAngle h)
{
    const double sphi = 2 * h.s * h.c;
    const double a0 = a.empty() ? 0.0 : a[0];
    double b = 0, d = 0;  // b_{k+1}, and d_{k+1} = b_{k+1} ∓ b_{k+2}
    if (h.c * h.c >= h.s * h.s) {
        // cosφ >= 0: d_k = a_k + λ b_{k+1} + d_{k+1}, b_k = d_k + b_{k+1}, λ = -4 sin²θ;
        // C = a_0 + d_1 + (λ/2) b_1.
        const double lambda = -4 * h.s * h.s;
        for (std::size_t k = a.size(); k-- > 1;) {
            d = a[k] + lambda * b + d;
            b = d + b;
        }
        return {a0 + d + 0.5 * lambda * b, b * sphi};
    }
    // cosφ < 0: e_k = a_k + μ b_{k+1} - e_{k+1}, b_k = e_k - b_{k+1}, μ = 4 cos²θ;
    // C = a_0 - e_1 + (μ/2) b_1.
    const double mu = 4 * h.c * h.c;
    for (std::size_t k = a.size(); k-- > 1;) {
        d = a[k] + mu * b - d;
        b = d - b;
    }
    return {a0 - d + 0.5 * mu * b, b * sphi};
}

}  // namespace quartic::core::detail
