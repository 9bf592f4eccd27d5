// SPDX-License-Identifier: BSD-3-Clause
#include "plot/layout_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "plot/detail/annotation.hpp"
#include "plot/detail/clip.hpp"
#include "plot/detail/text.hpp"
#include "plot/markup.hpp"
#include "util/overloaded.hpp"

namespace quartic::plot {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

constexpr std::array<std::string_view, 4> rule_names{"overlap", "on_data", "off_canvas", "sparse"};

// A text of the laid-out figure: its box, its plain text, the panel it belongs to, and
// whether the data of that panel may run under it (titles and tick labels sit outside
// the axes box, so only annotations and legends can cover data).
struct Item {
    Rect box;
    std::string text;
    int panel = -1;
    bool over_data = false;
    int group = -1;       // tick labels of one axis: the layout spaces them itself
    bool opaque = false;  // a framed legend or an inset: hides the reference lines under it
};

void add(std::vector<Item>& items, const Rect& box, std::string_view markup, int panel,
         bool over_data = false, int group = -1) {
    if (box.empty()) return;
    items.push_back({box, plain_text(markup), panel, over_data, group});
}

void add_axis(std::vector<Item>& items, const AxisLayout& axis, int panel, int group) {
    for (std::size_t i = 0; i < axis.label_boxes.size() && i < axis.labels.size(); ++i)
        add(items, axis.label_boxes[i], axis.labels[i], panel, false, group);
}

void add_annotations(std::vector<Item>& items, const Axes& ax, const PanelLayout& pl,
                     const Style& st, detail::TextEngine& text, int panel) {
    for (const Artist& art : ax.artists) {
        const Text* t = std::get_if<Text>(&art);
        if (!t || t->markup.empty()) continue;
        const detail::TextSize size =
            text.measure({t->markup, st.font.family, t->size > 0 ? t->size : st.font.annotation});
        if (const auto placed = detail::place_annotation(*t, pl, size))
            add(items, detail::annotation_box(*placed, t->rotation), t->markup, panel, true);
    }
}

std::vector<Item> texts_of(const Figure& fig, const FigureLayout& layout) {
    std::vector<Item> items;
    detail::TextEngine& text = detail::TextEngine::kept(layout.scale);
    add(items, layout.suptitle, fig.suptitle, -1);
    add(items, layout.caption, fig.caption, -1);
    for (std::size_t p = 0; p < fig.panels.size() && p < layout.panels.size(); ++p) {
        const Axes& ax = fig.panels[p];
        const PanelLayout& pl = layout.panels[p];
        if (!pl.visible) continue;
        const int i = static_cast<int>(p);
        add(items, pl.title, ax.title, i);
        add(items, pl.x_label, ax.x.label, i);
        add(items, pl.y_label, ax.y.label, i);
        if (ax.decorations) {
            add_axis(items, pl.x, i, 2 * i);
            add_axis(items, pl.y, i, 2 * i + 1);
        }
        if (!pl.legend.empty()) items.push_back({pl.legend, "legend", i, true, -1, true});
        // An inset is painted over its panel: an opaque box, like a framed legend.
        for (std::size_t k = 0; k < pl.insets.size() && k < ax.insets.size(); ++k)
            items.push_back({pl.insets[k].extent, "inset", i, true, -1, true});
        add_annotations(items, ax, pl, fig.style, text, i);
    }
    return items;
}

// True when the segment a-b runs into `box` shrunk by `margin` (so a line that only
// grazes a text's edge passes).
bool crosses(Point a, Point b, const Rect& box, double margin) {
    const Rect inner = box.inflated(-margin);
    if (inner.empty()) return false;
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y) &&
           detail::clip_segment(a, b, inner);
}

bool polyline_crosses(const std::vector<double>& xs, const std::vector<double>& ys,
                      const PanelLayout& pl, const Rect& box, double margin) {
    Point prev{nan, nan};
    for (std::size_t k = 0; k < xs.size() && k < ys.size(); ++k) {
        Point p = pl.to_figure(xs[k], ys[k]), a = prev, b = p;
        // Only what is drawn: the part of the segment inside the axes box.
        if (std::isfinite(a.x) && std::isfinite(p.x) && detail::clip_segment(a, b, pl.box) &&
            crosses(a, b, box, margin))
            return true;
        prev = p;
    }
    return false;
}

