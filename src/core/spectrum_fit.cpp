// SPDX-License-Identifier: BSD-3-Clause
#include "core/spectrum_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/special_functions/cos_pi.hpp>
#include <boost/math/special_functions/sin_pi.hpp>

#include "core/detail/messages.hpp"

namespace quartic::core {

namespace {

constexpr const char* fit_fn = "quartic::core::fourier_fit";

// Neumaier's compensated sum: the running sum and the rounding errors it dropped.
class CompensatedSum {
public:
    void add(double x) {
        const double t = sum_ + x;
        lost_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
        sum_ = t;
    }
    double value() const { return sum_ + lost_; }

private:
    double sum_ = 0;
    double lost_ = 0;
};

// cos(2πm/N) and sin(2πm/N) for m = 0 .. N-1, from cos_pi/sin_pi of the exact ratio
// 2m/N (no rounding of 2π).
struct UnitRoots {
    std::vector<double> c, s;
    explicit UnitRoots(std::size_t N) : c(N), s(N) {
        for (std::size_t m = 0; m < N; ++m) {
            const double x = 2.0 * static_cast<double>(m) / static_cast<double>(N);
            c[m] = boost::math::cos_pi(x);
            s[m] = boost::math::sin_pi(x);
        }
    }
};

void check_fit(std::size_t N, double period, int n_max) {
    if (N < 3)
        throw detail::domain_error(fit_fn, "needs at least 3 samples per period; got",
                                   static_cast<double>(N));
    if (!(period > 0) || !std::isfinite(period))
        throw detail::domain_error(fit_fn, "needs a positive finite period; got", period);
    if (n_max < 0 || 2 * static_cast<std::size_t>(n_max) >= N)
        throw detail::domain_error(fit_fn, "needs 0 <= n_max < N/2 (no aliasing of the",
                                   "Nyquist term); got n_max =", static_cast<double>(n_max),
                                   "for N =", static_cast<double>(N));
}

// A reference coefficient and the one it is compared with.
struct TermPair {
    double reference = 0, got = 0;
};

}  // namespace

FourierCoefficients FourierCoefficients::zeros(double period, int n_max) {
    FourierCoefficients c;
    c.period = period;
    c.cos_part.assign(static_cast<std::size_t>(n_max) + 1, 0.0);
    c.sin_part.assign(static_cast<std::size_t>(n_max) + 1, 0.0);
    return c;
}

double FourierCoefficients::amplitude(int n) const {
    if (n == 0) return std::abs(dc);
    return std::hypot(cos_part.at(n), sin_part.at(n));
}

double FourierCoefficients::largest() const {
    double m = std::abs(dc);
    for (std::size_t n = 1; n < cos_part.size(); ++n)
        m = std::max({m, std::abs(cos_part[n]), std::abs(sin_part[n])});
    return m;
}

std::vector<double> periodic_grid(double period, int samples, double t0) {
    std::vector<double> t(static_cast<std::size_t>(std::max(samples, 0)));
    for (std::size_t j = 0; j < t.size(); ++j)
        t[j] = t0 + period * static_cast<double>(j) / static_cast<double>(samples);
    return t;
}

FourierCoefficients fourier_fit(std::span<const double> samples, double period, int n_max) {
    const std::size_t N = samples.size();
    check_fit(N, period, n_max);
    const UnitRoots roots(N);
    FourierCoefficients out = FourierCoefficients::zeros(period, n_max);
    CompensatedSum mean;
    for (double f : samples) mean.add(f);
    out.dc = mean.value() / static_cast<double>(N);
    for (int n = 1; n <= n_max; ++n) {
        CompensatedSum a, b;
        std::size_t m = 0;  // n·j mod N
        for (std::size_t j = 0; j < N; ++j) {
            a.add(samples[j] * roots.c[m]);
            b.add(samples[j] * roots.s[m]);
            m += static_cast<std::size_t>(n);
            if (m >= N) m -= N;
        }
        out.cos_part[n] = 2 * a.value() / static_cast<double>(N);
        out.sin_part[n] = 2 * b.value() / static_cast<double>(N);
    }
    return out;
}

SpectrumAgreement compare_spectra(const FourierCoefficients& reference,
                                  const FourierCoefficients& got, double significant) {
    SpectrumAgreement a;
    a.largest = reference.largest();
    const int n_max = std::min(reference.n_max(), got.n_max());
    auto visit = [&](int n, TermPair t) {
        const double diff = std::abs(t.reference - t.got);
        const double err = a.largest > 0 ? diff / a.largest : diff;
        if (err > a.max_error || std::isnan(err)) {
            a.max_error = std::isnan(err) ? std::numeric_limits<double>::infinity() : err;
            a.worst_error_n = n;
        }
        if (a.largest > 0 && std::abs(t.reference) >= significant * a.largest) {
            ++a.significant_terms;
            const double rel = diff / std::abs(t.reference);
            if (rel > a.max_relative || std::isnan(rel)) {
                a.max_relative = std::isnan(rel) ? std::numeric_limits<double>::infinity() : rel;
                a.worst_relative_n = n;
            }
        }
    };
    visit(0, {reference.dc, got.dc});
    for (int n = 1; n <= n_max; ++n) {
        visit(n, {reference.cos_part[n], got.cos_part[n]});
        visit(n, {reference.sin_part[n], got.sin_part[n]});
    }
    return a;
}

}  // namespace quartic::core
