// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "plot/detail/annotation.hpp"
#include "plot/detail/clip.hpp"
#include "plot/detail/draw.hpp"
#include "plot/detail/layout.hpp"
#include "util/overloaded.hpp"
#include "plot/error.hpp"

namespace quartic::plot::detail {

void set_dash(cairo_t* cr, const std::vector<double>& dash, double width) {
    std::vector<double> scaled;
    for (double d : dash) scaled.push_back(d * width);
    cairo_set_dash(cr, scaled.data(), static_cast<int>(scaled.size()), 0);
}

void add_marker_path(cairo_t* cr, MarkerShape shape, double x, double y, double d) {
    const double r = d / 2;
    cairo_new_sub_path(cr);
    switch (shape) {
    case MarkerShape::circle:
    case MarkerShape::ring: cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi); break;
    case MarkerShape::square: cairo_rectangle(cr, x - r, y - r, d, d); break;
    case MarkerShape::diamond:
        cairo_move_to(cr, x, y - r * 1.25);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + r * 1.25);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    }
}

void paint_markers(cairo_t* cr, MarkerShape shape, Color color, double ring_width) {
    set_source(cr, color);
    if (shape == MarkerShape::ring) {
        cairo_set_line_width(cr, ring_width);
        cairo_stroke(cr);
    } else {
        cairo_fill(cr);
    }
}

namespace {

std::vector<Point> to_figure(const PanelLayout& pl, const std::vector<double>& x,
                             const std::vector<double>& y) {
    std::vector<Point> pts(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) pts[i] = pl.to_figure(x[i], y[i]);
    return pts;
}

// A fifth of a device pixel (of a PNG; of 1/150 in in a PDF), in points: finer detail
// than this is not drawn.
double fine_detail(cairo_t* cr) {
    double dx = 1, dy = 0;
    cairo_user_to_device_distance(cr, &dx, &dy);
    return 0.2 / std::max(std::hypot(dx, dy), 150.0 / 72);
}

// Cairo's stroker slows down with the number of segments times the rows a path spans;
// an opaque solid line is stroked in pieces of this many segments, joined by round caps
// that cover the round joins exactly.
constexpr std::size_t stroke_chunk = 48;

void add_polyline(cairo_t* cr, const std::vector<Point>& p, std::size_t first, std::size_t last) {
    cairo_move_to(cr, p[first].x, p[first].y);
    for (std::size_t i = first + 1; i <= last; ++i) cairo_line_to(cr, p[i].x, p[i].y);
}

void draw_line(cairo_t* cr, const Line& l, Color c, const PanelLayout& pl, const Style& st) {
    const double w = l.width > 0 ? l.width : st.lines.width;
    const std::vector<Point> pts = to_figure(pl, l.x, l.y);
    const double tol = fine_detail(cr);
    const bool chunked = l.dash.empty() && l.alpha >= 1 && c.a >= 1;
    cairo_set_line_width(cr, w);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, l.dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    set_dash(cr, l.dash, w);
    set_source(cr, c, l.alpha);
    for (const auto& clipped : clip_polyline(pts, pl.box.inflated(4 * w))) {
        const std::vector<Point> piece = decimate(clipped, tol);
        if (!chunked) {
            add_polyline(cr, piece, 0, piece.size() - 1);
            continue;
        }
        for (std::size_t first = 0; first + 1 < piece.size(); first += stroke_chunk) {
            add_polyline(cr, piece, first, std::min(first + stroke_chunk, piece.size() - 1));
            cairo_stroke(cr);
        }
    }
    cairo_stroke(cr);
    set_dash(cr, {}, w);
}

void draw_markers(cairo_t* cr, const Markers& m, Color c, const PanelLayout& pl, const Style& st) {
    const double d = m.size > 0 ? m.size : st.lines.marker_size;
    const Rect keep = pl.box.inflated(0.01);  // a centre in the box: drawn whole
    for (std::size_t i = std::size_t(std::max(m.offset, 0)); i < m.x.size();
         i += std::size_t(m.every)) {
        const Point p = pl.to_figure(m.x[i], m.y[i]);
        if (std::isfinite(p.x) && std::isfinite(p.y) && keep.contains(p))
            add_marker_path(cr, m.shape, p.x, p.y, d);
    }
    paint_markers(cr, m.shape, with_alpha(c, c.a * m.alpha), st.lines.ring_width);
}

void fill_polygon(cairo_t* cr, const std::vector<Point>& polygon, const Rect& keep) {
    const std::vector<Point> p = decimate(clip_polygon(polygon, keep), fine_detail(cr));
    if (p.size() < 3) return;
    cairo_move_to(cr, p[0].x, p[0].y);
    for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, p[i].x, p[i].y);
    cairo_close_path(cr);
}

