// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <numbers>

#include "plot/detail/draw.hpp"
#include "plot/detail/legend.hpp"

namespace quartic::plot::detail {
namespace {

void stroke_line(cairo_t* cr, double x0, double y0, double x1, double y1) {
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
}

// Axis-parallel lines of a raster (frame, grid, ticks, reference lines) are moved by
// under half a pixel so that they cover whole pixels and stay crisp: lines an odd
// number of pixels wide centred on a pixel centre, even ones on a pixel edge. Vector
// output is left exactly where it is.
class Snap {
public:
    Snap(cairo_t* cr, double width) : cr_(cr) {
        raster_ = cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE;
        double dx = width, dy = 0;
        cairo_user_to_device_distance(cr, &dx, &dy);
        odd_ = std::max(1L, std::lround(std::hypot(dx, dy))) % 2 == 1;
    }
    double x(double v) const { return snap(v, true); }
    double y(double v) const { return snap(v, false); }

private:
    double snap(double v, bool is_x) const {
        if (!raster_) return v;
        double dx = is_x ? v : 0, dy = is_x ? 0 : v;
        cairo_user_to_device(cr_, &dx, &dy);
        double& d = is_x ? dx : dy;
        d = odd_ ? std::floor(d) + 0.5 : std::round(d);
        cairo_device_to_user(cr_, &dx, &dy);
        return is_x ? dx : dy;
    }
    cairo_t* cr_;
    bool raster_ = false;
    bool odd_ = true;
};

bool on_edge(double f) { return std::abs(f) < 1e-9 || std::abs(f - 1) < 1e-9; }

void draw_grid(cairo_t* cr, const Axes& a, const PanelLayout& pl, const Style& st) {
    if (!a.decorations || !a.grid.value_or(st.axes.grid)) return;
    const Rect& b = pl.box;
    const Snap snap(cr, st.axes.grid_width);
    for (double v : pl.x.major) {
        const double f = pl.x.fraction(v), x = snap.x(b.x + f * b.w);
        if (!on_edge(f)) stroke_line(cr, x, b.y, x, b.bottom());
    }
    for (double v : pl.y.major) {
        const double f = pl.y.fraction(v), y = snap.y(b.y + (1 - f) * b.h);
        if (!on_edge(f)) stroke_line(cr, b.x, y, b.right(), y);
    }
    cairo_set_line_width(cr, st.axes.grid_width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    set_source(cr, st.axes.grid_color);
    cairo_stroke(cr);
}

void draw_ref_lines(cairo_t* cr, const Axes& a, const PanelLayout& pl, const Style& st) {
    const Rect& b = pl.box;
    for (const RefLine& ref : a.ref_lines) {
        const bool horizontal = ref.orientation == Orientation::horizontal;
        const double f = horizontal ? pl.y.fraction(ref.value) : pl.x.fraction(ref.value);
        if (!std::isfinite(f) || f < 0 || f > 1) continue;
        const double w = ref.width > 0 ? ref.width : st.axes.ref_width;
        const Snap snap(cr, w);
        if (horizontal) {
            const double y = snap.y(b.y + (1 - f) * b.h);
            stroke_line(cr, b.x, y, b.right(), y);
        } else {
            const double x = snap.x(b.x + f * b.w);
            stroke_line(cr, x, b.y, x, b.bottom());
        }
        cairo_set_line_width(cr, w);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        set_dash(cr, ref.dash, w);
        set_source(cr, ref.color.value_or(st.axes.ref_color));
        cairo_stroke(cr);
        set_dash(cr, {}, w);
    }
}

void draw_ticks(cairo_t* cr, const PanelLayout& pl, const Style& st) {
    const Rect& b = pl.box;
    const double sign = st.axes.tick_direction == TickDirection::out ? 1 : -1;
    const Snap snap(cr, st.axes.tick_width);
    const Snap edge(cr, st.axes.edge_width);
    const double bottom = edge.y(b.bottom()), left = edge.x(b.x);
    auto ticks = [&](const std::vector<double>& values, double length) {
        for (double v : values) {
            const double fx = pl.x.fraction(v), x = snap.x(b.x + fx * b.w);
            if (std::isfinite(fx)) stroke_line(cr, x, bottom, x, bottom + sign * length);
        }
    };
    auto yticks = [&](const std::vector<double>& values, double length) {
        for (double v : values) {
            const double fy = pl.y.fraction(v), y = snap.y(b.y + (1 - fy) * b.h);
            if (std::isfinite(fy)) stroke_line(cr, left, y, left - sign * length, y);
        }
    };
    ticks(pl.x.major, st.axes.tick_major);
    yticks(pl.y.major, st.axes.tick_major);
    ticks(pl.x.minor, st.axes.tick_minor);
    yticks(pl.y.minor, st.axes.tick_minor);
    cairo_set_line_width(cr, st.axes.tick_width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    set_source(cr, st.axes.edge);
    cairo_stroke(cr);
}

void draw_tick_labels(cairo_t* cr, const AxisLayout& axis, const Style& st, TextEngine& text) {
    for (std::size_t i = 0; i < axis.label_boxes.size(); ++i) {
        PangoLayout* layout = text.layout({axis.labels[i], st.font.family, st.font.tick});
        TextEngine::draw(cr, layout, axis.label_boxes[i].x, axis.label_boxes[i].y, st.text);
    }
}

void draw_labels(cairo_t* cr, const Axes& a, const PanelLayout& pl, const Style& st,
                 TextEngine& text) {
    if (!pl.title.empty()) {
        PangoLayout* l =
            text.layout({a.title, st.font.family, st.font.title, pl.title_wrap, TextAlign::center});
        TextEngine::draw(cr, l, pl.title.x, pl.title.y, st.text);
    }
    if (!pl.x_label.empty()) {
        PangoLayout* l = text.layout(
            {a.x.label, st.font.family, st.font.label, pl.x_label_wrap, TextAlign::center});
        TextEngine::draw(cr, l, pl.x_label.x, pl.x_label.y, st.text);
    }
    if (!pl.y_label.empty()) {
        PangoLayout* l = text.layout(
            {a.y.label, st.font.family, st.font.label, pl.y_label_wrap, TextAlign::center});
        cairo_save(cr);
        cairo_translate(cr, pl.y_label.x, pl.y_label.bottom());
        cairo_rotate(cr, -std::numbers::pi / 2);
        TextEngine::draw(cr, l, 0, 0, st.text);
        cairo_restore(cr);
    }
}

}  // namespace

void draw_axes_under(cairo_t* cr, const Axes& a, const PanelLayout& pl, const Style& st) {
    cairo_rectangle(cr, pl.box.x, pl.box.y, pl.box.w, pl.box.h);
    set_source(cr, a.background.value_or(st.axes.background));
    cairo_fill(cr);
    draw_grid(cr, a, pl, st);
    cairo_save(cr);
    clip_to_box(cr, pl.box);
    draw_ref_lines(cr, a, pl, st);
    cairo_restore(cr);
}

void draw_axes_over(cairo_t* cr, const Axes& a, const PanelLayout& pl, const Style& st,
                    TextEngine& text) {
    if (a.decorations) {
        const Snap snap(cr, st.axes.edge_width);
        const double x0 = snap.x(pl.box.x), x1 = snap.x(pl.box.right());
        const double y0 = snap.y(pl.box.y), y1 = snap.y(pl.box.bottom());
        cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
        cairo_set_line_width(cr, st.axes.edge_width);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
        set_source(cr, st.axes.edge);
        cairo_stroke(cr);
        draw_ticks(cr, pl, st);
        draw_tick_labels(cr, pl.x, st, text);
        draw_tick_labels(cr, pl.y, st, text);
    }
    draw_labels(cr, a, pl, st, text);
}

void draw_figure(cairo_t* cr, const Figure& fig, const FigureLayout& layout, TextEngine& text) {
    const Style& st = fig.style;
    cairo_rectangle(cr, 0, 0, layout.width, layout.height);
    set_source(cr, st.background);
    cairo_fill(cr);
    if (!layout.suptitle.empty()) {
        PangoLayout* l = text.layout({fig.suptitle, st.font.family, st.font.suptitle,
                                      layout.suptitle_wrap, TextAlign::center});
        TextEngine::draw(cr, l, layout.suptitle.x, layout.suptitle.y, st.text);
    }
    if (!layout.caption.empty()) {
        PangoLayout* l = text.layout(
            {fig.caption, st.font.family, st.font.label, layout.caption_wrap, TextAlign::left});
        TextEngine::draw(cr, l, layout.caption.x, layout.caption.y, st.text);
    }
    const bool raster = cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE;
    const double image_scale = raster ? layout.scale : fig.print_dpi / 72;
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
        const Axes& a = fig.panels[p];
        const PanelLayout& pl = layout.panels[p];
        if (!a.visible) continue;
        draw_axes_under(cr, a, pl, st);
        draw_artists(cr, a, pl, st, text, image_scale);
        draw_axes_over(cr, a, pl, st, text);
        draw_legend(cr, a, pl, legend_geometry(a, st, text, pl.legend_columns), st);
        for (std::size_t i = 0; i < a.insets.size(); ++i) {
            const Axes& in = a.insets[i].axes;
            const PanelLayout& il = pl.insets[i];
            cairo_rectangle(cr, il.extent.x, il.extent.y, il.extent.w, il.extent.h);
            set_source(cr, in.background.value_or(st.axes.background));
            cairo_fill(cr);
            draw_axes_under(cr, in, il, st);
            draw_artists(cr, in, il, st, text, image_scale);
            draw_axes_over(cr, in, il, st, text);
        }
    }
}

}  // namespace quartic::plot::detail
