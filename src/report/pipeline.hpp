#pragma once
// From an experiment file to its outputs: build the figure, render it, write
// NAME.png, NAME.pdf and NAME.json (docs/design.md §1: the report layer composes core and
// plot), and assemble several of them into one report PDF.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plot/file.hpp"
#include "report/experiment.hpp"
#include "report/figures/built_figure.hpp"
#include "report/kinds/attitude.hpp"

namespace quartic::report {

// The files a run writes. By default NAME.png, NAME.pdf and the animations each
// experiment's YAML asks for (`animation`); --format names the whole set instead, its
// animation formats then written for every experiment that animates (kind attitude).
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

// NAME.json: the experiment's identity, the figure's data and its metrics.
std::string figure_json(const Rendered& r);

struct OutputFile {
    std::string name;  // NAME.png, NAME.pdf, NAME.json
    std::string bytes;
};

// Called after each animation frame is encoded (a progress bar counts them; any thread).
using FrameDone = std::function<void()>;

// The animations render_outputs will write for e: their size, frames and rate (nullopt
// when it has none; defined beside the animations, figures/attitude_animation.cpp).
struct AnimationInfo {
    int width = 0, height = 0;  // pixels
    int frames = 0, fps = 0;
};
std::optional<AnimationInfo> animation_info(const Experiment& e);
int animation_frame_count(const Experiment& e);  // 0 when it has none

// A number of the validation tables (report PDF, HTML page): three significant digits
// with true minus signs, "0" for zero.
std::string metric_number(double x);

// Every requested file of one figure, rendered in memory: nothing is written yet, so a
// failure while rendering leaves no partial output.
std::vector<OutputFile> render_outputs(const Rendered& r, Formats formats,
                                       const FrameDone& frame_done = {});

// Writes the files into dir as a set: all to temporaries first, then renamed into place
// with SIGINT/SIGTERM held off (plot::write_files_atomic), so one figure's files appear
// together.
void write_files(const std::vector<OutputFile>& files, const std::filesystem::path& dir);

// The report: a first page with every validation metric (case, max error, energy
// drift, pass/fail against the experiment's tolerance), then one page per figure with
// its caption. Written atomically.
void write_report_pdf(const std::vector<Rendered>& figures, const std::filesystem::path& file);

// The output directories of a run, locked while it writes (a concurrent run into one of
// them waits: sets never mix) and cleared of the temporaries a killed run left there.
// Each directory must exist; give each once.
class OutputDirectories {
public:
    explicit OutputDirectories(const std::vector<std::filesystem::path>& dirs);

private:
    std::vector<plot::DirectoryLock> locks_;
};

// From here SIGINT, SIGTERM and SIGHUP remove the temporaries being written and exit
// with 128 + the signal (130, 143, 129). Call before threads start.
void install_interrupt_cleanup();

}  // namespace quartic::report
