// SPDX-License-Identifier: BSD-3-Clause
// The HTML page of `make reports` (report/html.hpp): every figures/*.yaml built once,
// then the page made from them, as `run --html` does
// after the figures are written. Target: at most 10 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "report/experiment.hpp"
#include "report/html.hpp"
#include "report/pipeline.hpp"

namespace {

using namespace quartic::report;

void BM_ReportHtml(benchmark::State& state) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(QUARTIC_FIGURES))
        if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<Rendered> rendered;
    for (const auto& f : files) rendered.push_back(build_experiment(load_experiment(f)));
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::vector<PageFigure> figures;
        for (const Rendered& r : rendered) {
            PageFigure p{&r, output_names(r.experiment, {}), r.experiment.sha256};
            for (std::string& n : page_output_names(r.experiment, {true, writes_mp4(r.experiment)}))
                p.files.push_back(std::move(n));
            figures.push_back(std::move(p));
        }
        bytes = report_html(figures, "reports/index.html", {"bench", "reports"}).size();
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["figures"] = double(rendered.size());
    state.counters["kB"] = double(bytes) / 1e3;
}

}  // namespace

BENCHMARK(BM_ReportHtml)->Unit(benchmark::kMillisecond)->UseRealTime();
