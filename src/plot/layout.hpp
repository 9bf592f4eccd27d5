// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where everything goes: the axes box of every panel, its ticks and tick labels, titles,
// axis labels and legend, all in figure points (geometry.hpp). Tick labels, titles and
// the suptitle are measured with Pango, and the boxes are shrunk so that nothing
// overlaps a neighbour or leaves the figure. The renderer draws exactly this layout;
// tests inspect it without rasterizing.
#include <vector>

#include "plot/figure.hpp"
#include "plot/geometry.hpp"

namespace quartic::plot {

struct AxisLayout {
    Scale scale = Scale::linear;
    Range range;
    std::vector<double> major, minor;  // tick values inside the range
    std::vector<std::string> labels;   // markup, one per major tick
    std::vector<Rect> label_boxes;     // where each label is drawn (empty when hidden)
    bool tick_labels_shown = true;
    bool label_shown = true;

    // Position of v along the axis: 0 at range.lo, 1 at range.hi; NaN for v <= 0 on a
    // log axis.
    double fraction(double v) const;
};

struct PanelLayout {
    bool visible = true;
    Rect box;                              // the axes rectangle; artists are clipped to it
    Rect extent;                           // the box and every decoration drawn around it
    Rect title, x_label, y_label, legend;  // empty when absent; y_label is the rotated text's box
    AxisLayout x, y;
    // The widths the title and axis labels were wrapped to (the renderer lays them out
    // again with the same widths).
    double title_wrap = -1, x_label_wrap = -1, y_label_wrap = -1;
    int legend_columns = 1;  // fewer than asked when the legend would not fit in the box

    // Data coordinates to figure points.
    Point to_figure(double x, double y) const;

    std::vector<PanelLayout> insets;  // parallel to Axes::insets
};

struct FigureLayout {
    double width = 0, height = 0;  // points
    double scale = 1;              // PNG pixels per point (dpi / 72)
    Rect suptitle;                 // empty when absent
    double suptitle_wrap = -1;
    Rect caption;  // empty when absent
    double caption_wrap = -1;
    std::vector<PanelLayout> panels;  // parallel to Figure::panels
};

// The axes box of a panel in whole PNG pixels (the box scaled by dpi/72, its edges
// rounded): where the PNG renderer clips the panel and puts a box-filling RasterImage.
struct PixelBox {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const PixelBox&) const = default;
};
PixelBox pixel_box(const FigureLayout& layout, std::size_t panel);
// The same at `dpi` (edges rounded at dpi/72 pixels a point): the size an ImageSource is
// asked for, at fig.dpi in a PNG and at fig.print_dpi in a PDF (whose own layout, made
// at 1 unit a point, can differ from compute_layout's by about 0.001 pt: rarely a pixel).
PixelBox pixel_box(const FigureLayout& layout, std::size_t panel, double dpi);

// The largest box of width / height `aspect` inside `cell`, centred in it (where a panel
// with Axes::box_aspect goes).
Rect fit_aspect(const Rect& cell, double aspect);

// The layout the PNG renderer uses for `fig`. Throws Error for an invalid figure
// (validate in figure.hpp).
FigureLayout compute_layout(const Figure& fig);

}  // namespace quartic::plot
