// SPDX-License-Identifier: BSD-3-Clause
// The command users run: `quartic-report run` on the five paper figures (PNG at 150 dpi,
// PDF and JSON written to a temporary folder), and on the resonance and inertia-modulation
// figures, each spawned as its own process so that its peak resident memory is its own
// (counter peak_rss_MB, in MiB from wait4; target 30 MB for the five paper figures, 28.6
// MiB). This binary holds nothing else: wait4 also counts the parent's own peak at the
// spawn.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "paper_figures.hpp"

extern char** environ;

namespace {

using quartic::bench::paper_figures;

// Runs the command and returns its peak resident set in MB; adds its CPU time (user + sys,
// every thread) in seconds to *cpu if given.
double run_command(std::vector<std::string> args, double* cpu = nullptr) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
        throw std::runtime_error("cannot start " + args[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(args[0] + " failed");
    auto seconds = [](timeval t) { return double(t.tv_sec) + double(t.tv_usec) / 1e6; };
    if (cpu != nullptr) *cpu += seconds(usage.ru_utime) + seconds(usage.ru_stime);
    return usage.ru_maxrss / 1024.0;  // KiB on Linux
}

void BM_RunCommand(benchmark::State& state) {
    const auto out = std::filesystem::temp_directory_path() / "quartic-bench-run";
    std::filesystem::create_directories(out);
    std::vector<std::string> args{QUARTIC_CLI, "run"};
    args.insert(args.end(), paper_figures.begin(), paper_figures.end());
    for (const char* a : {"-o", out.c_str(), "--format", "png,pdf", "--quiet", "--jobs"})
        args.emplace_back(a);
    args.push_back(std::to_string(state.range(0)));
    double peak = 0;
    for (auto _ : state) peak = std::max(peak, run_command(args));
    std::filesystem::remove_all(out);
    state.counters["figures"] = double(paper_figures.size());
    state.counters["peak_rss_MB"] = peak;
}
BENCHMARK(BM_RunCommand)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One figure of figures/ alone, as a process, PNG and PDF (or `formats`) written (no
// animation unless `formats` names one).
void run_figure_alone(benchmark::State& state, const std::string& name,
                      const char* formats = "png,pdf") {
    const auto out = std::filesystem::temp_directory_path() / ("quartic-bench-" + name);
    std::filesystem::create_directories(out);
    std::vector<std::string> args{QUARTIC_CLI, "run", QUARTIC_FIGURES "/" + name + ".yaml"};
    for (const char* a : {"-o", out.c_str(), "--format", formats, "--quiet", "--jobs", "2"})
        args.emplace_back(a);
    double peak = 0, cpu = 0;
    for (auto _ : state) peak = std::max(peak, run_command(args, &cpu));
    std::filesystem::remove_all(out);
    state.counters["peak_rss_MB"] = peak;
    state.counters["cpu_s"] = cpu / double(state.iterations());  // steadier than wall when busy
}

// figures/resonance.yaml (target 0.5 s): seven drives' sweeps from the exact series and
// their fourteen RK4 references from rest, run on the figure's own threads.
void BM_RunResonance(benchmark::State& state) { run_figure_alone(state, "resonance"); }
BENCHMARK(BM_RunResonance)->Unit(benchmark::kMillisecond)->UseRealTime();

// figures/inertia-modulation.yaml without its animation (target 1 s; --format png,pdf
// writes none): three rows of modulated RK4 with the attitude, the taxonomy of every
// sample, RK4's flip interval after each segment that still flips, and the filmstrip's
// nine 3D views (the PDF's at its print resolution).
void BM_RunInertiaModulation(benchmark::State& state) {
    run_figure_alone(state, "inertia-modulation");
}
BENCHMARK(BM_RunInertiaModulation)->Unit(benchmark::kMillisecond)->UseRealTime();

// The two 3D figures as processes, PNG and PDF (target 0.3 s each): two views each, drawn
// once by llvmpipe at the PNG's 150 dpi, the PDF embedding the same pixels.
void BM_RunPolhodes(benchmark::State& state) { run_figure_alone(state, "polhodes"); }
BENCHMARK(BM_RunPolhodes)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_RunSpectralLandscape(benchmark::State& state) {
    run_figure_alone(state, "spectral-landscape");
}
BENCHMARK(BM_RunSpectralLandscape)->Unit(benchmark::kMillisecond)->UseRealTime();

// figures/attitude-flip.yaml's animation alone, GIF + MP4 (target 1.25 s, 1.5 times
// faster than 6568639's 1.9 s; issue's ratio against the mplot3d peer: 15x): 120 frames of
// 960 x 540 drawn on the frame workers, each prepared for both writers there, and encoded
// in order. Peak memory at most 250 MB.
void BM_RunAttitudeFlipAnimation(benchmark::State& state) {
    run_figure_alone(state, "attitude-flip", "gif,mp4");
}
BENCHMARK(BM_RunAttitudeFlipAnimation)->Unit(benchmark::kMillisecond)->UseRealTime();

// One small 2D figure, its PNG alone (target 30 ms): mostly the program's start-up
// (dynamic linking, fontconfig, Pango).
void BM_RunSmallFigure(benchmark::State& state) { run_figure_alone(state, "figS1-wick", "png"); }
BENCHMARK(BM_RunSmallFigure)->Unit(benchmark::kMillisecond)->UseRealTime();

// Every figure of figures/ with the report PDF and the HTML page, as `make reports`
// makes them (target 1.5 s).
void BM_RunAllFigures(benchmark::State& state) {
    const auto out = std::filesystem::temp_directory_path() / "quartic-bench-all";
    std::filesystem::create_directories(out);
    std::vector<std::string> args{QUARTIC_CLI, "run"};
    for (const auto& f : std::filesystem::directory_iterator(QUARTIC_FIGURES))
        if (f.path().extension() == ".yaml") args.push_back(f.path().string());
    std::sort(args.begin() + 2, args.end());
    const std::vector<std::string> options{"-o",      out.string(),
                                           "--paper", (out / "paper.pdf").string(),
                                           "--html",  (out / "index.html").string(),
                                           "--quiet", "--jobs",
                                           "2"};
    args.insert(args.end(), options.begin(), options.end());
    double peak = 0;
    for (auto _ : state) peak = std::max(peak, run_command(args));
    std::filesystem::remove_all(out);
    state.counters["peak_rss_MB"] = peak;
}
BENCHMARK(BM_RunAllFigures)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
