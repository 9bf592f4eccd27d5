#include "core/series.hpp"

#include <cmath>

#include "core/detail/clenshaw.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/spectral_build.hpp"

namespace quartic::core {
namespace {

bool has_series(Regime r)
{
    return r == Regime::odd || r == Regime::even_dc || r == Regime::harmonic ||
           r == Regime::equilibrium;
}

}  // namespace

SpectralSeries::SpectralSeries(const SpectralParams& p, double tol)
{
    if (!(tol >= 0) || !std::isfinite(tol))
        throw detail::domain_error("quartic::core::SpectralSeries", "needs a finite tol >= 0; got",
                                   tol);
    const Regime r = p.kind.regime;
    if (!has_series(r))
        throw detail::domain_error("quartic::core::SpectralSeries",
                                   "there is no Fourier series for a", to_string(r),
                                   "motion at E =", p.energy);
    dc_ = p.dc;
    if (r == Regime::equilibrium) return;
    omega0_ = p.Omega0;
    period_ = p.T;
    odd_ = r != Regime::even_dc;
    sine_ = harmonic_kind(p) == Kind::sin;
    if (!odd_) {
        a_.push_back(dc_);
        da_.push_back(0.0);
    }
    // Keep harmonics until the bound on everything left falls below tol x amplitude:
    // sqrt(A1), or on the even_dc branch half the swing sqrt(A1) - sqrt(A2) about dc
    // (A1 - A2 = A1/k², free of cancellation near a well bottom).
    const double amplitude = odd_ ? detail::amplitude(p)
                                  : p.A1 / p.k2 / (2 * (std::sqrt(p.A1) + std::sqrt(p.A2)));
    for (int n = odd_ ? 1 : 2; tail_bound(p, n) >= tol * amplitude && tail_bound(p, n) > 0;
         n += 2) {
        const double c = harmonic_coefficient(p, n);
        terms_.push_back({n, harmonic_kind(p), c});
        a_.push_back(c);
        da_.push_back(n * omega0_ * c);
    }
}

SpectralSeries SpectralSeries::rescaled(int ex, int et) const
{
    SpectralSeries s = *this;
    s.omega0_ = std::ldexp(omega0_, et);
    s.period_ = std::ldexp(period_, -et);
    s.dc_ = std::ldexp(dc_, ex);
    for (Harmonic& h : s.terms_) h.coefficient = std::ldexp(h.coefficient, ex);
    for (double& a : s.a_) a = std::ldexp(a, ex);
    for (double& a : s.da_) a = std::ldexp(a, ex + et);
    return s;
}

namespace {

struct Phase {
    detail::HalfAngle h;  // θ = Ω0 t reduced to [-π, π]
};

Phase phase(double t, double period, double omega0)
{
    const double theta = omega0 * std::remainder(t, period);
    return {{std::sin(theta), std::cos(theta)}};
}

}  // namespace

// Summed with Reinsch's form of Clenshaw's recurrence: on a 138-term near-separatrix
// comb at θ within 1e-9 of 0 and π the plain recurrence erred 4.2e-15 of Σ|a_n|, the
// modified one 1.9e-16 (test_series.cpp measures both).
double SpectralSeries::value(double t) const
{
    if (a_.empty()) return dc_;
    const auto [h] = phase(t, period_, omega0_);
    const detail::CosSinSums cs = detail::clenshaw_reinsch(a_, h);
    if (!odd_) return cs.C;                      // dc + Σ a_j cos(2jθ)
    if (sine_) return h.s * cs.C + h.c * cs.S;   // Σ b_j sin((2j+1)θ)
    return h.c * cs.C - h.s * cs.S;              // Σ a_j cos((2j+1)θ)
}

double SpectralSeries::derivative(double t) const
{
    if (a_.empty()) return 0.0;
    const auto [h] = phase(t, period_, omega0_);
    const detail::CosSinSums cs = detail::clenshaw_reinsch(da_, h);
    if (!odd_) return -cs.S;
    if (sine_) return h.c * cs.C - h.s * cs.S;
    return -(h.s * cs.C + h.c * cs.S);
}

}  // namespace quartic::core
