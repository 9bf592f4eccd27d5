// SPDX-License-Identifier: BSD-3-Clause
#include "plot/layout.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "plot/detail/clip.hpp"
#include "plot/detail/layout.hpp"
#include "plot/detail/legend.hpp"
#include "util/overloaded.hpp"
#include "plot/error.hpp"
#include "plot/ticks.hpp"

namespace quartic::plot {

double AxisLayout::fraction(double v) const {
    if (scale == Scale::log) {
        if (!(v > 0)) return std::numeric_limits<double>::quiet_NaN();
        return (std::log10(v) - std::log10(range.lo)) /
               (std::log10(range.hi) - std::log10(range.lo));
    }
    return (v - range.lo) / (range.hi - range.lo);
}

Point PanelLayout::to_figure(double xv, double yv) const {
    return {box.x + x.fraction(xv) * box.w, box.y + (1 - y.fraction(yv)) * box.h};
}

PixelBox pixel_box(const FigureLayout& layout, std::size_t panel) {
    return detail::pixels_of(layout.panels.at(panel).box, layout.scale);
}

PixelBox pixel_box(const FigureLayout& layout, std::size_t panel, double dpi) {
    return detail::pixels_of(layout.panels.at(panel).box, dpi / 72);
}

Rect fit_aspect(const Rect& cell, double aspect) {
    if (cell.w > cell.h * aspect) {
        const double w = cell.h * aspect;
        return {cell.x + (cell.w - w) / 2, cell.y, w, cell.h};
    }
    const double h = cell.w / aspect;
    return {cell.x, cell.y + (cell.h - h) / 2, cell.w, h};
}

FigureLayout compute_layout(const Figure& fig) {
    const double scale = fig.dpi / 72;
    return detail::layout_figure(fig, detail::TextEngine::kept(scale), scale);
}

namespace detail {

PixelBox pixels_of(const Rect& b, double s) {
    const int x0 = int(std::lround(b.x * s)), y0 = int(std::lround(b.y * s));
    const int x1 = int(std::lround(b.right() * s)), y1 = int(std::lround(b.bottom() * s));
    return {x0, y0, x1 - x0, y1 - y0};
}

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------- data ranges

struct AxisData {
    Extent extent;
    std::vector<double> sticky;
    void include(const std::vector<double>& v, Scale s) {
        for (double x : v) extent.include(x, s);
    }
    void stick(double v, Scale s) {
        extent.include(v, s);
        if (s == Scale::linear || v > 0) sticky.push_back(v);
    }
    void merge(const AxisData& o) {
        extent.include(o.extent);
        sticky.insert(sticky.end(), o.sticky.begin(), o.sticky.end());
    }
};

struct PanelData {
    AxisData x, y;
};

void include_bars(PanelData& d, const Bars& b, Scale xs, Scale ys) {
    for (std::size_t i = 0; i < b.x.size(); ++i) {
        d.x.extent.include(b.x[i] - b.width / 2, xs);
        d.x.extent.include(b.x[i] + b.width / 2, xs);
        const double bottom = b.bottom.value_or(0);
        if (ys == Scale::linear || b.bottom) d.y.stick(bottom, ys);
        d.y.extent.include(bottom + b.height[i], ys);
    }
}

PanelData data_of(const Axes& a) {
    PanelData d;
    const Scale xs = a.x.scale, ys = a.y.scale;
    for (const Artist& art : a.artists)
        std::visit(util::overloaded{
                       [&](const Line& l) {
                           d.x.include(l.x, xs);
                           d.y.include(l.y, ys);
                       },
                       [&](const Markers& m) {
                           d.x.include(m.x, xs);
                           d.y.include(m.y, ys);
                       },
                       [&](const Area& r) {
                           d.x.include(r.x, xs);
                           d.y.include(r.y, ys);
                           if (r.y2.empty())
                               d.y.stick(r.baseline, ys);
                           else
                               d.y.include(r.y2, ys);
                       },
                       [&](const Bars& b) { include_bars(d, b, xs, ys); },
                       [](const Text&) {},  // annotations do not widen the range
                       [&](const RasterImage& im) {
                           if (!im.extent) return;  // fills the box, whatever the range
                           const auto& e = *im.extent;
                           d.x.stick(e[0], xs);
                           d.x.stick(e[1], xs);
                           d.y.stick(e[2], ys);
                           d.y.stick(e[3], ys);
                       },
                       [](const ImageSource&) {},  // fills the box
                   },
                   art);
    for (const RefLine& ref : a.ref_lines) {
        if (ref.orientation == Orientation::horizontal)
            d.y.extent.include(ref.value, ys);
        else
            d.x.extent.include(ref.value, xs);
    }
    return d;
}

Range resolve_range(const Axis& axis, const AxisData& data, double style_margin) {
    const Scale s = axis.scale;
    Extent e = data.extent;
    if (axis.min) e.include(*axis.min, s);
    if (axis.max) e.include(*axis.max, s);
    Range r = auto_range(e, s, axis.margin >= 0 ? axis.margin : style_margin, data.sticky);
    if (axis.min) r.lo = *axis.min;
    if (axis.max) r.hi = *axis.max;
    if (!(r.lo < r.hi)) {  // one end fixed beyond all the data
        const double width = s == Scale::log ? 0 : std::max(1.0, std::abs(axis.min ? r.lo : r.hi));
        if (axis.min)
            r.hi = s == Scale::log ? r.lo * 10 : r.lo + width;
        else
            r.lo = s == Scale::log ? r.hi / 10 : r.hi - width;
    }
    return r;
}

struct Resolved {
    Range x, y;
    Scale xs = Scale::linear, ys = Scale::linear;
};

// The axis that speaks for a shared group: the first one with a fixed end, else the first.
const Axis& group_axis(const std::vector<const Axis*>& axes) {
    for (const Axis* a : axes)
        if (a->min || a->max) return *a;
    return *axes.front();
}

std::vector<Resolved> resolve_ranges(const Figure& fig) {
    const std::size_t n = fig.panels.size();
    std::vector<PanelData> data(n);
    for (std::size_t p = 0; p < n; ++p) data[p] = data_of(fig.panels[p]);
    std::vector<Resolved> out(n);
    const double margin = fig.style.axes.margin;
    for (std::size_t p = 0; p < n; ++p) {
        const int row = int(p) / fig.cols, col = int(p) % fig.cols;
        AxisData xd = data[p].x, yd = data[p].y;
        std::vector<const Axis*> xs{&fig.panels[p].x}, ys{&fig.panels[p].y};
        for (std::size_t q = 0; q < n; ++q) {
            if (q == p || !fig.panels[q].visible) continue;
            if (fig.share_x && int(q) % fig.cols == col) {
                xd.merge(data[q].x);
                xs.push_back(&fig.panels[q].x);
            }
            if (fig.share_y && int(q) / fig.cols == row) {
                yd.merge(data[q].y);
                ys.push_back(&fig.panels[q].y);
            }
        }
        // Group members in grid order so that every member picks the same speaker.
        auto by_address = [](const Axis* a, const Axis* b) { return a < b; };
        std::sort(xs.begin(), xs.end(), by_address);
        std::sort(ys.begin(), ys.end(), by_address);
        const Axis& xa = group_axis(xs);
        const Axis& ya = group_axis(ys);
        out[p] = {resolve_range(xa, xd, margin), resolve_range(ya, yd, margin), xa.scale, ya.scale};
    }
    return out;
}

// ---------------------------------------------------------------- ticks

struct TickSet {
    std::vector<double> major, minor;
    std::vector<std::string> labels;
    std::vector<TextSize> sizes;
};

bool inside(double v, Range r) {
    const double tol = 1e-9 * (r.hi - r.lo);
    return v >= r.lo - tol && v <= r.hi + tol;
}

double smallest_gap(const std::vector<double>& v) {
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < v.size(); ++i) gap = std::min(gap, std::abs(v[i] - v[i - 1]));
    if (!std::isfinite(gap)) gap = v.empty() ? 1 : std::abs(v.front());
    return gap > 0 ? gap : 1;
}

std::vector<double> auto_major(Range r, Scale s, int max_ticks) {
    return s == Scale::log ? log_ticks(r.lo, r.hi, max_ticks) : linear_ticks(r.lo, r.hi, max_ticks);
}

std::vector<double> filtered(const std::vector<double>& v, Range r) {
    std::vector<double> out;
    for (double x : v)
        if (inside(x, r)) out.push_back(x);
    return out;
}

void label_ticks(TickSet& t, Scale s, const Style& st, TextEngine& text) {
    const double step = smallest_gap(t.major);
    t.sizes.clear();
    if (s == Scale::log) {
        t.labels.clear();
        for (double v : t.major) t.labels.push_back(format_log_tick(v, st.font.tick));
    } else {
        t.labels = format_linear_ticks(t.major, step, st.font.tick);
    }
    for (const auto& l : t.labels)
        t.sizes.push_back(text.measure({l, st.font.family, st.font.tick}));
}

// Neighbouring labels need a gap of `gap` points along an axis of `length` points.
bool crowded(const TickSet& t, const AxisLayout& geom, double length, bool horizontal, double gap) {
    for (std::size_t i = 1; i < t.major.size(); ++i) {
        const double d =
            std::abs(geom.fraction(t.major[i]) - geom.fraction(t.major[i - 1])) * length;
        const double need = horizontal ? (t.sizes[i].width + t.sizes[i - 1].width) / 2
                                       : (t.sizes[i].height + t.sizes[i - 1].height) / 2;
        if (d < need + gap) return true;
    }
    return false;
}

TickSet make_ticks(const Axis& axis, Range r, Scale s, double length, bool horizontal,
                   const Style& st, TextEngine& text) {
    TickSet t;
    const double font = st.font.tick;
    AxisLayout geom;
    geom.scale = s;
    geom.range = r;
    if (!axis.ticks.empty()) {
        for (std::size_t i = 0; i < axis.ticks.size(); ++i) {
            if (!inside(axis.ticks[i], r)) continue;
            t.major.push_back(axis.ticks[i]);
            if (!axis.tick_labels.empty()) t.labels.push_back(axis.tick_labels[i]);
        }
        if (axis.tick_labels.empty())
            label_ticks(t, s, st, text);
        else
            for (const auto& l : t.labels)
                t.sizes.push_back(text.measure({l, st.font.family, font}));
    } else {
        // About one tick per 4 em across and 2.5 em up (labels are wider than tall).
        const double per_tick = horizontal ? 4.0 * font : 2.5 * font;
        int max_ticks = std::clamp(int(length / per_tick) + 1, 3, 7);
        for (;; --max_ticks) {
            t.major = filtered(auto_major(r, s, max_ticks), r);
            label_ticks(t, s, st, text);
            if (max_ticks <= 2 ||
                !crowded(t, geom, length, horizontal, horizontal ? 0.8 * font : 0.25 * font))
                break;
        }
    }
    if (s == Scale::log)
        t.minor = log_minor_ticks(r.lo, r.hi, t.major);
    else if (axis.minor_ticks && axis.ticks.empty() && t.major.size() >= 2)
        t.minor = linear_minor_ticks(r.lo, r.hi, nice_step(r.lo, r.hi, int(t.major.size())));
    return t;
}

// ---------------------------------------------------------------- decorations

struct Shown {
    bool x_tick_labels = true, y_tick_labels = true, x_label = true, y_label = true;
};

Shown shown_parts(const Figure& fig, std::size_t p) {
    const Axes& a = fig.panels[p];
    const int row = int(p) / fig.cols, col = int(p) % fig.cols;
    // With shared axes, only the outer panels label them (matplotlib's label_outer).
    auto lowest_visible_in_column = [&] {
        for (int r = fig.rows - 1; r >= 0; --r)
            if (fig.panels[std::size_t(r) * fig.cols + col].visible) return r;
        return row;
    };
    auto leftmost_visible_in_row = [&] {
        for (int c = 0; c < fig.cols; ++c)
            if (fig.panels[std::size_t(row) * fig.cols + c].visible) return c;
        return col;
    };
    const bool outer_x = !fig.share_x || row == lowest_visible_in_column();
    const bool outer_y = !fig.share_y || col == leftmost_visible_in_row();
    Shown s;
    s.x_tick_labels = a.decorations && a.x.tick_labels_shown && outer_x;
    s.y_tick_labels = a.decorations && a.y.tick_labels_shown && outer_y;
    s.x_label = !a.x.label.empty() && outer_x;
    s.y_label = !a.y.label.empty() && outer_y;
    return s;
}

// Space each panel needs around its box, split into parts that neighbours align.
struct Decor {
    double top = 0;  // title
    double bottom_ticks = 0, bottom_label = 0;
    double left_ticks = 0, left_label = 0;
    double right = 0;  // outside legend
    // Tick labels sticking out past the box ends.
    double over_left = 0, over_right = 0, over_top = 0, over_bottom = 0;
    TextSize title, x_label, y_label;
    double title_wrap = -1, x_label_wrap = -1, y_label_wrap = -1;
    int legend_columns = 1;
    LegendGeometry legend;
};

struct PanelWork {
    Resolved range;
    Shown shown;
    TickSet xt, yt;
    Decor decor;
};

double tick_out(const Axes& a, const Style& st) {
    return a.decorations && st.axes.tick_direction == TickDirection::out ? st.axes.tick_major : 0;
}

AxisLayout axis_geometry(Range r, Scale s) {
    AxisLayout g;
    g.range = r;
    g.scale = s;
    return g;
}

// Tick labels centred on their ticks along an axis of `length` points: their extent
// across the axis, and how far they stick out before its start (left, top) and past its
// end (right, bottom).
struct LabelSpan {
    double thickness = 0, before = 0, after = 0;
};

LabelSpan label_span(const TickSet& t, const AxisLayout& g, double length, bool horizontal) {
    LabelSpan span;
    for (std::size_t i = 0; i < t.major.size(); ++i) {
        const double along = horizontal ? t.sizes[i].width : t.sizes[i].height;
        const double across = horizontal ? t.sizes[i].height : t.sizes[i].width;
        const double f = g.fraction(t.major[i]);
        const double pos = (horizontal ? f : 1 - f) * length;
        span.thickness = std::max(span.thickness, across);
        span.before = std::max(span.before, along / 2 - pos);
        span.after = std::max(span.after, pos + along / 2 - length);
    }
    return span;
}

Decor decorations(const Figure& fig, std::size_t p, PanelWork& w, Rect box, TextEngine& text) {
    const Axes& a = fig.panels[p];
    const Style& st = fig.style;
    const double out = tick_out(a, st);
    Decor d;
    if (!a.title.empty()) {
        d.title_wrap = box.w;
        d.title = text.measure({a.title, st.font.family, st.font.title, box.w, TextAlign::center});
        d.top = st.axes.title_pad + d.title.height;
    }
    d.bottom_ticks = out;
    if (w.shown.x_tick_labels && !w.xt.major.empty()) {
        const LabelSpan span = label_span(w.xt, axis_geometry(w.range.x, w.range.xs), box.w, true);
        d.bottom_ticks += st.axes.tick_pad + span.thickness;
        d.over_left = span.before;
        d.over_right = span.after;
    }
    if (w.shown.x_label) {
        d.x_label_wrap = box.w;
        d.x_label =
            text.measure({a.x.label, st.font.family, st.font.label, box.w, TextAlign::center});
        d.bottom_label = st.axes.label_pad + d.x_label.height;
    }
    d.left_ticks = out;
    if (w.shown.y_tick_labels && !w.yt.major.empty()) {
        const LabelSpan span = label_span(w.yt, axis_geometry(w.range.y, w.range.ys), box.h, false);
        d.left_ticks += st.axes.tick_pad + span.thickness;
        d.over_top = span.before;
        d.over_bottom = span.after;
    }
    if (w.shown.y_label) {
        d.y_label_wrap = box.h;
        d.y_label =
            text.measure({a.y.label, st.font.family, st.font.label, box.h, TextAlign::center});
        d.left_label = st.axes.label_pad + d.y_label.height;
    }
    // A legend inside the box loses columns until it fits across it.
    for (int columns = a.legend.columns;; --columns) {
        d.legend = legend_geometry(a, st, text, columns);
        d.legend_columns = columns;
        const bool inside_box = a.legend.position != LegendPos::outside_right;
        if (columns <= 1 || !inside_box || d.legend.width <= box.w - 2 * st.legend.inset) break;
    }
    if (!d.legend.empty() && a.legend.position == LegendPos::outside_right)
        d.right = st.legend.inset + d.legend.width;
    return d;
}

// ---------------------------------------------------------------- the grid

struct Bands {
    std::vector<double> left_ticks, left_label, left, right;      // per column
    std::vector<double> top, bottom_ticks, bottom_label, bottom;  // per row
};

Bands bands(const Figure& fig, const std::vector<PanelWork>& work) {
    Bands b;
    b.left_ticks.assign(fig.cols, 0);
    b.left_label.assign(fig.cols, 0);
    b.left.assign(fig.cols, 0);
    b.right.assign(fig.cols, 0);
    b.top.assign(fig.rows, 0);
    b.bottom_ticks.assign(fig.rows, 0);
    b.bottom_label.assign(fig.rows, 0);
    b.bottom.assign(fig.rows, 0);
    std::vector<double> over_left(fig.cols, 0), over_bottom(fig.rows, 0);
    for (std::size_t p = 0; p < work.size(); ++p) {
        if (!fig.panels[p].visible) continue;
        const int r = int(p) / fig.cols, c = int(p) % fig.cols;
        const Decor& d = work[p].decor;
        b.left_ticks[c] = std::max(b.left_ticks[c], d.left_ticks);
        b.left_label[c] = std::max(b.left_label[c], d.left_label);
        over_left[c] = std::max(over_left[c], d.over_left);
        b.right[c] = std::max({b.right[c], d.right, d.over_right});
        b.top[r] = std::max({b.top[r], d.top, d.over_top});
        b.bottom_ticks[r] = std::max(b.bottom_ticks[r], d.bottom_ticks);
        b.bottom_label[r] = std::max(b.bottom_label[r], d.bottom_label);
        over_bottom[r] = std::max(over_bottom[r], d.over_bottom);
    }
    for (int c = 0; c < fig.cols; ++c)
        b.left[c] = std::max(b.left_ticks[c] + b.left_label[c], over_left[c]);
    for (int r = 0; r < fig.rows; ++r)
        b.bottom[r] = std::max(b.bottom_ticks[r] + b.bottom_label[r], over_bottom[r]);
    return b;
}

double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
}

