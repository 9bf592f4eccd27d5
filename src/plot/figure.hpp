// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The figure model: plain data that builders fill in and tests inspect without
// rasterizing. A Figure is a grid of panels (Axes); each Axes holds artists drawn in
// insertion order and clipped to the axes box.
//
//   plot::Figure fig(1, 2, 10, 4);              // 1 row, 2 columns, 10 × 4 in
//   auto& ax = fig.panel(0, 0);
//   ax.title = "(+1, +1): <i>ε</i> = 0.5";
//   ax.line(t, q, "spectral");
//   ax.markers(t_rk4, q_rk4, "RK4").every = 4;
//   ax.y.scale = plot::Scale::log;
//
// All text (titles, labels, legend entries, Text artists) is Pango markup (markup.hpp).
// Lengths (widths, sizes, dashes) are in points; 0 or an empty optional means "take the
// value from the figure's Style".
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "plot/color.hpp"
#include "plot/range.hpp"
#include "plot/raster.hpp"
#include "plot/style.hpp"

namespace quartic::plot {

// Dash patterns, in multiples of the line width (as matplotlib scales them).
namespace dash {
inline std::vector<double> solid() { return {}; }
inline std::vector<double> dashed() { return {3.7, 1.6}; }
inline std::vector<double> dotted() { return {1.0, 1.65}; }
inline std::vector<double> dash_dot() { return {6.4, 1.6, 1.0, 1.6}; }
}  // namespace dash

// A polyline through (x[i], y[i]); non-finite points (and points <= 0 on a log axis)
// break it into pieces.
struct Line {
    std::vector<double> x, y;
    std::optional<Color> color;
    double width = 0;
    std::vector<double> dash;  // empty: solid
    double alpha = 1;
    std::string label;
    std::string role;  // what it shows, for tests and tools to find it by; never drawn
};

enum class MarkerShape { circle, ring, square, diamond };

// One marker per point; every = N draws points offset, offset + N, ... only.
struct Markers {
    std::vector<double> x, y;
    MarkerShape shape = MarkerShape::circle;
    double size = 0;  // diameter
    std::optional<Color> color;
    int every = 1;
    int offset = 0;
    double alpha = 1;
    std::string label;
    std::string role;  // what it shows, for tests and tools to find it by; never drawn
};

// The region between the curve (x, y) and `baseline`, or between y and y2 when y2 is
// given (same length as x).
struct Area {
    std::vector<double> x, y;
    double baseline = 0;
    std::vector<double> y2;
    std::optional<Color> color;
    double alpha = -1;  // < 0: style.lines.area_alpha
    std::string label;
    std::string role;  // what it shows, for tests and tools to find it by; never drawn
};

// Bars centred on x[i], from `bottom` to bottom + height[i], `width` data units wide.
// Without a bottom, bars start at 0 on a linear axis and at the axis' lower end on a
// log axis.
struct Bars {
    std::vector<double> x, height;
    double width = 0.8;
    std::optional<double> bottom;
    std::optional<Color> color;
    std::optional<Color> edge;
    double alpha = 1;
    std::string label;
    std::string role;  // what it shows, for tests and tools to find it by; never drawn
};

enum class Coords { data, axes };  // axes: (0, 0) lower left to (1, 1) upper right of the box
enum class HAlign { left, center, right };
enum class VAlign { top, center, bottom };

struct Text {
    double x = 0, y = 0;
    std::string markup;
    Coords coords = Coords::data;
    HAlign halign = HAlign::left;
    VAlign valign = VAlign::bottom;
    double size = 0;  // 0: style.font.annotation
    std::optional<Color> color;
    double rotation = 0;  // degrees, counter-clockwise
};

// A pixel image drawn into the data rectangle `extent` = {x0, x1, y0, y1} (its first row
// at y1), or filling the whole axes box when no extent is given. A box-filling image of
// exactly pixel_box(layout, panel) pixels (layout.hpp) is copied 1:1 into the PNG; an
// ImageSource (below) gets that size for each output by itself.
struct RasterImage {
    Raster image;
    std::optional<std::array<double, 4>> extent;
    bool smooth = true;           // bilinear filtering when scaled
    std::string label;            // a legend entry with a swatch of this colour:
    std::optional<Color> swatch;  // unset: style.text
};

// An image made when the figure is drawn, at the output's own resolution (matplotlib's
// make_image), filling the axes box: the renderer calls render(w, h) with the box in
// pixels, pixel_box(layout, panel) for a PNG at fig.dpi, pixel_box(layout, panel,
// fig.print_dpi) of the PDF's layout for a PDF, and draws the result into the box (1:1 on
// a PNG; transparent pixels show the axes background). render must return exactly w × h
// pixels; it is called once each time the figure is rendered, on the rendering thread,
// never by compute_layout. This is the seam for a 3D view; Axes::box_aspect keeps its shape.
//
//   ax.image_source([&](int w, int h) { return view.render(w, h); }, "body");
using ImageRender = std::function<Raster(int width_px, int height_px)>;
struct ImageSource {
    ImageRender render;
    bool smooth = true;           // bilinear filtering when scaled (into a PDF)
    std::string label;            // a legend entry with a swatch of this colour:
    std::optional<Color> swatch;  // unset: style.text
};

using Artist = std::variant<Line, Markers, Area, Bars, Text, RasterImage, ImageSource>;

enum class Orientation { horizontal, vertical };

// A line across the whole axes at y = value (horizontal) or x = value (vertical),
// drawn above the grid and below the artists.
struct RefLine {
    Orientation orientation = Orientation::horizontal;
    double value = 0;
    std::optional<Color> color;  // style.axes.ref_color
    double width = 0;            // style.axes.ref_width
    std::vector<double> dash;
};

enum class LegendPos {
    best,
    upper_right,
    upper_left,
    lower_left,
    lower_right,
    center_left,
    center_right,
    lower_center,
    upper_center,
    center,
    outside_right  // beside the axes box, right of it; the layout makes room
};

// Shown when `show` and at least one artist has a label; artists sharing a label share
// one entry (e.g. a line and its markers).
struct Legend {
    bool show = true;
    LegendPos position = LegendPos::best;
    int columns = 1;
    bool frame = true;
};

struct Axis {
    std::string label;
    std::optional<double> min, max;  // fixed ends; an unset end follows the data
    Scale scale = Scale::linear;
    double margin = -1;                    // < 0: style.axes.margin
    std::vector<double> ticks;             // explicit major ticks (empty: automatic)
    std::vector<std::string> tick_labels;  // markup for explicit ticks (empty: formatted)
    bool tick_labels_shown = true;
    bool minor_ticks = false;  // linear axes; log axes always get their minors
};

struct Inset;

struct Axes {
    std::string title;
    Axis x, y;
    std::optional<bool> grid;  // style.axes.grid
    Legend legend;
    std::vector<RefLine> ref_lines;
    std::vector<Artist> artists;
    bool visible = true;      // false: the grid cell stays empty
    bool decorations = true;  // false: no frame, ticks, tick labels (e.g. a 3D view)
    std::optional<Color> background;
    // Width / height of the axes box: the box shrinks to it, centred in its grid cell (a
    // 3D view that must not be stretched). Unset: the box fills its cell.
    std::optional<double> box_aspect;
    // Small axes drawn over this one's box, after its artists and legend.
    std::vector<Inset> insets;

