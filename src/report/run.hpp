// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One run (docs/design.md §3, `run`): experiment files in, their figures, the report PDF
// and the HTML page out. A Run plans (every file read and checked, every output named and
// checked against the inputs and each other), builds and renders every figure in memory,
// and only then writes, through io, so bad input leaves no output. The arguments arrive
// typed and named (api::run translates the command's and the Python module's):
//
//   RunSettings s;
//   s.files = {"figures/wick.yaml"};
//   s.output = {"-o", "reports"};
//   const RunResult written = Run(s).execute(events);
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/pipeline.hpp"
#include "report/run_events.hpp"

namespace quartic::report {

// A run refused before it wrote anything: an argument that cannot apply to these
// experiments (`argument`: one line starting with its name), or bad input (`input`: the
// files' diagnostics and the outputs that would clash, one line each).
class RunRefused : public std::runtime_error {
public:
    enum class Cause { argument, input };
    RunRefused(Cause cause, const std::string& message)
        : std::runtime_error(message), cause(cause) {}
    Cause cause;
};

// A place a run writes, with the name its messages give it ("-o", "outdir").
struct Destination {
    std::string name;
    std::filesystem::path path;
};

struct RunSettings {
    std::vector<std::string> files;          // the experiments, in the run's order
    Destination output{"-o", "."};           // the figures' directory
    std::optional<Destination> paper, html;  // the report PDF, the HTML page
    Formats formats;                         // the default: each YAML's own
    std::string formats_name = "--format";   // for its messages
    unsigned jobs = 1;                       // figures built at once
    bool interrupt_cleanup = false;          // io::install_interrupt_cleanup
};

class Run {
public:
    // Plans the run: loads and checks every file (`-`, standard input, at most once),
    // applies the formats and refuses an output that would replace an input, a special
    // file, a directory or another output of the run. Throws RunRefused; reads, but
    // writes nothing.
    explicit Run(RunSettings settings);

    // Builds and renders every figure, `jobs` at a time, counting them on `events`, then
    // writes each figure's set, the report PDF and the HTML page. Throws RunRefused (a
    // figure the core cannot compute, a bad style sheet) before writing anything,
    // io::Error when a file cannot be written, Cancelled. A failed comparison is in the
    // result, not thrown.
    RunResult execute(RunEvents& events);

private:
    RunSettings settings_;
    std::vector<Experiment> experiments_;
    std::vector<PageFiles> page_files_;  // what the HTML page adds to each figure's set
};

// e's figure (build_experiment), or nullopt with `problems` set to what building it
// refuses, as run and check refuse it: a bad style sheet's diagnostics, or a figure the
// core cannot compute ("FILE: error: expected a figure the core can compute, got ...").
// Any other failure is internal: thrown as std::runtime_error naming the file.
std::optional<Rendered> build_or_refuse(const Experiment& e, std::string& problems);

// `check`: each file loaded and its figure built, nothing written; per file, its kind
// when good, else its diagnostics (one per line). Throws RunRefused (argument) for `-`
// given more than once, before reading any file, as Run does.
std::vector<Checked> check(const std::vector<std::string>& files, RunEvents& events);

}  // namespace quartic::report
