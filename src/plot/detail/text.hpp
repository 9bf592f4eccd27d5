// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pango text shared by the layout (measuring) and the renderer (drawing). Internal to
// src/plot: includes Cairo and Pango.
#include <cairo.h>
#include <pango/pangocairo.h>

#include <string>
#include <string_view>
#include <unordered_map>

#include "plot/color.hpp"

namespace quartic::plot::detail {

// Logical extents of a laid-out text, in points.
struct TextSize {
    double width = 0;
    double height = 0;
    double baseline = 0;  // from the top
};

enum class TextAlign { left, center, right };

struct TextSpec {
    std::string_view markup;
    std::string_view family;
    double size = 10;        // points
    double wrap_width = -1;  // points; < 0: one line per paragraph
    TextAlign align = TextAlign::left;
};

// One PangoContext at resolution 72 (1 pt = 1 user unit, docs/design.md §4), with unhinted
// metrics and unrounded glyph positions so that sizes do not depend on the device
// scale; layouts are cached by their spec for the engine's lifetime.
class TextEngine {
public:
    // For drawing on cr; its current matrix is the device scale glyphs are hinted for.
    explicit TextEngine(cairo_t* cr);
    // For measuring only, as if drawing at `scale` device units per point.
    explicit TextEngine(double scale);
    ~TextEngine();
    TextEngine(const TextEngine&) = delete;
    TextEngine& operator=(const TextEngine&) = delete;

    // Throws Error for invalid markup.
    PangoLayout* layout(const TextSpec& spec);
    TextSize measure(const TextSpec& spec);
    static TextSize size_of(PangoLayout* layout);

    // Draws with the logical top-left corner at (x, y) in the current user space.
    static void draw(cairo_t* cr, PangoLayout* layout, double x, double y, Color color);
    // Draws with the layout's own origin at (x, y): keeps its alignment within its width.
    static void draw_origin(cairo_t* cr, PangoLayout* layout, double x, double y, Color color);

private:
    void init(cairo_t* cr);

    cairo_surface_t* own_surface_ = nullptr;
    cairo_t* own_cr_ = nullptr;
    PangoContext* context_ = nullptr;
    std::unordered_map<std::string, PangoLayout*> cache_;
};

void set_source(cairo_t* cr, Color c, double alpha = 1);

}  // namespace quartic::plot::detail