    // Add an artist and return it for further settings; the reference is valid until
    // the next artist is added.
    Line& line(std::vector<double> x, std::vector<double> y, std::string label = {});
    Markers& markers(std::vector<double> x, std::vector<double> y, std::string label = {});
    Area& area(std::vector<double> x, std::vector<double> y, double baseline = 0);
    Bars& bars(std::vector<double> x, std::vector<double> height, double width,
               std::string label = {});
    Text& text(double x, double y, std::string markup, Coords coords = Coords::data);
    RasterImage& image(Raster image);
    ImageSource& image_source(ImageRender render, std::string label = {});
    RefLine& hline(double y);
    RefLine& vline(double x);
};

// A small axes inside a panel (a detail of a curve, a time-domain view): `bounds` is
// {x, y, width, height} in the panel's axes coordinates ((0, 0) lower left, (1, 1) upper
// right), the rectangle its box and tick labels take, painted with its background first.
// Its title, axis labels, legend and own insets are not drawn; a Text artist in axes
// coordinates names it. Its ranges and ticks follow its own data and axes.
struct Inset {
    std::array<double, 4> bounds{0.55, 0.55, 0.42, 0.4};
    Axes axes;
};

struct Figure {
    double width_in = 6.4;
    double height_in = 4.8;
    double dpi = 150;        // PNG resolution
    double print_dpi = 300;  // resolution of ImageSource rasters in a PDF
    std::string suptitle;
    // Markup set below the panels across the figure's width (e.g. a report caption).
    std::string caption;
    Style style;
    int rows = 1;
    int cols = 1;
    bool share_x = false;      // one x range per column; only the bottom row labels x
    bool share_y = false;      // one y range per row; only the left column labels y
    std::vector<Axes> panels;  // rows × cols, row-major

    Figure() : panels(1) {}
    Figure(int rows, int cols, double width_in, double height_in);

    Axes& panel(int row, int col);
    const Axes& panel(int row, int col) const;
};

// The colour an artist is drawn with: its own (an image's legend swatch); without one,
// for Line, Markers, Area and Bars the next of style.cycle among the panel's artists of
// those kinds without one (in insertion order), for the others style.text.
Color artist_color(const Axes& axes, std::size_t artist_index, const Style& style);

// One legend row: its label and the artists (indices into Axes::artists) drawn as its
// sample, in insertion order.
struct LegendEntry {
    std::string label;
    std::vector<std::size_t> artists;
};
std::vector<LegendEntry> legend_entries(const Axes& axes);

// Throws Error naming the panel and artist for data that cannot be drawn: x/y length
// mismatches, an empty grid, a panel count other than rows × cols, non-positive sizes,
// invalid markup, an image whose pixel count is not width × height, an ImageSource
// without a render function, a box_aspect that is not a positive number.
void validate(const Figure& fig);

}  // namespace quartic::plot
