// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Points and rectangles in figure coordinates: points (1/72 in) from the top-left corner
// of the figure, y growing downwards.
#include <algorithm>

namespace quartic::plot {

struct Point {
    double x = 0, y = 0;
};

struct Rect {
    double x = 0, y = 0, w = 0, h = 0;

    double right() const { return x + w; }
    double bottom() const { return y + h; }
    bool empty() const { return !(w > 0 && h > 0); }
    Rect inflated(double d) const { return {x - d, y - d, w + 2 * d, h + 2 * d}; }
    // True when the two overlap in an area (touching edges do not count).
    bool overlaps(const Rect& o) const {
        return !empty() && !o.empty() && std::max(x, o.x) < std::min(right(), o.right()) &&
               std::max(y, o.y) < std::min(bottom(), o.bottom());
    }
    bool contains(const Rect& o, double tol = 1e-9) const {
        return o.x >= x - tol && o.y >= y - tol && o.right() <= right() + tol &&
               o.bottom() <= bottom() + tol;
    }
    bool contains(Point p) const {
        return p.x >= x && p.x <= right() && p.y >= y && p.y <= bottom();
    }
};

}  // namespace quartic::plot
