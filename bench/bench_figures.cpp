// SPDX-License-Identifier: BSD-3-Clause
// The paper's figures end to end: read the experiment, build the figure, render PNG
// (150 dpi) and PDF in memory, as `quartic-report run` does, with 1 or 2 threads.
// Targets: the four figures of fig1/validation/separatrix/wick in at most 0.15 s wall
// together (issue: figures), the five with fig2-spacecraft in at most 0.17 s (issue:
// spacecraft). Peak memory is measured on the command itself (bench_run.cpp): here it
// would include every benchmark run before.
#include <benchmark/benchmark.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "paper_figures.hpp"

#include "plot/png.hpp"
#include "plot/render.hpp"
#include "report/experiment.hpp"
#include "report/pipeline.hpp"

namespace {

using quartic::bench::paper_figures;

std::size_t render_one(const std::string& file) {
    const auto experiment = quartic::report::load_experiment(file);
    const auto rendered = quartic::report::build_experiment(experiment);
    std::size_t bytes = 0;
    for (const auto& f : quartic::report::render_outputs(rendered, {})) bytes += f.bytes.size();
    return bytes;
}

void BM_PaperFigures(benchmark::State& state) {
    const unsigned threads = static_cast<unsigned>(state.range(0));
    const std::size_t count = static_cast<std::size_t>(state.range(1));  // the first count
    for (auto _ : state) {
        std::atomic<std::size_t> next{0}, bytes{0};
        auto worker = [&] {
            for (std::size_t i; (i = next++) < count;) bytes += render_one(paper_figures[i]);
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
        worker();
        for (auto& t : pool) t.join();
        benchmark::DoNotOptimize(bytes.load());
    }
    state.counters["figures"] = double(count);
}
BENCHMARK(BM_PaperFigures)
    ->ArgsProduct({{1, 2}, {4, 5}})
    ->ArgNames({"threads", "figures"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The PNG encoder alone on the five paper figures' rasters (drawn once, outside the
// timing): the libdeflate stream and the chunks, as render_png_bytes writes them.
void BM_EncodePng(benchmark::State& state) {
    std::vector<quartic::plot::Raster> rasters;
    for (const std::string& file : paper_figures) {
        const auto rendered =
            quartic::report::build_experiment(quartic::report::load_experiment(file));
        rasters.push_back(quartic::plot::render_raster(rendered.built.figure));
    }
    std::size_t bytes = 0;
    for (auto _ : state)
        for (const auto& r : rasters) bytes += quartic::plot::encode_png(r, 150).size();
    benchmark::DoNotOptimize(bytes);
    state.counters["figures"] = double(rasters.size());
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond)->UseRealTime();

// One figure end to end, as above: wick-pairs (PNG + PDF, target 0.3 s, issue: Wick pairs),
// the attitude filmstrips (3D panels), and attitude-flip with its GIF and MP4.
void BM_Figure(benchmark::State& state, const std::string& file) {
    for (auto _ : state) benchmark::DoNotOptimize(render_one(file));
}
BENCHMARK_CAPTURE(BM_Figure, wick_pairs, std::string(QUARTIC_FIGURES "/wick-pairs.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Figure, attitude_spacecraft,
                  std::string(QUARTIC_FIGURES "/attitude-spacecraft.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The geometry figures (issue: 3D views of the geometry behind the spectra), target 0.5 s
// each.
BENCHMARK_CAPTURE(BM_Figure, polhodes, std::string(QUARTIC_FIGURES "/polhodes.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Figure, spectral_landscape,
                  std::string(QUARTIC_FIGURES "/spectral-landscape.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Two motifs, one structure (issue: the second motif): six series against RK4, two of
// them beside their separatrix.
BENCHMARK_CAPTURE(BM_Figure, motifs, std::string(QUARTIC_FIGURES "/motifs.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Figure, attitude_flip_with_animations,
                  std::string(QUARTIC_FIGURES "/attitude-flip.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
