// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/rk4_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "report/figures/samples.hpp"

namespace quartic::report::detail {

namespace {

// RK4 at the times (ordered by |t|) up to the last one it reaches with a finite state.
// rk4_quartic refuses a run that leaves the doubles, so the reachable prefix is found by
// bisection: each attempt integrates only up to its own last |t|.
core::Trajectory1D finite_rk4(const core::Quartic& u, double x0, double v0,
                              const std::vector<double>& by_magnitude, double dt) {
    const auto attempt = [&](std::size_t n) {
        std::vector<double> t(by_magnitude.begin(), by_magnitude.begin() + std::ptrdiff_t(n));
        std::sort(t.begin(), t.end());
        return core::rk4_quartic(u, x0, v0, t, dt);
    };
    try {
        return attempt(by_magnitude.size());
    } catch (const core::DomainError&) {
        std::size_t ok = 0, fails = by_magnitude.size();
        while (fails - ok > 1) {
            const std::size_t mid = ok + (fails - ok) / 2;
            try {
                attempt(mid);
                ok = mid;
            } catch (const core::DomainError&) {
                fails = mid;
            }
        }
        return attempt(ok);
    }
}

}  // namespace

Comparison compare_with_rk4(const core::Quartic& u, double x0, double v0, std::vector<double> times,
                            double dt, const std::function<double(double)>& solution) {
    std::sort(times.begin(), times.end(),
              [](double a, double b) { return std::abs(a) < std::abs(b); });
    times.erase(std::unique(times.begin(), times.end()), times.end());
    Comparison c;
    c.rk4 = finite_rk4(u, x0, v0, times, dt);
    c.t = c.rk4.t;
    c.reference = sampled(c.t, solution);
    c.max_error = max_abs_difference(c.reference, c.rk4.x);
    c.runaway_after = std::numeric_limits<double>::quiet_NaN();
    if (c.t.size() < times.size()) {
        c.max_error = std::numeric_limits<double>::infinity();
        c.runaway_after = std::abs(times[c.t.size()]);
    }
    return c;
}

Samples rk4_at(const Comparison& c, const std::vector<double>& times) {
    Samples s;
    for (double t : times) {
        const auto it = std::lower_bound(c.t.begin(), c.t.end(), t);
        if (it == c.t.end() || *it != t) continue;
        s.t.push_back(t);
        s.x.push_back(c.rk4.x[std::size_t(it - c.t.begin())]);
    }
    return s;
}

}  // namespace quartic::report::detail