constexpr double min_box = 12;  // points; boxes never shrink below this

std::vector<Rect> place_boxes(const Figure& fig, const Bands& b, double top, double bottom) {
    const LayoutStyle& ls = fig.style.layout;
    const double W = fig.width_in * 72, H = fig.height_in * 72;
    const double aw = std::max(
        min_box, (W - 2 * ls.outer_pad - sum(b.left) - sum(b.right) - (fig.cols - 1) * ls.wspace) /
                     fig.cols);
    const double ah = std::max(
        min_box,
        (H - top - bottom - sum(b.top) - sum(b.bottom) - (fig.rows - 1) * ls.hspace) / fig.rows);
    std::vector<double> xs(fig.cols), ys(fig.rows);
    double x = ls.outer_pad;
    for (int c = 0; c < fig.cols; ++c) {
        xs[c] = x + b.left[c];
        x = xs[c] + aw + b.right[c] + ls.wspace;
    }
    double y = top;
    for (int r = 0; r < fig.rows; ++r) {
        ys[r] = y + b.top[r];
        y = ys[r] + ah + b.bottom[r] + ls.hspace;
    }
    std::vector<Rect> boxes;
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
        const Rect cell{xs[int(p) % fig.cols], ys[int(p) / fig.cols], aw, ah};
        const std::optional<double>& aspect = fig.panels[p].box_aspect;
        boxes.push_back(aspect ? fit_aspect(cell, *aspect) : cell);
    }
    return boxes;
}

