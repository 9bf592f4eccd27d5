// The paper's figures end to end: read the experiment, build the figure, render PNG
// (150 dpi) and PDF in memory, as `quartic-report run` does, with 1 or 2 threads.
// Targets: the four figures of fig1/validation/separatrix/wick in at most 0.15 s wall
// together (issue: figures), the five with fig2-spacecraft in at most 0.17 s (issue:
// spacecraft), peak memory at most 40 MB (counter peak_rss_MB).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "report/experiment.hpp"
#include "report/pipeline.hpp"

namespace {

const std::vector<std::string> paper_figures = {
    QUARTIC_FIGURES "/fig1-archetypes.yaml",
    QUARTIC_FIGURES "/validation-oscillatory.yaml",
    QUARTIC_FIGURES "/validation-separatrix.yaml",
    QUARTIC_FIGURES "/figS1-wick.yaml",
    QUARTIC_FIGURES "/fig2-spacecraft.yaml",
};

std::size_t render_one(const std::string& file) {
    const auto experiment = quartic::report::load_experiment(file);
    const auto rendered = quartic::report::build_experiment(experiment);
    std::size_t bytes = 0;
    for (const auto& f : quartic::report::render_outputs(rendered, {})) bytes += f.bytes.size();
    return bytes;
}

double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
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
    state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_PaperFigures)
    ->ArgsProduct({{1, 2}, {4, 5}})
    ->ArgNames({"threads", "figures"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