void draw_area(cairo_t* cr, const Area& a, Color c, const PanelLayout& pl, const Style& st) {
    const bool log_y = pl.y.scale == Scale::log;
    const double base = log_y && !(a.baseline > 0) ? pl.y.range.lo : a.baseline;
    auto lower = [&](std::size_t i) { return a.y2.empty() ? base : a.y2[i]; };
    auto usable = [&](std::size_t i) {
        const Point p = pl.to_figure(a.x[i], a.y[i]), q = pl.to_figure(a.x[i], lower(i));
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(q.y);
    };
    const Rect keep = pl.box.inflated(2);
    // One polygon per run of usable points: along y, back along the baseline.
    for (std::size_t i = 0; i < a.x.size();) {
        if (!usable(i)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < a.x.size() && usable(j)) ++j;
        std::vector<Point> poly;
        for (std::size_t k = i; k < j; ++k) poly.push_back(pl.to_figure(a.x[k], a.y[k]));
        for (std::size_t k = j; k-- > i;) poly.push_back(pl.to_figure(a.x[k], lower(k)));
        fill_polygon(cr, poly, keep);
        i = j;
    }
    set_source(cr, c, a.alpha >= 0 ? a.alpha : st.lines.area_alpha);
    cairo_fill(cr);
}

void draw_bars(cairo_t* cr, const Bars& b, Color c, const PanelLayout& pl) {
    const bool log_y = pl.y.scale == Scale::log;
    const double bottom = b.bottom.value_or(log_y ? pl.y.range.lo : 0.0);
    const Rect keep = pl.box.inflated(2);
    auto clampx = [&](double v) { return std::clamp(v, keep.x, keep.right()); };
    auto clampy = [&](double v) { return std::clamp(v, keep.y, keep.bottom()); };
    for (std::size_t i = 0; i < b.x.size(); ++i) {
        const Point p0 = pl.to_figure(b.x[i] - b.width / 2, bottom);
        const Point p1 = pl.to_figure(b.x[i] + b.width / 2, bottom + b.height[i]);
        if (!std::isfinite(p0.x) || !std::isfinite(p1.x) || !std::isfinite(p1.y)) continue;
        const double y0 = std::isfinite(p0.y) ? p0.y : pl.box.bottom();
        const double x_lo = clampx(std::min(p0.x, p1.x)), x_hi = clampx(std::max(p0.x, p1.x));
        const double y_lo = clampy(std::min(y0, p1.y)), y_hi = clampy(std::max(y0, p1.y));
        if (x_hi > x_lo && y_hi > y_lo) cairo_rectangle(cr, x_lo, y_lo, x_hi - x_lo, y_hi - y_lo);
    }
    set_source(cr, c, b.alpha);
    if (b.edge) {
        cairo_fill_preserve(cr);
        cairo_set_line_width(cr, 0.5);
        set_source(cr, *b.edge);
        cairo_stroke(cr);
    } else {
        cairo_fill(cr);
    }
}

void draw_text(cairo_t* cr, const Text& t, const PanelLayout& pl, const Style& st,
               TextEngine& text) {
    if (t.markup.empty()) return;
    PangoLayout* layout =
        text.layout({t.markup, st.font.family, t.size > 0 ? t.size : st.font.annotation});
    const auto placed = place_annotation(t, pl, TextEngine::size_of(layout));
    if (!placed) return;
    cairo_save(cr);
    cairo_translate(cr, placed->anchor.x, placed->anchor.y);
    cairo_rotate(cr, -t.rotation * std::numbers::pi / 180);
    TextEngine::draw(cr, layout, placed->dx, placed->dy, t.color.value_or(st.text));
    cairo_restore(cr);
}

bool raster_target(cairo_t* cr) {
    return cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE;
}

// The box on whole device pixels of a raster target (as clip_to_box clips it).
Rect device_aligned(cairo_t* cr, const Rect& box) {
    if (!raster_target(cr)) return box;
    double x0 = box.x, y0 = box.y, x1 = box.right(), y1 = box.bottom();
    cairo_user_to_device(cr, &x0, &y0);
    cairo_user_to_device(cr, &x1, &y1);
    x0 = std::round(x0), y0 = std::round(y0), x1 = std::round(x1), y1 = std::round(y1);
    cairo_device_to_user(cr, &x0, &y0);
    cairo_device_to_user(cr, &x1, &y1);
    return {x0, y0, x1 - x0, y1 - y0};
}