// ---------------------------------------------------------------- legend placement

// How much of the panel's content a candidate legend box would hide (matplotlib's
// "best": count vertices and segments under it).
double legend_badness(const Axes& a, const PanelLayout& pl, const Rect& r) {
    double bad = 0;
    auto polyline = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
        Point prev{nan, nan};
        for (std::size_t i = 0; i < xs.size(); ++i) {
            Point p = pl.to_figure(xs[i], ys[i]);
            if (r.contains(p)) bad += 1;
            Point a0 = prev, b0 = p;
            if (std::isfinite(prev.x) && std::isfinite(p.x) && clip_segment(a0, b0, r)) bad += 1;
            prev = p;
        }
    };
    auto area = [&](const Area& ar) {
        polyline(ar.x, ar.y);
        // Hiding the fill is half as bad as hiding a vertex: sample ~100 verticals.
        const std::size_t stride = std::max<std::size_t>(1, ar.x.size() / 100);
        for (std::size_t i = 0; i < ar.x.size(); i += stride) {
            const double lower = ar.y2.empty() ? ar.baseline : ar.y2[i];
            Point top = pl.to_figure(ar.x[i], ar.y[i]), bottom = pl.to_figure(ar.x[i], lower);
            if (!std::isfinite(bottom.y)) bottom.y = pl.box.bottom();
            if (std::isfinite(top.x) && std::isfinite(top.y) && clip_segment(top, bottom, r))
                bad += 0.5;
        }
    };
    auto bars = [&](const Bars& b) {
        for (std::size_t i = 0; i < b.x.size(); ++i) {
            const Point p0 =
                pl.to_figure(b.x[i] - b.width / 2, b.bottom.value_or(pl.y.range.lo) + b.height[i]);
            const Point p1 = pl.to_figure(b.x[i] + b.width / 2, b.bottom.value_or(pl.y.range.lo));
            const Rect bar{p0.x, std::min(p0.y, p1.y), p1.x - p0.x, std::abs(p1.y - p0.y)};
            bad += bar.overlaps(r) ? 3 : 0;
        }
    };
    for (const Artist& art : a.artists)
        std::visit(util::overloaded{
                       [&](const Line& l) { polyline(l.x, l.y); },
                       [&](const Markers& m) {
                           for (std::size_t i = 0; i < m.x.size(); ++i)
                               bad += r.contains(pl.to_figure(m.x[i], m.y[i]));
                       },
                       area,
                       bars,
                       [](const Text&) {},         // a legend may cover annotations
                       [](const RasterImage&) {},  // and images
                       [](const ImageSource&) {},
                   },
                   art);
    return bad;
}

