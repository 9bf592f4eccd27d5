// SPDX-License-Identifier: BSD-3-Clause
// Series evaluation (core::SpectralSeries::value, Clenshaw): time per point per harmonic.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/series.hpp"

namespace {

using quartic::core::Quartic;
using quartic::core::SpectralSeries;

// Motions whose series carry from a few to ~90 harmonics at tol = 1e-16:
// (+1,+1) far from a separatrix, (+1,-1) trapped (even_dc) and crossing (odd) near
// E = 0, (-1,+1) (sine) near its barrier top.
struct SeriesCase {
    const char* name;
    Quartic u;
    double E;
};
const SeriesCase cases[] = {
    {"p1p1_E1", {0.5, 1.0}, 1.0},
    {"p1m1_trapped_E-1e-3", {0.5, -1.0}, -1e-3},
    {"p1m1_crossing_E1e-6", {0.5, -1.0}, 1e-6},
    {"m1p1_E0.5-1e-8", {-0.5, 1.0}, 0.5 - 1e-8},
};

constexpr int points = 1024;

std::vector<double> sample_times() {
    std::vector<double> t(points);
    for (int i = 0; i < points; ++i) t[i] = -50.0 + 100.0 * i / points;
    return t;
}

void label(benchmark::State& state, const SeriesCase& c, const SpectralSeries& series) {
    const double harmonics = double(series.terms().size());
    state.SetLabel(c.name);
    state.counters["harmonics"] = harmonics;
    const auto per = benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;
    state.counters["per_point"] = benchmark::Counter(points, per);
    state.counters["per_point_harmonic"] = benchmark::Counter(points * harmonics, per);
}

// One point per call (SpectralSeries::value): the latency of one recurrence.
void BM_SeriesValue(benchmark::State& state) {
    const SeriesCase& c = cases[state.range(0)];
    const SpectralSeries series(quartic::core::spectral_params(c.u, c.E), 1e-16);
    const std::vector<double> t = sample_times();
    for (auto _ : state) {
        for (double ti : t) benchmark::DoNotOptimize(series.value(ti));
    }
    label(state, c, series);
}
BENCHMARK(BM_SeriesValue)->DenseRange(0, 3);

// The same points through SpectralSeries::values (four per recurrence), as the figures
// sample their lines.
void BM_SeriesValues(benchmark::State& state) {
    const SeriesCase& c = cases[state.range(0)];
    const SpectralSeries series(quartic::core::spectral_params(c.u, c.E), 1e-16);
    const std::vector<double> t = sample_times();
    std::vector<double> q(points);
    for (auto _ : state) {
        series.values(t, q);
        benchmark::DoNotOptimize(q.data());
        benchmark::ClobberMemory();
    }
    label(state, c, series);
}
BENCHMARK(BM_SeriesValues)->DenseRange(0, 3);

}  // namespace
