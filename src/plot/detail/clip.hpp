// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Clipping in figure coordinates before anything reaches Cairo, so that a curve running
// far off the axes (a potential, a runaway solution) never hands Cairo coordinates its
// fixed-point arithmetic cannot hold, and PDFs carry no invisible path data.
#include <span>
#include <vector>

#include "plot/geometry.hpp"

namespace quartic::plot::detail {

// Liang–Barsky: shortens the segment a-b to its part inside r; false when none is.
bool clip_segment(Point& a, Point& b, const Rect& r);

// The pieces of a polyline inside r. A non-finite point breaks the line.
std::vector<std::vector<Point>> clip_polyline(std::span<const Point> points, const Rect& r);

// Sutherland–Hodgman: the polygon cut to r (empty when nothing is inside).
std::vector<Point> clip_polygon(std::span<const Point> polygon, const Rect& r);

// Drops the points a polyline can lose without moving by more than `tolerance`: each
// dropped point lies within tolerance of the segment that replaces it (the first and last
// points always stay). A smooth 1000-point curve keeps a few dozen points; Cairo's
// stroker is the main cost of a figure.
std::vector<Point> decimate(std::span<const Point> points, double tolerance);

}  // namespace quartic::plot::detail
