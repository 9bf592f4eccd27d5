// SPDX-License-Identifier: BSD-3-Clause
#include "report/figures/samples.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quartic::report::detail {

std::vector<double> merged(std::vector<double> a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

std::vector<double> sampled(const std::vector<double>& x, const std::function<double(double)>& f) {
    std::vector<double> y;
    y.reserve(x.size());
    for (double v : x) y.push_back(f(v));
    return y;
}

double max_abs_difference(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size()) throw std::logic_error("max_abs_difference: sizes differ");
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

}  // namespace quartic::report::detail
