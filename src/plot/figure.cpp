// SPDX-License-Identifier: BSD-3-Clause
#include "plot/figure.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <fmt/format.h>

#include "util/overloaded.hpp"
#include "plot/error.hpp"
#include "plot/markup.hpp"

namespace quartic::plot {

Line& Axes::line(std::vector<double> x, std::vector<double> y, std::string label) {
    Line l;
    l.x = std::move(x);
    l.y = std::move(y);
    l.label = std::move(label);
    return std::get<Line>(artists.emplace_back(std::move(l)));
}

Markers& Axes::markers(std::vector<double> x, std::vector<double> y, std::string label) {
    Markers m;
    m.x = std::move(x);
    m.y = std::move(y);
    m.label = std::move(label);
    return std::get<Markers>(artists.emplace_back(std::move(m)));
}

Area& Axes::area(std::vector<double> x, std::vector<double> y, double baseline) {
    Area a;
    a.x = std::move(x);
    a.y = std::move(y);
    a.baseline = baseline;
    return std::get<Area>(artists.emplace_back(std::move(a)));
}

Bars& Axes::bars(std::vector<double> x, std::vector<double> height, double width,
                 std::string label) {
    Bars b;
    b.x = std::move(x);
    b.height = std::move(height);
    b.width = width;
    b.label = std::move(label);
    return std::get<Bars>(artists.emplace_back(std::move(b)));
}

Text& Axes::text(double x, double y, std::string markup, Coords coords) {
    Text t;
    t.x = x;
    t.y = y;
    t.markup = std::move(markup);
    t.coords = coords;
    return std::get<Text>(artists.emplace_back(std::move(t)));
}

RasterImage& Axes::image(Raster image) {
    RasterImage r;
    r.image = std::move(image);
    return std::get<RasterImage>(artists.emplace_back(std::move(r)));
}

ImageSource& Axes::image_source(ImageRender render, std::string label) {
    ImageSource src;
    src.render = std::move(render);
    src.label = std::move(label);
    return std::get<ImageSource>(artists.emplace_back(std::move(src)));
}

RefLine& Axes::hline(double y) {
    return ref_lines.emplace_back(RefLine{Orientation::horizontal, y, {}, 0, {}});
}

RefLine& Axes::vline(double x) {
    return ref_lines.emplace_back(RefLine{Orientation::vertical, x, {}, 0, {}});
}

Figure::Figure(int rows_, int cols_, double width, double height)
    : width_in(width), height_in(height), rows(rows_), cols(cols_) {
    if (rows_ < 1 || cols_ < 1)
        throw Error(fmt::format("plot::Figure: grid {}x{} has no panel", rows_, cols_));
    panels.resize(std::size_t(rows_) * cols_);
}

Axes& Figure::panel(int row, int col) {
    return const_cast<Axes&>(std::as_const(*this).panel(row, col));
}

const Axes& Figure::panel(int row, int col) const {
    if (row < 0 || row >= rows || col < 0 || col >= cols)
        throw Error(fmt::format("plot::Figure::panel: ({}, {}) is outside the {}x{} grid", row, col,
                                rows, cols));
    return panels.at(std::size_t(row) * cols + col);
}

namespace {

// An artist's own colour (an image's legend swatch), and whether it takes the next
// colour of the cycle when it has none (else style.text).
struct OwnColor {
    const std::optional<Color>* color;
    bool cycles;
};

OwnColor own_color(const Artist& a) {
    return std::visit(util::overloaded{
                          [](const Line& x) {
                              return OwnColor{&x.color, true};
                          },
                          [](const Markers& x) {
                              return OwnColor{&x.color, true};
                          },
                          [](const Area& x) {
                              return OwnColor{&x.color, true};
                          },
                          [](const Bars& x) {
                              return OwnColor{&x.color, true};
                          },
                          [](const Text& x) {
                              return OwnColor{&x.color, false};
                          },
                          [](const RasterImage& x) {
                              return OwnColor{&x.swatch, false};
                          },
                          [](const ImageSource& x) {
                              return OwnColor{&x.swatch, false};
                          },
                      },
                      a);
}

// The legend label; Text has none (a type without a label field needs its own case).
const std::string* label_of(const Artist& a) {
    return std::visit(util::overloaded{
                          [](const Text&) -> const std::string* { return nullptr; },
                          [](const auto& x) -> const std::string* { return &x.label; },
                      },
                      a);
}

}  // namespace

Color artist_color(const Axes& axes, std::size_t artist_index, const Style& style) {
    const OwnColor own = own_color(axes.artists.at(artist_index));
    if (*own.color) return **own.color;
    if (!own.cycles || style.cycle.empty()) return style.text;
    std::size_t n = 0;
    for (std::size_t i = 0; i < artist_index; ++i) {
        const OwnColor c = own_color(axes.artists[i]);
        if (c.cycles && !*c.color) ++n;
    }
    return style.cycle[n % style.cycle.size()];
}

std::vector<LegendEntry> legend_entries(const Axes& axes) {
    std::vector<LegendEntry> entries;
    for (std::size_t i = 0; i < axes.artists.size(); ++i) {
        const std::string* label = label_of(axes.artists[i]);
        if (!label || label->empty()) continue;
        auto it = std::find_if(entries.begin(), entries.end(),
                               [&](const LegendEntry& e) { return e.label == *label; });
        if (it == entries.end())
            entries.push_back({*label, {i}});
        else
            it->artists.push_back(i);
    }
    return entries;
}

namespace {

[[noreturn]] void invalid(std::size_t panel, std::string_view what) {
    throw Error(fmt::format("plot::validate: panel {}: {}", panel, what));
}

void check_markup(std::size_t panel, std::string_view where, const std::string& markup) {
    if (markup.empty()) return;
    if (auto err = markup_error(markup))
        invalid(panel, fmt::format("{}: invalid markup \"{}\": {}", where, markup, *err));
}

void check_lengths(std::size_t panel, std::size_t artist, std::string_view kind, std::size_t nx,
                   std::size_t ny) {
    if (nx != ny)
        invalid(panel,
                fmt::format("artist {} ({}): x has {} values, y has {}", artist, kind, nx, ny));
}

void check_image(std::size_t p, std::size_t i, const Raster& im) {
    if (im.width < 1 || im.height < 1 || im.pixels.size() != std::size_t(im.width) * im.height)
        invalid(p, fmt::format("artist {} (image): {}x{} with {} pixels", i, im.width, im.height,
                               im.pixels.size()));
}

void check_artist(std::size_t p, std::size_t i, const Artist& a) {
    std::visit(
        util::overloaded{
            [&](const Line& l) { check_lengths(p, i, "line", l.x.size(), l.y.size()); },
            [&](const Markers& m) {
                check_lengths(p, i, "markers", m.x.size(), m.y.size());
                if (m.every < 1)
                    invalid(p, fmt::format("artist {} (markers): every = {} < 1", i, m.every));
            },
            [&](const Area& r) {
                check_lengths(p, i, "area", r.x.size(), r.y.size());
                if (!r.y2.empty()) check_lengths(p, i, "area y2", r.x.size(), r.y2.size());
            },
            [&](const Bars& b) {
                check_lengths(p, i, "bars", b.x.size(), b.height.size());
                if (!(b.width > 0))
                    invalid(p, fmt::format("artist {} (bars): width {} <= 0", i, b.width));
            },
            [&](const Text& t) { check_markup(p, fmt::format("artist {} (text)", i), t.markup); },
            [&](const RasterImage& r) { check_image(p, i, r.image); },
            [&](const ImageSource& src) {
                if (!src.render)
                    invalid(p, fmt::format("artist {} (image source): no render function", i));
            },
        },
        a);
    if (const std::string* label = label_of(a))
        check_markup(p, fmt::format("artist {} label", i), *label);
}

void check_axis(std::size_t p, char name, const Axis& axis) {
    check_markup(p, fmt::format("{} label", name), axis.label);
    if (!axis.tick_labels.empty() && axis.tick_labels.size() != axis.ticks.size())
        invalid(p, fmt::format("{} axis: {} tick labels for {} ticks", name,
                               axis.tick_labels.size(), axis.ticks.size()));
    for (const auto& t : axis.tick_labels) check_markup(p, fmt::format("{} tick label", name), t);
    if (axis.min && axis.max && !(*axis.min < *axis.max))
        invalid(p, fmt::format("{} axis: min {} is not below max {}", name, *axis.min, *axis.max));
    if (axis.scale == Scale::log &&
        ((axis.min && !(*axis.min > 0)) || (axis.max && !(*axis.max > 0))))
        invalid(p, fmt::format("{} axis: a log axis needs positive limits", name));
}

}  // namespace

void validate(const Figure& fig) {
    if (fig.rows < 1 || fig.cols < 1)
        throw Error(fmt::format("plot::validate: grid {}x{} has no panel", fig.rows, fig.cols));
    if (fig.panels.size() != std::size_t(fig.rows) * fig.cols)
        throw Error(fmt::format("plot::validate: {} panels for a {}x{} grid", fig.panels.size(),
                                fig.rows, fig.cols));
    if (!(fig.width_in > 0) || !(fig.height_in > 0) || !(fig.dpi > 0) ||
        fig.width_in * fig.dpi > 20000 || fig.height_in * fig.dpi > 20000)
        throw Error(fmt::format("plot::validate: unusable size {} x {} in at {} dpi", fig.width_in,
                                fig.height_in, fig.dpi));
    if (!(fig.print_dpi > 0) || fig.width_in * fig.print_dpi > 20000 ||
        fig.height_in * fig.print_dpi > 20000)
        throw Error(fmt::format("plot::validate: unusable print_dpi {} for {} x {} in",
                                fig.print_dpi, fig.width_in, fig.height_in));
    if (auto err = markup_error(fig.caption))
        throw Error(
            fmt::format("plot::validate: caption: invalid markup \"{}\": {}", fig.caption, *err));
    if (auto err = markup_error(fig.suptitle))
        throw Error(
            fmt::format("plot::validate: suptitle: invalid markup \"{}\": {}", fig.suptitle, *err));
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
        const Axes& ax = fig.panels[p];
        check_markup(p, "title", ax.title);
        check_axis(p, 'x', ax.x);
        check_axis(p, 'y', ax.y);
        if (ax.legend.columns < 1) invalid(p, "legend columns < 1");
        if (ax.box_aspect && !(*ax.box_aspect > 0 && std::isfinite(*ax.box_aspect)))
            invalid(p,
                    fmt::format("box_aspect {} is not a positive width / height", *ax.box_aspect));
        for (std::size_t i = 0; i < ax.artists.size(); ++i) check_artist(p, i, ax.artists[i]);
        for (const Inset& in : ax.insets) {
            const auto& b = in.bounds;
            if (!(b[0] >= 0 && b[1] >= 0 && b[2] > 0 && b[3] > 0 && b[0] + b[2] <= 1 &&
                  b[1] + b[3] <= 1))
                invalid(p, "inset bounds outside the axes box");
            check_axis(p, 'x', in.axes.x);
            check_axis(p, 'y', in.axes.y);
            for (std::size_t i = 0; i < in.axes.artists.size(); ++i)
                check_artist(p, i, in.axes.artists[i]);
        }
    }
}

}  // namespace quartic::plot
