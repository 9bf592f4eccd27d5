// SPDX-License-Identifier: BSD-3-Clause
#include "core/separatrix.hpp"

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/ooura_fourier_integrals.hpp>

#include <cmath>
#include <limits>
#include <optional>

#include "core/detail/messages.hpp"

namespace quartic::core {
namespace {

void require_separatrix(const char* fn, const SpectralParams& p) {
    if (p.kind.regime != Regime::separatrix)
        throw detail::domain_error(fn, "needs a separatrix; the motion at E =", p.energy, "is",
                                   to_string(p.kind.regime));
}

// sech x = 2e^{-|x|}/(1 + e^{-2|x|}), finite for every x.
double sech(double x) {
    const double e = std::exp(-std::abs(x));
    return 2 * e / (1 + e * e);
}

// C or S at x = κΩ/Ω_L (eq:spectral_sep), through e^{-x} so that neither overflows.
double density_at(bool cosine, double zeta, double x) {
    const double e = std::exp(-x);
    return cosine ? 2 * e / (zeta * (1 + e * e)) : 2 * e / (zeta * -std::expm1(-2 * x));
}

}  // namespace

// (+1,-1): x = sqrt(A1) sech(Ω_L t); (-1,+1): x = sqrt(A1) tanh(Ω_L t)
// (eq:proof_sep_transform, DLMF 22.5(ii)).
double separatrix_closed_form(const SpectralParams& p, double t) {
    require_separatrix("quartic::core::separatrix_closed_form", p);
    const double x = p.Omega_L * t;
    const double amplitude = std::sqrt(p.A1);
    return p.kind.spectral_class == 1 ? amplitude * sech(x) : amplitude * std::tanh(x);
}

double separatrix_closed_form_derivative(const SpectralParams& p, double t) {
    require_separatrix("quartic::core::separatrix_closed_form_derivative", p);
    const double x = p.Omega_L * t;
    const double scale = std::sqrt(p.A1) * p.Omega_L;
    const double s = sech(x);
    return p.kind.spectral_class == 1 ? -scale * s * std::tanh(x) : scale * s * s;
}

double continuum_density(const SpectralParams& p, double frequency) {
    require_separatrix("quartic::core::continuum_density", p);
    if (!(frequency >= 0))
        throw detail::domain_error("quartic::core::continuum_density",
                                   "needs a frequency >= 0; got", frequency);
    return density_at(p.kind.spectral_class == 1, p.zeta, p.kappa / p.Omega_L * frequency);
}

struct ContinuumIntegral::Impl {
    bool cosine = true;  // class 1: C(Ω) cos(Ωt); class 2: S(Ω) sin(Ωt)
    double zeta = 1;
    double rate = 1;  // κ/Ω_L
    std::optional<boost::math::quadrature::ooura_fourier_cos<double>> cos_rule;
    std::optional<boost::math::quadrature::ooura_fourier_sin<double>> sin_rule;
    std::optional<boost::math::quadrature::exp_sinh<double>> plain_rule;  // t = 0

    double density(double omega) const { return density_at(cosine, zeta, rate * omega); }
};

namespace {

// Ooura's rules stop once two refinements differ by this much relative (the newer one
// is then far more accurate), starting from the level where the previous call ended.
// Measured over 300 calls in random order for sech and tanh (|Ω_L t| <= 10): with the
// default 8 precomputed levels calls go on to fine levels whose sums lose 2-3e-14 to
// round-off; 3 precomputed levels (up to 4 more are added only when needed) and a goal
// of 16 eps stay within 5.4e-15 absolute (amplitudes up to 2.65).
constexpr double ooura_goal = 16 * std::numeric_limits<double>::epsilon();
constexpr std::size_t ooura_levels = 3;

}  // namespace

ContinuumIntegral::ContinuumIntegral(const SpectralParams& p) : impl_(std::make_unique<Impl>()) {
    require_separatrix("quartic::core::ContinuumIntegral", p);
    impl_->cosine = p.kind.spectral_class == 1;
    impl_->zeta = p.zeta;
    impl_->rate = p.kappa / p.Omega_L;
    if (impl_->cosine) {
        impl_->cos_rule.emplace(ooura_goal, ooura_levels);
        impl_->plain_rule.emplace();
    } else {
        impl_->sin_rule.emplace(ooura_goal, ooura_levels);
    }
}

ContinuumIntegral::~ContinuumIntegral() = default;
ContinuumIntegral::ContinuumIntegral(ContinuumIntegral&&) noexcept = default;
ContinuumIntegral& ContinuumIntegral::operator=(ContinuumIntegral&&) noexcept = default;

double ContinuumIntegral::value(double t) {
    Impl& m = *impl_;
    auto f = [&m](double omega) { return m.density(omega); };
    if (m.cosine) {
        // Even in t; at t = 0 the integral is not oscillatory: ∫0^∞ C(Ω) dΩ.
        if (t == 0) return m.plain_rule->integrate(f, ooura_goal);
        return m.cos_rule->integrate(f, std::abs(t)).first;
    }
    // Odd in t, and 0 at t = 0.
    if (t == 0) return 0.0;
    const double v = m.sin_rule->integrate(f, std::abs(t)).first;
    return t < 0 ? -v : v;
}

}  // namespace quartic::core
