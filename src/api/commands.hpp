// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The commands of quartic-report as functions (docs/design.md §3, "The command layer"):
// each checks its arguments, computes, and returns the result the command prints, or
// throws UsageError / InputProblems with the message the command prints. The arguments
// are typed values named by their caller (arguments.hpp): the command line (src/cli)
// reads its flags' text into them and prints the results; the Python module (python/)
// casts its keyword arguments into them and returns the results as dicts and numpy
// arrays. Nothing here parses text or writes to stdout or stderr.
//
//   ParamsArgs a;
//   a.equation.sigma = {"sigma", 1.0};
//   a.equation.gamma = {"gamma", -1.0};
//   a.equation.epsilon = {"epsilon", -0.25};
//   a.tol = {"tol"};
//   const report::Json doc = params(a);  // the object `quartic-report params` prints
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "api/arguments.hpp"
#include "api/equation.hpp"
#include "core/rigid_body.hpp"
#include "report/json.hpp"
#include "report/run_events.hpp"

namespace quartic::api {

// --- params ---

struct ParamsArgs {
    EquationArgs equation;
    Param<double> tol{};  // harmonics down to this size relative to the largest, in (0, 1)
};
report::Json params(const ParamsArgs& a);

// --- solve ---

struct SolveArgs {
    EquationArgs equation{.with_state = true};
    TimeArgs times;
    bool rk4 = true;  // false: the series alone (q_rk4, dt and energy_drift NaN)
};

// The series and the RK4 reference at the requested times. The reference is kept to the
// exact motion's region |x| <= (1 + core::rk4_region_margin) extent: from the first time
// it leaves (per direction of time, left_forward / left_backward, NaN when it stays) its
// q_rk4 is NaN (docs/design.md §3). Without the reference (SolveArgs::rk4 false) q_rk4,
// dt, energy_drift, left_forward and left_backward are NaN.
struct Solution {
    std::vector<double> t, q_spectral, q_rk4;
    double dt = 0, energy_drift = 0;
    double extent = 0;
    double left_forward = 0, left_backward = 0;
};
Solution solve(SolveArgs a);  // a.times's list is taken

// --- spacecraft ---

struct SpacecraftArgs {
    Param<std::vector<double>> inertia{}, omega{};
    TimeArgs times;
    bool rk4 = true;  // false: the series alone (rk4, dt and the drifts NaN)
};

// ω(t) from the series beside an RK4 integration of Euler's equations, in the user's
// order of the axes.
struct BodyRates {
    std::vector<double> t;
    std::vector<core::Vec3> spectral, rk4;
    double dt = 0, energy_drift = 0, momentum_drift = 0;  // relative
};
// Without times the object `quartic-report spacecraft` prints, with them the rates.
std::variant<report::Json, BodyRates> spacecraft(const SpacecraftArgs& a);

// --- run and check ---

// What a run or check reports as it goes, and how it stops when its events say so
// (report/run_events.hpp).
using Events = report::RunEvents;
using Cancelled = report::Cancelled;

struct RunArgs {
    std::vector<std::string> files;
    Param<std::filesystem::path> output{};     // the directory (default: the current one)
    Param<std::vector<std::string>> format{};  // png, pdf, svg, gif, mp4, each once
    Param<long long> jobs{};                   // 1 to 256 (default: the cores)
    Param<std::filesystem::path> paper{}, html{};
    bool no_fail = false;
    // The command's SIGINT/SIGTERM/SIGHUP handler that removes the temporaries and exits
    // (io::install_interrupt_cleanup); never inside Python, whose handlers stay.
    bool interrupt_cleanup = false;
};

// The files written, in order, and the comparisons beyond their tolerance.
using RunResult = report::RunResult;

// Some comparison failed its tolerance after every file was written (each given to
// Events::failure): exit status 3, quartic.ComparisonsFailed in Python. Unless no_fail.
class ComparisonsFailed : public std::runtime_error {
public:
    ComparisonsFailed(const std::string& message, RunResult result)
        : std::runtime_error(message), result(std::move(result)) {}
    RunResult result;
};

// `quartic-report run`: checks every argument and file, builds and renders every figure,
// then writes them (docs/design.md §3, `run`).
RunResult run(const RunArgs& a, Events& events);

// `quartic-report check`: each file loaded and its figure built, nothing written; per
// file, its kind when good, else its diagnostics (one per line).
using Checked = report::Checked;
std::vector<Checked> check(const std::vector<std::string>& files, Events& events);

}  // namespace quartic::api
