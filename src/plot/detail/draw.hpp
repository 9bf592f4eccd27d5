// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drawing a laid-out figure with Cairo, in figure points (the caller scales the
// context for raster output). Internal to src/plot.
#include <cairo.h>

#include "plot/detail/text.hpp"
#include "plot/figure.hpp"
#include "plot/layout.hpp"

namespace quartic::plot::detail {

// The whole figure: background, suptitle, every visible panel. ImageSource rasters are
// made at the target's pixels on a raster target, else at fig.print_dpi.
void draw_figure(cairo_t* cr, const Figure& fig, const FigureLayout& layout, TextEngine& text);

// Pieces of a panel, in drawing order.
void draw_axes_under(cairo_t* cr, const Axes& axes, const PanelLayout& pl,
                     const Style& st);  // background, grid, reference lines
// ImageSource rasters are made at image_scale pixels a point.
void draw_artists(cairo_t* cr, const Axes& axes, const PanelLayout& pl, const Style& st,
                  TextEngine& text, double image_scale);
void draw_axes_over(cairo_t* cr, const Axes& axes, const PanelLayout& pl, const Style& st,
                    TextEngine& text);  // frame, ticks, labels, title

// A marker of `diameter` points centred at (x, y); rings are stroked with ring_width.
void add_marker_path(cairo_t* cr, MarkerShape shape, double x, double y, double diameter);
void paint_markers(cairo_t* cr, MarkerShape shape, Color color, double ring_width);

// Clips to the box; on an image target, to the box rounded to whole device pixels.
void clip_to_box(cairo_t* cr, const Rect& box);

// Dash lengths are in multiples of the line width.
void set_dash(cairo_t* cr, const std::vector<double>& dash, double width);

}  // namespace quartic::plot::detail
