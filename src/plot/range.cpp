// SPDX-License-Identifier: BSD-3-Clause
#include "plot/range.hpp"

#include <algorithm>
#include <cmath>

namespace quartic::plot {

void Extent::include(double v, Scale scale) {
    if (!std::isfinite(v) || (scale == Scale::log && !(v > 0))) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
}

void Extent::include(const Extent& other) {
    if (other.empty()) return;
    lo = std::min(lo, other.lo);
    hi = std::max(hi, other.hi);
}

namespace {

Range singular(double v, Scale scale) {
    if (scale == Scale::log) return {v / std::sqrt(10.0), v * std::sqrt(10.0)};
    const double d = v == 0 ? 1.0 : 0.1 * std::abs(v);
    return {v - d, v + d};
}

// In the axis coordinate: identity (linear) or log10.
double forward(double v, Scale s) { return s == Scale::log ? std::log10(v) : v; }
double inverse(double t, Scale s) { return s == Scale::log ? std::pow(10.0, t) : t; }

}  // namespace

Range auto_range(const Extent& data, Scale scale, double margin, std::span<const double> sticky) {
    if (data.empty()) return scale == Scale::log ? Range{1, 10} : Range{0, 1};
    if (data.lo == data.hi) return singular(data.lo, scale);
    const double t_lo = forward(data.lo, scale), t_hi = forward(data.hi, scale);
    const double pad = margin * (t_hi - t_lo);
    Range r{inverse(t_lo - pad, scale), inverse(t_hi + pad, scale)};
    for (double s : sticky) {
        if (s <= data.lo && s > r.lo) r.lo = s;
        if (s >= data.hi && s < r.hi) r.hi = s;
    }
    return r;
}

}  // namespace quartic::plot
