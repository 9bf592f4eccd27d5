// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Figures that exercise every artist, shared by the rasterizing tests and plot_demo.
#include "plot/figure.hpp"

namespace quartic::plot::demo {

// 3 × 3 panels at 10 × 6 in: lines, shaded areas, dashed reference lines, markers
// thinned with every-N, bars on a log axis with rings, a legend in each corner,
// Greek and sub/superscript labels, a raster image, text annotations.
Figure grid_3x3();

// 2 × 3 panels like the paper's spacecraft figure: three curves with markers over one
// period (explicit ticks 0, T/2, T, a vertical reference at T/2, shared y), and below
// bars on a log axis with rings and dashed envelopes, a legend in the first and last.
Figure two_rows();

// 3 × 4 panels of 1000-point lines with markers and areas (the benchmark figure).
Figure grid_12(int points = 1000);

// 1 × 2 panels: a square 3D-like view drawn at render time (an ImageSource made from
// OpenGL-style RGBA rows, box_aspect 1, a legend swatch) beside a line plot.
Figure image_panels();

}  // namespace quartic::plot::demo
