// SPDX-License-Identifier: BSD-3-Clause
#include "plot/detail/annotation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace quartic::plot::detail {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

std::optional<AnnotationPlacement> place_annotation(const Text& t, const PanelLayout& pl,
                                                    TextSize size) {
    const Point anchor = t.coords == Coords::data
                             ? pl.to_figure(t.x, t.y)
                             : Point{pl.box.x + t.x * pl.box.w, pl.box.y + (1 - t.y) * pl.box.h};
    if (!std::isfinite(anchor.x) || !std::isfinite(anchor.y) || t.markup.empty())
        return std::nullopt;
    const double dx = t.halign == HAlign::left     ? 0
                      : t.halign == HAlign::center ? -size.width / 2
                                                   : -size.width;
    const double dy = t.valign == VAlign::top      ? 0
                      : t.valign == VAlign::center ? -size.height / 2
                                                   : -size.height;
    return AnnotationPlacement{anchor, dx, dy, size};
}

Rect annotation_box(const AnnotationPlacement& p, double rotation_deg) {
    // Cairo turns user space by −rotation (y grows downwards), as draw_text does.
    const double a = -rotation_deg * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
    const std::array<Point, 4> corners{{{p.dx, p.dy},
                                        {p.dx + p.size.width, p.dy},
                                        {p.dx, p.dy + p.size.height},
                                        {p.dx + p.size.width, p.dy + p.size.height}}};
    double x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
    for (const Point& q : corners) {
        const double x = p.anchor.x + c * q.x - s * q.y, y = p.anchor.y + s * q.x + c * q.y;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace quartic::plot::detail
