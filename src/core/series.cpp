// SPDX-License-Identifier: BSD-3-Clause
#include "core/series.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <stdexcept>
#include <string>

#include "core/detail/clenshaw.hpp"
#include "core/detail/messages.hpp"
#include "core/detail/period.hpp"
#include "core/detail/spectral_build.hpp"

namespace quartic::core {
namespace {

bool has_series(Regime r) {
    return r == Regime::odd || r == Regime::even_dc || r == Regime::harmonic ||
           r == Regime::equilibrium;
}

}  // namespace

SpectralSeries::SpectralSeries(const SpectralParams& p, double tol) {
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
    // Keep harmonics until the bound on everything left falls below tol x amplitude:
    // sqrt(A1), or on the even_dc branch half the swing sqrt(A1) - sqrt(A2) about dc
    // (A1 - A2 = A1/k², free of cancellation near a well bottom).
    const double amplitude =
        odd_ ? detail::amplitude(p) : p.A1 / p.k2 / (2 * (std::sqrt(p.A1) + std::sqrt(p.A2)));
    for (int n = odd_ ? 1 : 2; tail_bound(p, n) >= tol * amplitude && tail_bound(p, n) > 0;
         n += 2) {
        terms_.push_back({n, harmonic_kind(p), harmonic_coefficient(p, n)});
    }
    lay_out();
}

void SpectralSeries::lay_out() {
    a_.clear();
    da_.clear();
    if (!odd_) {
        a_.push_back(dc_);
        da_.push_back(0.0);
    }
    for (const Harmonic& h : terms_) {
        a_.push_back(h.coefficient);
        da_.push_back(h.n * omega0_ * h.coefficient);
    }
}

SpectralSeries SpectralSeries::from_lines(double Omega0, double dc, std::vector<Harmonic> terms) {
    constexpr const char* fn = "quartic::core::SpectralSeries::from_lines";
    if (!(Omega0 > 0) || !std::isfinite(Omega0) || !std::isfinite(dc))
        throw detail::domain_error(fn, "needs a finite Omega0 > 0 and dc; got", Omega0, dc);
    SpectralSeries s;
    s.omega0_ = Omega0;
    s.period_ = 2 * std::numbers::pi / Omega0;
    s.dc_ = dc;
    s.odd_ = terms.empty() ? dc == 0 : terms.front().n % 2 == 1;
    s.sine_ = !terms.empty() && terms.front().kind == Kind::sin;
    if (s.odd_ && dc != 0) throw detail::domain_error(fn, "an odd comb has no dc; got", dc);
    for (std::size_t i = 0; i < terms.size(); ++i) {
        const Harmonic& h = terms[i];
        const bool in_place = h.n == int(2 * i) + (s.odd_ ? 1 : 2) &&
                              h.kind == (s.sine_ ? Kind::sin : Kind::cos) &&
                              std::isfinite(h.coefficient) && (s.odd_ || !s.sine_);
        if (!in_place)
            throw detail::domain_error(fn,
                                       "the lines must be n = 1, 3, ... of one kind or cosines "
                                       "n = 2, 4, ...; got n =",
                                       double(h.n));
    }
    s.terms_ = std::move(terms);
    s.lay_out();
    return s;
}

SpectralSeries SpectralSeries::rescaled(int ex, int et) const {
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

// θ = Ω0 t with t reduced by whole periods (detail::reduced_time).
Phase phase(double t, double period, double omega0) {
    const double theta = omega0 * detail::reduced_time(t, period);
    return {{std::sin(theta), std::cos(theta)}};
}

// The sums at φ = 2θ combined into q (value) or dq/dt (derivative): even_dc series
// are Σ a_j cos(2jθ) with dc in a_0; odd ones Σ a_j cos((2j+1)θ) or Σ b_j sin((2j+1)θ).
struct Combine {
    bool odd = true;
    bool sine = false;

    double value(detail::HalfAngle h, detail::CosSinSums cs) const {
        if (!odd) return cs.C;
        if (sine) return h.s * cs.C + h.c * cs.S;
        return h.c * cs.C - h.s * cs.S;
    }
    double derivative(detail::HalfAngle h, detail::CosSinSums cs) const {
        if (!odd) return -cs.S;
        if (sine) return h.c * cs.C - h.s * cs.S;
        return -(h.s * cs.C + h.c * cs.S);
    }
};

void check_sizes(std::span<const double> t, std::span<double> out) {
    if (t.size() != out.size())
        throw std::invalid_argument("quartic::core::SpectralSeries: " + std::to_string(t.size()) +
                                    " times for " + std::to_string(out.size()) + " outputs");
}

// Four times per recurrence, then the rest one by one.
template <class Finish>
void batch(std::span<const double> a, double period, double omega0, std::span<const double> t,
           std::span<double> out, Finish finish) {
    constexpr std::size_t lanes = 4;
    std::size_t i = 0;
    for (; i + lanes <= t.size(); i += lanes) {
        detail::HalfAngle h[lanes];
        detail::CosSinSums cs[lanes];
        for (std::size_t j = 0; j < lanes; ++j) h[j] = phase(t[i + j], period, omega0).h;
        detail::clenshaw_reinsch_lanes<lanes>(a, h, cs);
        for (std::size_t j = 0; j < lanes; ++j) out[i + j] = finish(h[j], cs[j]);
    }
    for (; i < t.size(); ++i) {
        const detail::HalfAngle h = phase(t[i], period, omega0).h;
        out[i] = finish(h, detail::clenshaw_reinsch(a, h));
    }
}

}  // namespace

// Summed with Reinsch's form of Clenshaw's recurrence: on a 138-term near-separatrix
// comb at θ within 1e-9 of 0 and π the plain recurrence erred 4.2e-15 of Σ|a_n|, the
// modified one 1.9e-16 (test_series.cpp measures both).
double SpectralSeries::value(double t) const {
    if (a_.empty()) return dc_;
    const auto [h] = phase(t, period_, omega0_);
    return Combine{odd_, sine_}.value(h, detail::clenshaw_reinsch(a_, h));
}

double SpectralSeries::derivative(double t) const {
    if (a_.empty()) return 0.0;
    const auto [h] = phase(t, period_, omega0_);
    return Combine{odd_, sine_}.derivative(h, detail::clenshaw_reinsch(da_, h));
}

void SpectralSeries::values(std::span<const double> t, std::span<double> out) const {
    check_sizes(t, out);
    if (a_.empty()) {
        std::fill(out.begin(), out.end(), dc_);
        return;
    }
    const Combine c{odd_, sine_};
    batch(a_, period_, omega0_, t, out,
          [c](detail::HalfAngle h, detail::CosSinSums cs) { return c.value(h, cs); });
}

void SpectralSeries::derivatives(std::span<const double> t, std::span<double> out) const {
    check_sizes(t, out);
    if (a_.empty()) {
        std::fill(out.begin(), out.end(), 0.0);
        return;
    }
    const Combine c{odd_, sine_};
    batch(da_, period_, omega0_, t, out,
          [c](detail::HalfAngle h, detail::CosSinSums cs) { return c.derivative(h, cs); });
}

}  // namespace quartic::core
