// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// From an experiment file to its outputs: build the figure and render NAME.png, NAME.pdf
// and NAME.json in memory (docs/design.md §1: the report layer composes core and plot;
// io writes them), and assemble several of them into one report PDF.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "report/experiment.hpp"
#include "report/figures/built_figure.hpp"
#include "report/kinds/animation.hpp"

namespace quartic::report {

// The files a run writes. By default NAME.png, NAME.pdf and the animations each
// experiment's YAML asks for (`animation`); --format names the whole set instead, its
// animation formats then written for every experiment that animates
// (kinds/animation.hpp).
struct Formats {
    bool png = true;
    bool pdf = true;
    bool svg = false;
    std::optional<std::vector<AnimationFormat>> animation;  // nullopt: each YAML's own
};

// The experiment as the run writes it: --format's animation formats replace its own.
// Throws std::invalid_argument when they cannot apply (mp4 with an odd side).
void apply_formats(Experiment& e, const Formats& formats);

// The names of the files render_outputs will give for e (after apply_formats), in order.
std::vector<std::string> output_names(const Experiment& e, const Formats& formats);

struct Rendered {
    Experiment experiment;
    BuiltFigure built;
};

// The figure of one experiment, drawn in its style sheet (the paper style when the
// experiment names none) at its size and dpi. Throws InputError for a bad style sheet.
Rendered build_experiment(const Experiment& e);

// NAME.json: the experiment's identity, the figure's data and its metrics; figure_json
// is the document's text.
Json figure_document(const Rendered& r);
std::string figure_json(const Rendered& r);

struct OutputFile {
    std::string name;  // NAME.png, NAME.pdf, NAME.json
    std::string bytes;
};

// Called after each animation frame is encoded (a progress bar counts them; any thread).
using FrameDone = std::function<void()>;

// NAME.gif and NAME.mp4 of an experiment that asks for them (the registry's
// animation_info, animation_names), in the order asked; empty for every other. Each
// frame is drawn once (BuiltFigure::animation) and fed to each writer
// (video::AnimationWriter: video::GifEncoder, video::Mp4Encoder with H.264 yuv420p, its
// libav* module loaded on first use), so the clip is never held whole; frame_done is
// called after each. Frames are drawn on `workers` threads (0: one more than the cores,
// at most 4), the bytes the same for any count. render_outputs appends them to its outputs. Throws
// what the writers throw.
std::vector<OutputFile> animation_outputs(const Rendered& r, const FrameDone& frame_done = {},
                                          int workers = 0);

// A number of the validation tables (report PDF, HTML page): three significant digits
// with true minus signs, "0" for zero.
std::string metric_number(double x);

// NAME.png, NAME.pdf and NAME.svg of one figure, each alone, in memory: the bytes
// render_outputs gives for them.
OutputFile render_png(const Rendered& r);
OutputFile render_pdf(const Rendered& r);
OutputFile render_svg(const Rendered& r);

// The pixels that NAME.png encodes: 4 bytes a pixel R, G, B, A (straight alpha, the
// colours unpremultiplied rounding to nearest as the PNG encoder does), rows top to
// bottom.
struct Pixels {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};
Pixels png_pixels(const Rendered& r);

// The requested files of one figure as separate jobs, in the order of output_names: the
// PNG, the PDF, the SVG, the JSON, then the animations together (their frames drawn once
// for every format). Each job renders in memory and may run on any thread, beside the
// others (they only read r, which must outlive them). A job that draws the figure into a
// raster (the PNG, the poster, the animation's frames) says so: a run draws one raster at
// a time, into one kept storage, and one animation at a time, whose frame workers fill
// the cores alone and share the GL contexts kept for its frames (docs/design.md §4).
struct OutputJob {
    std::function<std::vector<OutputFile>()> render;
    bool draws_raster = false;
};
std::vector<OutputJob> output_jobs(const Rendered& r, Formats formats,
                                   const FrameDone& frame_done = {});

// Every requested file of one figure, rendered in memory, one job after another: nothing
// is written yet, so a failure while rendering leaves no partial output.
std::vector<OutputFile> render_outputs(const Rendered& r, Formats formats,
                                       const FrameDone& frame_done = {});

// The files a run's HTML page adds to a figure's (docs/design.md §3, "The HTML page"), in
// the figure's directory: NAME.yaml, the experiment's bytes as read (at most 1 MiB), so
// that the folder holds every file the page links; NAME.poster.png, the animation's first
// frame with the PNG's provenance, the poster of its video, when it is written as MP4.
struct PageFiles {
    bool experiment = false;
    bool poster = false;
};
std::string experiment_copy_name(const Experiment& e);
std::string poster_name(const Experiment& e);
// Whether e (after apply_formats) has an MP4 to give a poster.
bool writes_mp4(const Experiment& e);
std::vector<std::string> page_output_names(const Experiment& e, PageFiles files);
// Throws what drawing the frame throws.
std::vector<OutputFile> page_outputs(const Rendered& r, PageFiles files);

// The report: a first page with every validation metric (case, max error, energy
// drift, pass/fail against the experiment's tolerance), then one page per figure with
// its caption; the bytes of the PDF.
std::string report_pdf(const std::vector<const Rendered*>& figures);

}  // namespace quartic::report