// The raster scaled into `dest`; `pad` extends its edge pixels (else nothing lies beyond).
void draw_raster(cairo_t* cr, const Raster& r, const Rect& dest, bool smooth, bool pad = true) {
    cairo_surface_t* surface = cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(r.pixels.data())),
        CAIRO_FORMAT_ARGB32, r.width, r.height, r.stride());
    cairo_save(cr);
    cairo_translate(cr, dest.x, dest.y);
    cairo_scale(cr, dest.w / r.width, dest.h / r.height);
    cairo_set_source_surface(cr, surface, 0, 0);
    cairo_pattern_t* pattern = cairo_get_source(cr);
    cairo_pattern_set_filter(pattern, smooth ? CAIRO_FILTER_GOOD : CAIRO_FILTER_NEAREST);
    cairo_pattern_set_extend(pattern, pad ? CAIRO_EXTEND_PAD : CAIRO_EXTEND_NONE);
    cairo_rectangle(cr, 0, 0, r.width, r.height);
    cairo_fill(cr);
    cairo_restore(cr);
    cairo_surface_destroy(surface);
}

void draw_image(cairo_t* cr, const RasterImage& im, const PanelLayout& pl) {
    Rect dest = device_aligned(cr, pl.box);
    if (im.extent) {
        const auto& e = *im.extent;
        const Point a = pl.to_figure(e[0], e[3]), b = pl.to_figure(e[1], e[2]);
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) ||
            !std::isfinite(b.y))
            return;
        dest = {std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y)};
    }
    if (dest.empty()) return;
    draw_raster(cr, im.image, dest, im.smooth);
}

// Asks for the box in pixels at image_scale pixels a point and draws the answer into it:
// on a raster target onto the box's device pixels, 1:1; in a PDF without padding, which
// would make Cairo embed a padded copy a few pixels larger than the box.
void draw_image_source(cairo_t* cr, const ImageSource& src, const PanelLayout& pl,
                       double image_scale) {
    const PixelBox px = pixels_of(pl.box, image_scale);
    if (px.width < 1 || px.height < 1) return;
    const Raster r = src.render(px.width, px.height);
    if (r.width != px.width || r.height != px.height ||
        r.pixels.size() != std::size_t(r.width) * r.height)
        throw Error(fmt::format(
            "plot::render: an image source asked for {}x{} pixels returned {}x{} ({} pixels)",
            px.width, px.height, r.width, r.height, r.pixels.size()));
    const bool raster = raster_target(cr);
    draw_raster(cr, r, raster ? device_aligned(cr, pl.box) : pl.box, src.smooth, raster);
}

void clip_to(cairo_t* cr, const Rect& r) {
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_clip(cr);
}

}  // namespace

void clip_to_box(cairo_t* cr, const Rect& box) {
    // On pixels, a clip on whole device pixels is a region Cairo composites quickly (any
    // other rectangle becomes a mask), and box-filling images land on it 1:1.
    clip_to(cr, device_aligned(cr, box));
}

void draw_artists(cairo_t* cr, const Axes& a, const PanelLayout& pl, const Style& st,
                  TextEngine& text, double image_scale) {
    cairo_save(cr);
    clip_to_box(cr, pl.box);
    for (std::size_t i = 0; i < a.artists.size(); ++i) {
        const auto color = [&] { return artist_color(a, i, st); };
        std::visit(util::overloaded{
                       [&](const Line& l) { draw_line(cr, l, color(), pl, st); },
                       [&](const Markers& m) {
                           // Markers centred in the box are drawn whole, also on its edge.
                           cairo_save(cr);
                           cairo_reset_clip(cr);
                           const double d = m.size > 0 ? m.size : st.lines.marker_size;
                           clip_to_box(cr, pl.box.inflated(d / 2 + st.lines.ring_width));
                           draw_markers(cr, m, color(), pl, st);
                           cairo_restore(cr);
                       },
                       [&](const Area& ar) { draw_area(cr, ar, color(), pl, st); },
                       [&](const Bars& b) { draw_bars(cr, b, color(), pl); },
                       [&](const Text& t) {
                           // Text is not clipped: annotations may sit on the frame.
                           cairo_save(cr);
                           cairo_reset_clip(cr);
                           draw_text(cr, t, pl, st, text);
                           cairo_restore(cr);
                       },
                       [&](const RasterImage& im) { draw_image(cr, im, pl); },
                       [&](const ImageSource& src) { draw_image_source(cr, src, pl, image_scale); },
                   },
                   a.artists[i]);
    }
    cairo_restore(cr);
}

}  // namespace quartic::plot::detail
