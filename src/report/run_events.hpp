// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a run or a check tells its caller (report/run.hpp): events as it goes, the files
// it wrote and the problems it found at the end. Light, for the command layer's header.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quartic::report {

// What a run or check reports as it goes. The command prints the lines and draws its
// progress bar from the counts; every member has a default that does nothing.
class RunEvents {
public:
    virtual ~RunEvents() = default;
    // Building starts: `figures` in all, `frames` animation frames among them.
    virtual void started(long figures, long frames) { (void)figures, (void)frames; }
    virtual void figure_done() noexcept {}
    virtual void frame_done() noexcept {}
    virtual void finished() noexcept {}  // every figure built (and rendered)
    // A line of progress ("rendered FILE -> ..."), which --quiet silences.
    virtual void progress(std::string_view line) { (void)line; }
    // A comparison beyond its tolerance, `FILE: CASE: VALUE vs tolerance TOL`.
    virtual void failure(std::string_view line) { (void)line; }
    // A fault of a figure's layout, `FILE: panel P: 'label' overlaps 'label'`
    // (report/layout_warnings.hpp); the figure is still written.
    virtual void warning(std::string_view line) { (void)line; }
    // True once the run should stop (the Python module's Ctrl-C; any thread may ask):
    // a run asks between figures, animation frames and sets of files, and while it waits
    // for a directory, and then throws Cancelled, leaving no temporary.
    virtual bool cancelled() const noexcept { return false; }
};

// A run stopped because its events said cancelled(); sets already written stay.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("the run was cancelled") {}
};

struct RunResult {
    std::vector<std::filesystem::path> written;  // every file, in the order written
    std::vector<std::string> failures;           // as given to RunEvents::failure
    std::vector<std::string> warnings;           // as given to RunEvents::warning
};

// One file of `check`.
struct Checked {
    std::string file;
    std::string kind;                   // when good
    std::string problems;               // "" when good
    std::vector<std::string> warnings;  // the layout's faults (RunEvents::warning)
};

}  // namespace quartic::report
