#pragma once
// Figures that exercise every artist, shared by the rasterizing tests and plot_demo.
#include "plot/figure.hpp"

namespace quartic::plot::demo {

// 3 × 3 panels at 10 × 6 in: lines, shaded areas, dashed reference lines, markers
// thinned with every-N, bars on a log axis with rings, a legend in each corner,
// Greek and sub/superscript labels, a raster image, text annotations.
Figure grid_3x3();

// 3 × 4 panels of 1000-point lines with markers and areas (the benchmark figure).
Figure grid_12(int points = 1000);

}  // namespace quartic::plot::demo