Rect legend_at(LegendPos pos, const Rect& box, double w, double h, double inset) {
    const double left = box.x + inset, right = box.right() - inset - w,
                 cx = box.x + (box.w - w) / 2;
    const double top = box.y + inset, bottom = box.bottom() - inset - h,
                 cy = box.y + (box.h - h) / 2;
    switch (pos) {
    case LegendPos::upper_left: return {left, top, w, h};
    case LegendPos::lower_left: return {left, bottom, w, h};
    case LegendPos::lower_right: return {right, bottom, w, h};
    case LegendPos::center_left: return {left, cy, w, h};
    case LegendPos::center_right: return {right, cy, w, h};
    case LegendPos::lower_center: return {cx, bottom, w, h};
    case LegendPos::upper_center: return {cx, top, w, h};
    case LegendPos::center: return {cx, cy, w, h};
    case LegendPos::outside_right: return {box.right() + inset, box.y, w, h};
    case LegendPos::upper_right:
    case LegendPos::best: break;
    }
    return {right, top, w, h};
}

Rect place_legend(const Axes& a, const PanelLayout& pl, const LegendGeometry& g, const Style& st) {
    if (a.legend.position != LegendPos::best)
        return legend_at(a.legend.position, pl.box, g.width, g.height, st.legend.inset);
    static constexpr LegendPos order[] = {
        LegendPos::upper_right,  LegendPos::upper_left,   LegendPos::lower_left,
        LegendPos::lower_right,  LegendPos::center_right, LegendPos::center_left,
        LegendPos::lower_center, LegendPos::upper_center, LegendPos::center};
    Rect best;
    double least = std::numeric_limits<double>::infinity();
    for (LegendPos pos : order) {
        const Rect r = legend_at(pos, pl.box, g.width, g.height, st.legend.inset);
        const double bad = legend_badness(a, pl, r.inflated(3));
        if (bad < least) {
            least = bad;
            best = r;
        }
    }
    return best;
}

