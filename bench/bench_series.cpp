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

void BM_SeriesValue(benchmark::State& state)
{
    const SeriesCase& c = cases[state.range(0)];
    const SpectralSeries series(quartic::core::spectral_params(c.u, c.E), 1e-16);
    constexpr int points = 1024;
    std::vector<double> t(points);
    for (int i = 0; i < points; ++i) t[i] = -50.0 + 100.0 * i / points;
    for (auto _ : state) {
        for (double ti : t) benchmark::DoNotOptimize(series.value(ti));
    }
    const double harmonics = double(series.terms().size());
    state.SetLabel(c.name);
    state.counters["harmonics"] = harmonics;
    state.counters["per_point"] =
        benchmark::Counter(points, benchmark::Counter::kIsIterationInvariantRate |
                                       benchmark::Counter::kInvert);
    state.counters["per_point_harmonic"] =
        benchmark::Counter(points * harmonics, benchmark::Counter::kIsIterationInvariantRate |
                                                   benchmark::Counter::kInvert);
}
BENCHMARK(BM_SeriesValue)->DenseRange(0, 3);

}  // namespace
