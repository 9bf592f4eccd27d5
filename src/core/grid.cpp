// SPDX-License-Identifier: BSD-3-Clause
#include "core/grid.hpp"

#include <cmath>

#include "core/detail/messages.hpp"

namespace quartic::core {

std::vector<double> linear_grid(double lo, double hi, int n) {
    if (n < 0 || !std::isfinite(lo) || !std::isfinite(hi))
        throw detail::domain_error("quartic::core::linear_grid",
                                   "needs n >= 0 and finite ends; got n =", static_cast<double>(n),
                                   "lo =", lo, "hi =", hi);
    if (n <= 1) return std::vector<double>(static_cast<std::size_t>(n), lo);
    std::vector<double> g(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) g[i] = lo + (hi - lo) * i / (n - 1);
    g.back() = hi;
    return g;
}

std::vector<double> log_grid(double lo, double hi, int n) {
    if (!(lo > 0) || !(hi > 0))
        throw detail::domain_error("quartic::core::log_grid", "needs positive ends; got lo =", lo,
                                   "hi =", hi);
    std::vector<double> g = linear_grid(std::log(lo), std::log(hi), n);
    for (double& x : g) x = std::exp(x);
    if (n >= 1) g.front() = lo;
    if (n >= 2) g.back() = hi;
    return g;
}

}  // namespace quartic::core
