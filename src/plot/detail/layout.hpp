// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The layout computed with the renderer's own text engine (shares its layout cache).
#include "plot/detail/text.hpp"
#include "plot/layout.hpp"

namespace quartic::plot::detail {

FigureLayout layout_figure(const Figure& fig, TextEngine& text, double scale);

// A rectangle in points on whole pixels at `scale` pixels a point (edges rounded).
PixelBox pixels_of(const Rect& box, double scale);

}  // namespace quartic::plot::detail