// ---------------------------------------------------------------- assembly

Rect bounding(const Rect& a, const Rect& b) {
    if (b.empty()) return a;
    if (a.empty()) return b;
    const double x = std::min(a.x, b.x), y = std::min(a.y, b.y);
    return {x, y, std::max(a.right(), b.right()) - x, std::max(a.bottom(), b.bottom()) - y};
}

AxisLayout finish_axis(const TickSet& t, Range r, Scale s, bool labels, bool label) {
    AxisLayout ax = axis_geometry(r, s);
    ax.major = t.major;
    ax.minor = t.minor;
    ax.labels = t.labels;
    ax.tick_labels_shown = labels;
    ax.label_shown = label;
    return ax;
}

// The tick labels' boxes beside pl.box; returns the box grown over them.
Rect place_tick_labels(PanelLayout& pl, const PanelWork& w, double out, const Style& st) {
    const Rect& box = pl.box;
    Rect extent = box;
    if (pl.x.tick_labels_shown)
        for (std::size_t i = 0; i < pl.x.major.size(); ++i) {
            const TextSize& s = w.xt.sizes[i];
            const double cx = box.x + pl.x.fraction(pl.x.major[i]) * box.w;
            pl.x.label_boxes.push_back(
                {cx - s.width / 2, box.bottom() + out + st.axes.tick_pad, s.width, s.height});
            extent = bounding(extent, pl.x.label_boxes.back());
        }
    if (pl.y.tick_labels_shown)
        for (std::size_t i = 0; i < pl.y.major.size(); ++i) {
            const TextSize& s = w.yt.sizes[i];
            const double cy = box.y + (1 - pl.y.fraction(pl.y.major[i])) * box.h;
            pl.y.label_boxes.push_back(
                {box.x - out - st.axes.tick_pad - s.width, cy - s.height / 2, s.width, s.height});
            extent = bounding(extent, pl.y.label_boxes.back());
        }
    return extent;
}

