// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Legend geometry (shared by the layout, which sizes and places the box, and the
// renderer, which draws it) and drawing.
#include <cairo.h>

#include <vector>

#include "plot/detail/text.hpp"
#include "plot/figure.hpp"
#include "plot/layout.hpp"

namespace quartic::plot::detail {

struct LegendCell {
    std::size_t entry = 0;
    Rect handle;  // the sample, relative to the legend's top-left corner
    Point text;   // top-left of the label, relative likewise
    PangoLayout* layout = nullptr;
};

struct LegendGeometry {
    double width = 0, height = 0;
    std::vector<LegendEntry> entries;
    std::vector<LegendCell> cells;
    bool empty() const { return entries.empty(); }
};

// Entries laid out in `columns` columns, filled top to bottom (empty when the legend is
// hidden or nothing has a label).
LegendGeometry legend_geometry(const Axes& axes, const Style& style, TextEngine& text, int columns);

void draw_legend(cairo_t* cr, const Axes& axes, const PanelLayout& panel,
                 const LegendGeometry& legend, const Style& style);

}  // namespace quartic::plot::detail
