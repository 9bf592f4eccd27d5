// SPDX-License-Identifier: BSD-3-Clause
#include "plot/detail/clip.hpp"

#include <algorithm>
#include <cmath>

namespace quartic::plot::detail {

bool clip_segment(Point& a, Point& b, const Rect& r) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    double t0 = 0, t1 = 1;
    // Each edge: p·t <= q keeps the point inside.
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - r.x, r.right() - a.x, a.y - r.y, r.bottom() - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const Point start{a.x + t0 * dx, a.y + t0 * dy};
    const Point end{a.x + t1 * dx, a.y + t1 * dy};
    a = start;
    b = end;
    return true;
}

namespace {
bool finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

std::vector<std::vector<Point>> clip_polyline(std::span<const Point> points, const Rect& r) {
    std::vector<std::vector<Point>> pieces;
    std::vector<Point> current;
    auto flush = [&] {
        if (current.size() >= 2) pieces.push_back(std::move(current));
        current.clear();
    };
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        Point a = points[i], b = points[i + 1];
        if (!finite(a) || !finite(b) || !clip_segment(a, b, r)) {
            flush();
            continue;
        }
        const bool joins = !current.empty() && current.back().x == a.x && current.back().y == a.y;
        if (!joins) {
            flush();
            current.push_back(a);
        }
        current.push_back(b);
    }
    flush();
    return pieces;
}

namespace {

// One Sutherland–Hodgman pass against the half-plane where inside(p) holds.
template <class Inside, class Cross>
std::vector<Point> clip_edge(const std::vector<Point>& in, Inside inside, Cross cross) {
    std::vector<Point> out;
    if (in.empty()) return out;
    Point prev = in.back();
    for (const Point& cur : in) {
        if (inside(cur)) {
            if (!inside(prev)) out.push_back(cross(prev, cur));
            out.push_back(cur);
        } else if (inside(prev)) {
            out.push_back(cross(prev, cur));
        }
        prev = cur;
    }
    return out;
}

Point at_x(Point a, Point b, double x) { return {x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; }
Point at_y(Point a, Point b, double y) { return {a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; }

}  // namespace

std::vector<Point> clip_polygon(std::span<const Point> polygon, const Rect& r) {
    std::vector<Point> p(polygon.begin(), polygon.end());
    p = clip_edge(
        p, [&](Point q) { return q.x >= r.x; }, [&](Point a, Point b) { return at_x(a, b, r.x); });
    p = clip_edge(
        p, [&](Point q) { return q.x <= r.right(); },
        [&](Point a, Point b) { return at_x(a, b, r.right()); });
    p = clip_edge(
        p, [&](Point q) { return q.y >= r.y; }, [&](Point a, Point b) { return at_y(a, b, r.y); });
    p = clip_edge(
        p, [&](Point q) { return q.y <= r.bottom(); },
        [&](Point a, Point b) { return at_y(a, b, r.bottom()); });
    return p;
}

namespace {
// Squared distance from p to the segment a-b.
double segment_distance2(Point p, Point a, Point b) {
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = p.x - (a.x + t * dx), ey = p.y - (a.y + t * dy);
    return ex * ex + ey * ey;
}
}  // namespace

std::vector<Point> decimate(std::span<const Point> points, double tolerance) {
    if (points.size() <= 2) return {points.begin(), points.end()};
    constexpr std::size_t max_run = 24;  // bounds the work per point
    const double tol2 = tolerance * tolerance;
    std::vector<Point> out{points.front()};
    std::size_t anchor = 0;  // index of out.back() in points
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        // Can the points anchor+1 .. i all be replaced by the segment anchor -> i+1?
        bool fits = i - anchor < max_run;
        for (std::size_t k = anchor + 1; fits && k <= i; ++k)
            fits = segment_distance2(points[k], out.back(), points[i + 1]) <= tol2;
        if (!fits) {
            out.push_back(points[i]);
            anchor = i;
        }
    }
    out.push_back(points.back());
    return out;
}

}  // namespace quartic::plot::detail