// An inset: its box inside `outer` (the bounds in the parent's box), leaving room for
// its tick labels on the left and below; ticks made twice, the second time for the box
// that the first labels left.
PanelLayout inset_layout(const Inset& in, const Rect& parent, const Style& st, TextEngine& text) {
    const auto& b = in.bounds;
    const Rect outer{parent.x + b[0] * parent.w, parent.y + (1 - b[1] - b[3]) * parent.h,
                     b[2] * parent.w, b[3] * parent.h};
    const Axes& a = in.axes;
    const PanelData data = data_of(a);
    PanelWork w;
    w.range = {resolve_range(a.x, data.x, st.axes.margin),
               resolve_range(a.y, data.y, st.axes.margin), a.x.scale, a.y.scale};
    const double out = tick_out(a, st), pad = 0.3 * st.font.tick;
    Rect box = outer;
    for (int round = 0; round < 2; ++round) {
        w.xt = make_ticks(a.x, w.range.x, w.range.xs, box.w, true, st, text);
        w.yt = make_ticks(a.y, w.range.y, w.range.ys, box.h, false, st, text);
        double left = 0, below = 0, right = pad, top = pad;  // labels centred on end ticks
        for (const TextSize& s : w.yt.sizes) {
            left = std::max(left, s.width);
            top = std::max(top, s.height / 2);
        }
        for (const TextSize& s : w.xt.sizes) {
            below = std::max(below, s.height);
            right = std::max(right, s.width / 2);
        }
        const double l = out + st.axes.tick_pad + left, d = out + st.axes.tick_pad + below;
        box = {outer.x + l, outer.y + top, std::max(min_box, outer.w - l - right),
               std::max(min_box, outer.h - d - top)};
    }
    PanelLayout pl;
    pl.box = box;
    pl.x = finish_axis(w.xt, w.range.x, w.range.xs, a.decorations, false);
    pl.y = finish_axis(w.yt, w.range.y, w.range.ys, a.decorations, false);
    place_tick_labels(pl, w, out, st);
    pl.extent = outer;
    return pl;
}

