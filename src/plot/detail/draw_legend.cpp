// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include "plot/detail/draw.hpp"
#include "plot/detail/legend.hpp"
#include "util/overloaded.hpp"

namespace quartic::plot::detail {

LegendGeometry legend_geometry(const Axes& a, const Style& st, TextEngine& text, int columns) {
    LegendGeometry g;
    if (!a.legend.show) return g;
    g.entries = legend_entries(a);
    if (g.entries.empty()) return g;
    const LegendStyle& ls = st.legend;
    const std::size_t n = g.entries.size();
    const std::size_t cols = std::min<std::size_t>(std::max(columns, 1), n);
    const std::size_t rows = (n + cols - 1) / cols;
    std::vector<double> row_h(rows, 0), col_w(cols, 0);
    std::vector<TextSize> sizes;
    for (std::size_t i = 0; i < n; ++i) {
        LegendCell cell;
        cell.entry = i;
        cell.layout = text.layout({g.entries[i].label, st.font.family, st.font.legend});
        sizes.push_back(TextEngine::size_of(cell.layout));
        const std::size_t r = i % rows, c = i / rows;  // filled column by column
        row_h[r] = std::max({row_h[r], sizes[i].height, st.lines.marker_size});
        col_w[c] = std::max(col_w[c], ls.handle_length + ls.handle_gap + sizes[i].width);
        g.cells.push_back(cell);
    }
    std::vector<double> row_y(rows), col_x(cols);
    double y = ls.padding;
    for (std::size_t r = 0; r < rows; ++r, y += ls.row_gap) {
        row_y[r] = y;
        y += row_h[r];
    }
    double x = ls.padding;
    for (std::size_t c = 0; c < cols; ++c, x += ls.column_gap) {
        col_x[c] = x;
        x += col_w[c];
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t r = i % rows, c = i / rows;
        LegendCell& cell = g.cells[i];
        cell.handle = {col_x[c], row_y[r], ls.handle_length, row_h[r]};
        cell.text = {col_x[c] + ls.handle_length + ls.handle_gap,
                     row_y[r] + (row_h[r] - sizes[i].height) / 2};
    }
    g.width = x - ls.column_gap + ls.padding;
    g.height = y - ls.row_gap + ls.padding;
    return g;
}

namespace {

// A filled patch across the handle, for artists that fill regions.
void draw_patch(cairo_t* cr, const Rect& h, Color c, double alpha, const Style& st) {
    const double ph = std::min(h.h, 0.75 * st.font.legend);
    cairo_rectangle(cr, h.x, h.y + h.h / 2 - ph / 2, h.w, ph);
    set_source(cr, c, alpha);
    cairo_fill(cr);
}

// A small framed square of an image's swatch colour.
void draw_swatch(cairo_t* cr, const Rect& h, Color c, const Style& st) {
    const double side = std::min(h.h, 0.75 * st.font.legend);
    cairo_rectangle(cr, h.x + (h.w - side) / 2, h.y + (h.h - side) / 2, side, side);
    set_source(cr, c);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, st.legend.edge_width);
    set_source(cr, st.axes.edge);
    cairo_stroke(cr);
}

void draw_handle(cairo_t* cr, const Axes& a, std::size_t index, const Rect& h, const Style& st) {
    const Color c = artist_color(a, index, st);
    const double cy = h.y + h.h / 2;
    std::visit(util::overloaded{
                   [&](const Line& l) {
                       const double w = l.width > 0 ? l.width : st.lines.width;
                       cairo_move_to(cr, h.x, cy);
                       cairo_line_to(cr, h.right(), cy);
                       cairo_set_line_width(cr, w);
                       set_dash(cr, l.dash, w);
                       set_source(cr, c, l.alpha);
                       cairo_stroke(cr);
                       set_dash(cr, {}, w);
                   },
                   [&](const Markers& m) {
                       add_marker_path(cr, m.shape, h.x + h.w / 2, cy,
                                       m.size > 0 ? m.size : st.lines.marker_size);
                       paint_markers(cr, m.shape, with_alpha(c, c.a * m.alpha),
                                     st.lines.ring_width);
                   },
                   [&](const Area& ar) {
                       draw_patch(cr, h, c, ar.alpha >= 0 ? ar.alpha : st.lines.area_alpha, st);
                   },
                   [&](const Bars& b) { draw_patch(cr, h, c, b.alpha, st); },
                   [](const Text&) {},  // never in a legend: no label
                   [&](const RasterImage&) { draw_swatch(cr, h, c, st); },
                   [&](const ImageSource&) { draw_swatch(cr, h, c, st); },
               },
               a.artists[index]);
}

}  // namespace

void draw_legend(cairo_t* cr, const Axes& a, const PanelLayout& pl, const LegendGeometry& g,
                 const Style& st) {
    if (g.empty() || pl.legend.empty()) return;
    const Rect& r = pl.legend;
    if (a.legend.frame) {
        cairo_rectangle(cr, r.x, r.y, r.w, r.h);
        set_source(cr, st.legend.background);
        cairo_fill_preserve(cr);
        cairo_set_line_width(cr, st.legend.edge_width);
        set_source(cr, st.legend.edge);
        cairo_stroke(cr);
    }
    for (const LegendCell& cell : g.cells) {
        const Rect h{r.x + cell.handle.x, r.y + cell.handle.y, cell.handle.w, cell.handle.h};
        for (std::size_t index : g.entries[cell.entry].artists) draw_handle(cr, a, index, h, st);
        TextEngine::draw(cr, cell.layout, r.x + cell.text.x, r.y + cell.text.y, st.text);
    }
}

}  // namespace quartic::plot::detail
