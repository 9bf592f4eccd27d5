// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The work an experiment asks for, estimated from its spec before anything is computed
// and held to one budget (docs/design.md §3, "Costs"), so that what `check` accepts
// finishes in about a minute and within 1 GiB on the 2-core machine. Each kind gives
// its estimate (`Work work(const KindSpec&)` in kinds/KIND/read.cpp); experiment.cpp adds the
// figure's rasters, 3D targets and text from `size`, `dpi` and `title`, and checks it
// with the other keys, at the position of the key that drives it.
#include <string_view>
#include <vector>

namespace quartic::report {

enum class AnimationFormat;  // kinds/animation.hpp: declared here, so that every kind
                             // including this one does not take that header

// One estimate and the keys that set it, most telling first: a refusal points at the
// first the file gives (else at `kind`) and names them all.
struct Cost {
    double value = 0;
    std::vector<std::string_view> keys;
};

// The 3D views (render3d) of the still figure: `count` views, each in its own cell of a
// grid of rows x cols panels over the figure, a box of width / height `aspect`, rendered
// at the figure's dpi (once for the PNG and the PDF).
struct Views {
    int count = 0;
    int rows = 1, cols = 1;
    double aspect = 1;
    std::vector<std::string_view> keys;  // the keys that set count, rows and cols
};

struct Work {
    // RK4 steps over every integration of the figure, in units of one step of a rigid
    // body's sparse-sampled RK4 (measured 20 M steps/s; the 1D quartic runs 40-70 M/s and
    // counts as one too; flip timing, which keeps every step, counts 6).
    Cost rk4_steps;
    Cost memory_bytes;  // the largest buffer the figure holds at once, beside its rasters
    Cost frame_pixels;  // animation frames × pixels per frame (both formats)
    Views views;        // of the still figure
    // Code points of the kind's own texts from the file (labels, legend entries), each
    // drawn once in every drawing of the figure; the title is counted by experiment.cpp.
    Cost text_code_points;
    int animation_frames = 0;  // each draws the title and the labels again
};

// About a minute each on the 2-core machine: 1e9 steps of 50 ns; 1e9 animation pixels
// at the measured 2.3 s per 120 frames of 960 x 540 with both encoders (37 s); a minute
// of text shaping.
inline constexpr double rk4_step_budget = 1e9;
inline constexpr double memory_budget = 1024.0 * 1024 * 1024;  // 1 GiB
inline constexpr double frame_pixel_budget = 1e9;
inline constexpr double text_second_budget = 60;

// Memory held while drawing, measured with /usr/bin/time -v (docs/design.md §3, "Costs"):
// the figure's ARGB32 raster; a 3D view's 4x multisampled colour and depth, its resolved
// and read-back copies (the largest view at once; earlier views leave about a third of
// that behind); an animation renders on this many workers, each holding a frame and its
// views, with twice as many finished frames queued for the encoders.
inline constexpr double raster_bytes_per_pixel = 4;
inline constexpr double view_bytes_per_pixel = 40;
inline constexpr double further_view_bytes_per_pixel = 12;
inline constexpr int animation_workers = 4;  // the most animation_outputs starts (pipeline.cpp)
inline constexpr double gif_bytes_per_pixel = 2;
inline constexpr double mp4_bytes_per_pixel = 72;  // x264's lookahead at 4K: measured
// Text shaping (Pango, HarfBuzz): seconds per code point per drawing of the figure, the
// worst measured (a title alternating four scripts); the still figure is drawn at most
// four times (PNG, PDF, SVG, the report's page). A run of combining marks, whose cost
// grows as its square, is bounded in every scalar by the YAML reader (yaml_tree.cpp).
inline constexpr double shaping_seconds_per_code_point = 4e-6;
inline constexpr int still_drawings = 4;

// The pixels of the largest view of a grid on a canvas of width_px × height_px: a box of
// the view's aspect filling its cell (an upper bound: the layout's margins only shrink it).
double view_pixels(const Views& v, double width_px, double height_px);

// Bytes of `count` views of `pixels` each drawn one after the other.
double views_bytes(int count, double pixels);

// Bytes held by an animation of width_px × height_px frames whose `rows` rows are each a
// 3D view beside its ω panel (the attitude and inertia-modulation kinds): every worker's
// frame and views, twice as many finished frames queued for the encoders, and each
// encoder's own.
double row_views_animation_bytes(int rows, double width_px, double height_px,
                                 const std::vector<AnimationFormat>& formats);

// Code points of UTF-8 text (what the shaping estimate counts).
double code_points(std::string_view utf8);

}  // namespace quartic::report