bool markers_cross(const Markers& m, const PanelLayout& pl, const Style& st, const Rect& box,
                   double margin) {
    const double r = (m.size > 0 ? m.size : st.lines.marker_size) / 2;
    const Rect hit = box.inflated(r - margin);
    const int every = std::max(1, m.every);
    for (std::size_t k = static_cast<std::size_t>(std::max(0, m.offset)); k < m.x.size();
         k += static_cast<std::size_t>(every)) {
        const Point p = pl.to_figure(m.x[k], m.y[k]);
        if (pl.box.contains(p) && hit.contains(p)) return true;
    }
    return false;
}

bool ref_line_crosses(const RefLine& ref, const PanelLayout& pl, const Rect& box, double margin) {
    const bool horizontal = ref.orientation == Orientation::horizontal;
    const Point a = horizontal ? pl.to_figure(pl.x.range.lo, ref.value)
                               : pl.to_figure(ref.value, pl.y.range.lo);
    const Point b = horizontal ? pl.to_figure(pl.x.range.hi, ref.value)
                               : pl.to_figure(ref.value, pl.y.range.hi);
    return crosses(a, b, box, margin);
}

// A legend's frame hides the reference lines under it, as matplotlib's does; a bare
// text is struck through by them.
bool on_data(const Axes& ax, const PanelLayout& pl, const Style& st, const Rect& box, double margin,
             bool framed) {
    if (!framed)
        for (const RefLine& ref : ax.ref_lines)
            if (ref_line_crosses(ref, pl, box, margin)) return true;
    for (const Artist& art : ax.artists) {
        const bool hit = std::visit(
            util::overloaded{
                [&](const Line& l) { return polyline_crosses(l.x, l.y, pl, box, margin); },
                [&](const Markers& m) { return markers_cross(m, pl, st, box, margin); },
                [](const Area&) { return false; },  // a fill may lie under a text
                [](const Bars&) { return false; },
                [](const Text&) { return false; },
                [](const RasterImage&) { return false; },
                [](const ImageSource&) { return false; },
            },
            art);
        if (hit) return true;
    }
    return false;
}

// The box spanned by a panel's lines, markers, areas and bars, in figure points and
// inside the axes box; of NaN size when the panel has no finite point.
Rect data_extent(const Axes& ax, const PanelLayout& pl) {
    double x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
    auto point = [&](double x, double y) {
        const Point p = pl.to_figure(x, y);
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        const double px = std::clamp(p.x, pl.box.x, pl.box.right());
        const double py = std::clamp(p.y, pl.box.y, pl.box.bottom());
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    };
    auto points = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
        for (std::size_t k = 0; k < xs.size() && k < ys.size(); ++k) point(xs[k], ys[k]);
    };
    for (const Artist& art : ax.artists)
        std::visit(util::overloaded{
                       [&](const Line& l) { points(l.x, l.y); },
                       [&](const Markers& m) { points(m.x, m.y); },
                       [&](const Area& a) {
                           points(a.x, a.y);
                           if (a.y2.empty())
                               for (double x : a.x) point(x, a.baseline);
                           else
                               points(a.x, a.y2);
                       },
                       [&](const Bars& b) {
                           for (std::size_t k = 0; k < b.x.size() && k < b.height.size(); ++k) {
                               const double lo = b.bottom.value_or(pl.y.range.lo);
                               point(b.x[k] - b.width / 2, lo);
                               point(b.x[k] + b.width / 2, lo + b.height[k]);
                           }
                       },
                       [](const Text&) {},
                       [](const RasterImage&) {},
                       [](const ImageSource&) {},
                   },
                   art);
    if (!(x1 >= x0)) return {0, 0, nan, nan};
    return {x0, y0, x1 - x0, y1 - y0};
}

bool has_image(const Axes& ax) {
    return std::any_of(ax.artists.begin(), ax.artists.end(), [](const Artist& a) {
        return std::holds_alternative<RasterImage>(a) || std::holds_alternative<ImageSource>(a);
    });
}

