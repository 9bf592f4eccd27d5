#pragma once
// The layout computed with the renderer's own text engine (shares its layout cache).
#include "plot/detail/text.hpp"
#include "plot/layout.hpp"

namespace quartic::plot::detail {

FigureLayout layout_figure(const Figure& fig, TextEngine& text, double scale);

}  // namespace quartic::plot::detail