PanelLayout finish_panel(const Figure& fig, std::size_t p, const PanelWork& w, Rect box,
                         const Bands& b, TextEngine& text) {
    const Axes& a = fig.panels[p];
    const Style& st = fig.style;
    const int r = int(p) / fig.cols, c = int(p) % fig.cols;
    const double out = tick_out(a, st);
    PanelLayout pl;
    pl.visible = a.visible;
    pl.box = box;
    pl.x = finish_axis(w.xt, w.range.x, w.range.xs, w.shown.x_tick_labels, w.shown.x_label);
    pl.y = finish_axis(w.yt, w.range.y, w.range.ys, w.shown.y_tick_labels, w.shown.y_label);
    if (!a.visible) return pl;
    Rect extent = place_tick_labels(pl, w, out, st);
    const Decor& d = w.decor;
    pl.title_wrap = d.title_wrap;
    pl.x_label_wrap = d.x_label_wrap;
    pl.y_label_wrap = d.y_label_wrap;
    pl.legend_columns = d.legend_columns;
    if (!a.title.empty())
        pl.title = {box.x + (box.w - d.title.width) / 2, box.y - st.axes.title_pad - d.title.height,
                    d.title.width, d.title.height};
    if (pl.x.label_shown)
        pl.x_label = {box.x + (box.w - d.x_label.width) / 2,
                      box.bottom() + b.bottom_ticks[r] + st.axes.label_pad, d.x_label.width,
                      d.x_label.height};
    if (pl.y.label_shown)
        pl.y_label = {box.x - b.left_ticks[c] - st.axes.label_pad - d.y_label.height,
                      box.y + (box.h - d.y_label.width) / 2, d.y_label.height, d.y_label.width};
    if (!d.legend.empty()) pl.legend = place_legend(a, pl, d.legend, st);
    for (const Rect& e : {pl.title, pl.x_label, pl.y_label, pl.legend})
        extent = bounding(extent, e);
    pl.extent = extent;
    for (const Inset& in : a.insets) pl.insets.push_back(inset_layout(in, box, st, text));
    return pl;
}

}  // namespace

