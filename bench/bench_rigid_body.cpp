// SPDX-License-Identifier: BSD-3-Clause
// The spectral rigid body: ω(t) per time point, and building a body.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rigid_body.hpp"

namespace {

using quartic::core::TorqueFreeBody;
using quartic::core::Vec3;

struct BodyCase {
    const char* name;
    Vec3 I, w0;
};
// A generic body; the paper's spacecraft at T = 16 (C1/C3 - 1 = 5e-3); a body within
// 1e-4 of the Dzhanibekov separatrix; a symmetric top.
const BodyCase cases[] = {
    {"generic", {3, 2, 1}, {1.0, 0.5, -0.7}},
    {"spacecraft_T16", {8, 5, 3}, {1.0, 0.0, 1.99458144721857}},
    {"near_separatrix", {1.5, 4.0, 2.5}, {0.19898753829313132, 0.1, -2.0}},
    {"symmetric_top", {2, 2, 1}, {0.3, -0.4, 1.5}},
};

void BM_BodyOmega(benchmark::State& state) {
    const BodyCase& c = cases[state.range(0)];
    const TorqueFreeBody body(c.I, c.w0);
    constexpr int points = 1024;
    std::vector<double> t(points);
    for (int i = 0; i < points; ++i) t[i] = -50.0 + 100.0 * i / points;
    for (auto _ : state) {
        for (double ti : t) benchmark::DoNotOptimize(body.omega(ti));
    }
    std::size_t harmonics = 0;
    for (const auto& a : body.axes()) harmonics += a.harmonics.size();
    state.SetLabel(c.name);
    state.counters["harmonics"] = double(harmonics);
    state.counters["per_point"] = benchmark::Counter(
        points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BodyOmega)->DenseRange(0, 3);

void BM_BodyConstruct(benchmark::State& state) {
    const BodyCase& c = cases[state.range(0)];
    for (auto _ : state) benchmark::DoNotOptimize(TorqueFreeBody(c.I, c.w0).T());
    state.SetLabel(c.name);
}
BENCHMARK(BM_BodyConstruct)->DenseRange(0, 3);

}  // namespace
