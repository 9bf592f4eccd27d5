// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The look of a figure: fonts, sizes, line widths, colours, spacing. The defaults are
// the paper style; templates/paper-style.yaml spells the same values out, one YAML key
// per field (the key of a field is "<group>.<field>", e.g. "font.family",
// "axes.grid_width"; the top-level fields are "background", "text", "cycle").
// Lengths are in points (1/72 in), font sizes in points.
#include <string>
#include <string_view>
#include <vector>

#include "plot/color.hpp"

namespace quartic::plot {

enum class TickDirection { out, in };

// The font sizes set_style_value accepts, in points.
inline constexpr double min_font_size = 1;
inline constexpr double max_font_size = 144;  // 2 in

struct FontStyle {
    std::string family = "DejaVu Serif";  // covers Greek, ₀, −, ∂, ∫ (docs/design.md §4)
    double suptitle = 14;
    double title = 11;
    double label = 10;
    double tick = 9;
    double legend = 9;
    double annotation = 9;
    bool operator==(const FontStyle&) const = default;
};

struct LineStyle {
    double width = 1.5;        // Line artists without their own width
    double marker_size = 4.5;  // marker diameter
    double ring_width = 1.0;   // edge of hollow (ring) markers
    double area_alpha = 0.25;  // Area artists without their own alpha
    bool operator==(const LineStyle&) const = default;
};

struct AxesStyle {
    Color background = rgb(0xffffff);
    Color edge = rgb(0x262626);
    double edge_width = 0.8;
    bool grid = true;
    Color grid_color = rgb(0xdedede);
    double grid_width = 0.6;
    Color ref_color = rgb(0x262626);  // reference lines without their own colour
    double ref_width = 0.9;
    double tick_major = 3.5;  // tick lengths
    double tick_minor = 2.0;
    double tick_width = 0.8;
    TickDirection tick_direction = TickDirection::out;
    double tick_pad = 3;   // tick to tick label
    double label_pad = 4;  // tick labels to axis label
    double title_pad = 5;  // axes top to title
    double margin = 0.05;  // autoscale margin, a fraction of the data span
    bool operator==(const AxesStyle&) const = default;
};

struct LegendStyle {
    Color background = rgb(0xffffff, 224.0 / 255);  // "#ffffffe0"
    Color edge = rgb(0xc8c8c8);
    double edge_width = 0.6;
    double padding = 4;         // inside the frame
    double inset = 5;           // frame to axes edge
    double handle_length = 20;  // width of the sample line
    double handle_gap = 5;      // sample to text
    double row_gap = 2;
    double column_gap = 12;
    bool operator==(const LegendStyle&) const = default;
};

struct LayoutStyle {
    double outer_pad = 6;     // figure edge to the outermost decoration
    double wspace = 12;       // between the decorations of neighbouring columns
    double hspace = 10;       // between neighbouring rows
    double suptitle_pad = 8;  // suptitle to the panels below it
    bool operator==(const LayoutStyle&) const = default;
};

struct Style {
    FontStyle font;
    LineStyle lines;
    AxesStyle axes;
    LegendStyle legend;
    LayoutStyle layout;
    Color background = rgb(0xffffff);  // the figure
    Color text = rgb(0x1a1a1a);
    // Artists without a colour take these in turn (blue, red, green, orange, purple,
    // cyan, brown, grey).
    std::vector<Color> cycle = {rgb(0x0b5fa5), rgb(0xd1352b), rgb(0x2a9d3b), rgb(0xe08a00),
                                rgb(0x7b4fb0), rgb(0x3fa7c6), rgb(0x8c5a3c), rgb(0x555555)};
    bool operator==(const Style&) const = default;
};

// Sets the field named by a YAML key path from its scalar text: numbers for lengths and
// sizes (font sizes from min_font_size to max_font_size), true/false for switches, colours as parse_color accepts them, "in"/"out" for
// axes.tick_direction. Throws Error naming the key for an unknown key or a bad value.
void set_style_value(Style& style, std::string_view key, std::string_view value);

// The list-valued keys (only "cycle": colours).
void set_style_list(Style& style, std::string_view key, const std::vector<std::string>& values);

// Every scalar key set_style_value accepts, in the order of the struct.
std::vector<std::string> style_keys();

// Whether the family draws text: fontconfig knows it (case-insensitive; the generic
// aliases Sans, Serif and Monospace included) and Pango loads a font for it that has the
// glyphs of Latin letters and digits. Pango silently substitutes a missing family, and
// with no font installed draws every glyph as a box, so the report layer checks
// font.family with this before anything is drawn.
bool font_available(std::string_view family);

// Starts loading fontconfig's configuration and font list (Pango does it on a thread of
// its own once the first font map exists) and returns at once, so that a run reads its
// files and computes while the fonts load; the first text laid out waits for them as
// before. Call it after sanitize_environment (plot/environment.hpp).
void start_loading_fonts();

}  // namespace quartic::plot
