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

    // This thread's engine for drawing on cr's kind of target (raster, PDF, SVG) at cr's
    // current scale, made from cr on first use and kept: one PangoContext per thread and
    // target, its layouts kept from drawing to drawing and figure to figure, dropped when
    // the next drawing starts beyond max_kept_layouts (docs/design.md §4). A layout drawn
    // on another target of that kind and scale is the one a new engine would make.
    static TextEngine& kept(cairo_t* cr);
    // The same for measuring only, as for a raster at `scale` (TextEngine(double)).
    static TextEngine& kept(double scale);
    static constexpr std::size_t max_kept_layouts = 4096;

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
    void drop_layouts();
    TextEngine& trimmed();  // its layouts dropped when beyond max_kept_layouts

    cairo_surface_t* own_surface_ = nullptr;
    cairo_t* own_cr_ = nullptr;
    PangoContext* context_ = nullptr;
    std::unordered_map<std::string, PangoLayout*> cache_;
};

void set_source(cairo_t* cr, Color c, double alpha = 1);

}  // namespace quartic::plot::detail
