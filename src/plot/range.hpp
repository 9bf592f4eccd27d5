// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Axis ranges from data: extents, autoscale margins, sticky edges (matplotlib's
// margins and sticky_edges): a bar's bottom or an area's baseline stays on the axis
// edge instead of floating a margin away from it.
#include <limits>
#include <span>

namespace quartic::plot {

enum class Scale { linear, log };

struct Range {
    double lo = 0, hi = 1;
    double span() const { return hi - lo; }
    bool operator==(const Range&) const = default;
};

// The smallest and largest value seen; empty until include() has seen a usable value
// (finite, and > 0 on a log scale).
struct Extent {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    bool empty() const { return lo > hi; }
    void include(double v, Scale scale = Scale::linear);
    void include(const Extent& other);
};

// The axis range for data spanning `data`: widened by margin × span on each side
// (in log10 space on a log axis), except that an end lying on a sticky value (within
// the data, or between the data and the widened end) stops at that value. An empty
// extent gives [0, 1] (linear) or [1, 10] (log); a single value v gives v ± 10 % of |v|
// (± 1 when v = 0) or [v/√10, v·√10].
Range auto_range(const Extent& data, Scale scale, double margin,
                 std::span<const double> sticky = {});

}  // namespace quartic::plot