FigureLayout layout_figure(const Figure& fig, TextEngine& text, double scale) {
    validate(fig);
    const Style& st = fig.style;
    FigureLayout out;
    out.width = fig.width_in * 72;
    out.height = fig.height_in * 72;
    out.scale = scale;

    double top = st.layout.outer_pad;
    if (!fig.suptitle.empty()) {
        const double wrap = out.width - 2 * st.layout.outer_pad;
        const TextSize s =
            text.measure({fig.suptitle, st.font.family, st.font.suptitle, wrap, TextAlign::center});
        out.suptitle = {(out.width - s.width) / 2, st.layout.outer_pad, s.width, s.height};
        out.suptitle_wrap = wrap;
        top += s.height + st.layout.suptitle_pad;
    }

    double bottom = st.layout.outer_pad;
    if (!fig.caption.empty()) {
        const double wrap = out.width - 2 * st.layout.outer_pad;
        const TextSize s =
            text.measure({fig.caption, st.font.family, st.font.label, wrap, TextAlign::left});
        out.caption = {st.layout.outer_pad, out.height - st.layout.outer_pad - s.height, s.width,
                       s.height};
        out.caption_wrap = wrap;
        bottom += s.height + st.layout.suptitle_pad;
    }

    const std::vector<Resolved> ranges = resolve_ranges(fig);
    std::vector<PanelWork> work(fig.panels.size());
    for (std::size_t p = 0; p < work.size(); ++p) {
        work[p].range = ranges[p];
        work[p].shown = shown_parts(fig, p);
    }
    // Ticks depend on the box lengths and the boxes on the tick labels: start from boxes
    // with no decorations and settle in two more rounds.
    std::vector<Rect> boxes = place_boxes(fig, bands(fig, work), top, bottom);
    Bands b;
    for (int round = 0; round < 3; ++round) {
        for (std::size_t p = 0; p < work.size(); ++p) {
            PanelWork& w = work[p];
            const Axes& a = fig.panels[p];
            w.xt = make_ticks(a.x, w.range.x, w.range.xs, boxes[p].w, true, st, text);
            w.yt = make_ticks(a.y, w.range.y, w.range.ys, boxes[p].h, false, st, text);
            w.decor = decorations(fig, p, w, boxes[p], text);
        }
        b = bands(fig, work);
        boxes = place_boxes(fig, b, top, bottom);
    }
    for (std::size_t p = 0; p < work.size(); ++p)
        out.panels.push_back(finish_panel(fig, p, work[p], boxes[p], b, text));
    return out;
}

}  // namespace detail
}  // namespace quartic::plot
