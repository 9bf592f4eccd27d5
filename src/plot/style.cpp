// SPDX-License-Identifier: BSD-3-Clause
#include "plot/style.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

#include "plot/error.hpp"

namespace quartic::plot {
namespace {

[[noreturn]] void bad_value(std::string_view key, std::string_view value, std::string_view want) {
    throw Error(
        fmt::format("plot::set_style_value: {}: bad value \"{}\" (want {})", key, value, want));
}

template <class T>
T parse_as(std::string_view key, std::string_view value);

template <>
double parse_as<double>(std::string_view key, std::string_view value) {
    double x = 0;
    const auto [end, err] = std::from_chars(value.data(), value.data() + value.size(), x);
    if (err != std::errc{} || end != value.data() + value.size() || !std::isfinite(x) || x < 0)
        bad_value(key, value, "a finite number >= 0");
    return x;
}

template <>
bool parse_as<bool>(std::string_view key, std::string_view value) {
    if (value == "true") return true;
    if (value == "false") return false;
    bad_value(key, value, "true or false");
}

template <>
Color parse_as<Color>(std::string_view key, std::string_view value) {
    try {
        return parse_color(value);
    } catch (const Error&) {
        bad_value(key, value, "#rrggbb, #rrggbbaa or a basic colour name");
    }
}

template <>
std::string parse_as<std::string>(std::string_view key, std::string_view value) {
    if (value.empty()) bad_value(key, value, "a font family name");
    return std::string(value);
}

template <>
TickDirection parse_as<TickDirection>(std::string_view key, std::string_view value) {
    if (value == "out") return TickDirection::out;
    if (value == "in") return TickDirection::in;
    bad_value(key, value, "in or out");
}

using Setter = void (*)(Style&, std::string_view key, std::string_view value);

// A font size (docs/design.md §4, "Pango"): FreeType fails far above the range and text
// below it is unreadable.
template <auto Member>
void set_font_size(Style& s, std::string_view key, std::string_view value) {
    const double pt = parse_as<double>(key, value);
    if (pt < min_font_size || pt > max_font_size)
        bad_value(
            key, value,
            fmt::format("a font size from {:g} to {:g} points", min_font_size, max_font_size));
    s.font.*Member = pt;
}

// A field inside one of the groups (font, lines, axes, legend, layout).
template <auto Group, auto Member>
void set_member(Style& s, std::string_view key, std::string_view value) {
    auto& field = (s.*Group).*Member;
    field = parse_as<std::remove_cvref_t<decltype(field)>>(key, value);
}

// A top-level field (background, text).
template <auto Member>
void set_top(Style& s, std::string_view key, std::string_view value) {
    auto& field = s.*Member;
    field = parse_as<std::remove_cvref_t<decltype(field)>>(key, value);
}

struct Field {
    std::string_view key;
    Setter set;
};

// One row per scalar field of Style, in declaration order.
constexpr std::array fields{
    Field{"font.family", set_member<&Style::font, &FontStyle::family>},
    Field{"font.suptitle", set_font_size<&FontStyle::suptitle>},
    Field{"font.title", set_font_size<&FontStyle::title>},
    Field{"font.label", set_font_size<&FontStyle::label>},
    Field{"font.tick", set_font_size<&FontStyle::tick>},
    Field{"font.legend", set_font_size<&FontStyle::legend>},
    Field{"font.annotation", set_font_size<&FontStyle::annotation>},
    Field{"lines.width", set_member<&Style::lines, &LineStyle::width>},
    Field{"lines.marker_size", set_member<&Style::lines, &LineStyle::marker_size>},
    Field{"lines.ring_width", set_member<&Style::lines, &LineStyle::ring_width>},
    Field{"lines.area_alpha", set_member<&Style::lines, &LineStyle::area_alpha>},
    Field{"axes.background", set_member<&Style::axes, &AxesStyle::background>},
    Field{"axes.edge", set_member<&Style::axes, &AxesStyle::edge>},
    Field{"axes.edge_width", set_member<&Style::axes, &AxesStyle::edge_width>},
    Field{"axes.grid", set_member<&Style::axes, &AxesStyle::grid>},
    Field{"axes.grid_color", set_member<&Style::axes, &AxesStyle::grid_color>},
    Field{"axes.grid_width", set_member<&Style::axes, &AxesStyle::grid_width>},
    Field{"axes.ref_color", set_member<&Style::axes, &AxesStyle::ref_color>},
    Field{"axes.ref_width", set_member<&Style::axes, &AxesStyle::ref_width>},
    Field{"axes.tick_major", set_member<&Style::axes, &AxesStyle::tick_major>},
    Field{"axes.tick_minor", set_member<&Style::axes, &AxesStyle::tick_minor>},
    Field{"axes.tick_width", set_member<&Style::axes, &AxesStyle::tick_width>},
    Field{"axes.tick_direction", set_member<&Style::axes, &AxesStyle::tick_direction>},
    Field{"axes.tick_pad", set_member<&Style::axes, &AxesStyle::tick_pad>},
    Field{"axes.label_pad", set_member<&Style::axes, &AxesStyle::label_pad>},
    Field{"axes.title_pad", set_member<&Style::axes, &AxesStyle::title_pad>},
    Field{"axes.margin", set_member<&Style::axes, &AxesStyle::margin>},
    Field{"legend.background", set_member<&Style::legend, &LegendStyle::background>},
    Field{"legend.edge", set_member<&Style::legend, &LegendStyle::edge>},
    Field{"legend.edge_width", set_member<&Style::legend, &LegendStyle::edge_width>},
    Field{"legend.padding", set_member<&Style::legend, &LegendStyle::padding>},
    Field{"legend.inset", set_member<&Style::legend, &LegendStyle::inset>},
    Field{"legend.handle_length", set_member<&Style::legend, &LegendStyle::handle_length>},
    Field{"legend.handle_gap", set_member<&Style::legend, &LegendStyle::handle_gap>},
    Field{"legend.row_gap", set_member<&Style::legend, &LegendStyle::row_gap>},
    Field{"legend.column_gap", set_member<&Style::legend, &LegendStyle::column_gap>},
    Field{"layout.outer_pad", set_member<&Style::layout, &LayoutStyle::outer_pad>},
    Field{"layout.wspace", set_member<&Style::layout, &LayoutStyle::wspace>},
    Field{"layout.hspace", set_member<&Style::layout, &LayoutStyle::hspace>},
    Field{"layout.suptitle_pad", set_member<&Style::layout, &LayoutStyle::suptitle_pad>},
    Field{"background", set_top<&Style::background>},
    Field{"text", set_top<&Style::text>},
};

}  // namespace

void set_style_value(Style& style, std::string_view key, std::string_view value) {
    for (const Field& f : fields) {
        if (f.key == key) {
            f.set(style, key, value);
            return;
        }
    }
    if (key == "cycle")
        throw Error("plot::set_style_value: cycle: is a list of colours (use set_style_list)");
    throw Error(fmt::format("plot::set_style_value: unknown style key \"{}\"", key));
}

void set_style_list(Style& style, std::string_view key, const std::vector<std::string>& values) {
    if (key != "cycle")
        throw Error(fmt::format("plot::set_style_list: unknown list style key \"{}\"", key));
    if (values.empty()) throw Error("plot::set_style_list: cycle: needs at least one colour");
    std::vector<Color> cycle;
    for (const std::string& v : values) cycle.push_back(parse_as<Color>(key, v));
    style.cycle = std::move(cycle);
}

std::vector<std::string> style_keys() {
    std::vector<std::string> keys;
    for (const Field& f : fields) keys.emplace_back(f.key);
    return keys;
}

}  // namespace quartic::plot