void check_overlaps(const std::vector<Item>& items, std::vector<LayoutWarning>& out) {
    for (std::size_t i = 0; i < items.size(); ++i)
        for (std::size_t j = i + 1; j < items.size(); ++j) {
            const Item &a = items[i], &b = items[j];
            if (a.group >= 0 && a.group == b.group) continue;
            if (a.box.overlaps(b.box))
                out.push_back({LayoutRule::overlap, a.panel, a.text, b.text});
        }
}

void check_canvas(const std::vector<Item>& items, const FigureLayout& layout,
                  std::vector<LayoutWarning>& out) {
    const Rect canvas{0, 0, layout.width, layout.height};
    for (const Item& it : items)
        if (!canvas.contains(it.box, 0.5))
            out.push_back({LayoutRule::off_canvas, it.panel, it.text, {}});
}

void check_data(const Figure& fig, const FigureLayout& layout, const std::vector<Item>& items,
                double margin, std::vector<LayoutWarning>& out) {
    for (const Item& it : items) {
        if (!it.over_data || it.panel < 0) continue;
        const auto p = static_cast<std::size_t>(it.panel);
        const bool framed = it.opaque && (it.text != "legend" || fig.panels[p].legend.frame);
        if (on_data(fig.panels[p], layout.panels[p], fig.style, it.box, margin, framed))
            out.push_back({LayoutRule::on_data, it.panel, it.text, {}});
    }
}

void check_fill(const Figure& fig, const FigureLayout& layout, double min_fill,
                std::vector<LayoutWarning>& out) {
    for (std::size_t p = 0; p < fig.panels.size() && p < layout.panels.size(); ++p) {
        const Axes& ax = fig.panels[p];
        const PanelLayout& pl = layout.panels[p];
        if (!pl.visible || has_image(ax) || pl.box.empty()) continue;
        const Rect data = data_extent(ax, pl);
        if (!(data.w >= 0)) continue;  // no finite point: a panel of text or of a legend
        // A constant (a flat line, a single column) cannot fill its axis: that side counts
        // as filled.
        const double w = data.w > 0 ? data.w : pl.box.w, h = data.h > 0 ? data.h : pl.box.h;
        const double fill = (w * h) / (pl.box.w * pl.box.h);
        if (fill < min_fill)
            out.push_back({LayoutRule::sparse, static_cast<int>(p),
                           ax.title.empty() ? std::string("data") : plain_text(ax.title),
                           fmt::format("{:.0f}%", 100 * fill)});
    }
}

bool accepted(const LayoutWarning& w, const std::vector<LayoutAcceptance>& list) {
    return std::any_of(list.begin(), list.end(), [&](const LayoutAcceptance& a) {
        return a.rule == w.rule && (a.item == w.item || (!w.other.empty() && a.item == w.other));
    });
}

}  // namespace

std::string_view rule_name(LayoutRule rule) { return rule_names[static_cast<std::size_t>(rule)]; }

std::optional<LayoutRule> rule_named(std::string_view name) {
    for (std::size_t i = 0; i < rule_names.size(); ++i)
        if (rule_names[i] == name) return static_cast<LayoutRule>(i);
    return std::nullopt;
}

std::string LayoutWarning::message() const {
    const std::string where = panel < 0 ? "figure" : fmt::format("panel {}", panel + 1);
    switch (rule) {
    case LayoutRule::overlap: return fmt::format("{}: '{}' overlaps '{}'", where, item, other);
    case LayoutRule::on_data: return fmt::format("{}: '{}' crosses the data", where, item);
    case LayoutRule::off_canvas: return fmt::format("{}: '{}' leaves the figure", where, item);
    case LayoutRule::sparse:
        return fmt::format("{}: '{}': the data fill {} of the axes box", where, item, other);
    }
    return where;
}

std::vector<LayoutWarning> check_layout(const Figure& fig, const FigureLayout& layout,
                                        const LayoutCheckOptions& options) {
    const std::vector<Item> items = texts_of(fig, layout);
    std::vector<LayoutWarning> found;
    check_overlaps(items, found);
    check_data(fig, layout, items, options.margin, found);
    check_canvas(items, layout, found);
    check_fill(fig, layout, options.min_fill, found);
    std::vector<LayoutWarning> out;
    for (LayoutWarning& w : found)
        if (!accepted(w, options.accepted)) out.push_back(std::move(w));
    return out;
}

}  // namespace quartic::plot
