// SPDX-License-Identifier: BSD-3-Clause
// RK4 references: steps per second for the 1D quartic (plain double and, near a
// separatrix, compensated summation) and for Euler's equations.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rigid_body.hpp"
#include "core/rk4.hpp"

namespace {

using quartic::core::Quartic;

void run_quartic(benchmark::State& state, const Quartic& u, double x0) {
    constexpr double dt = 1e-3;
    constexpr double steps = 1e6;
    const std::vector<double> times{steps * dt};
    bool compensated = false;
    for (auto _ : state) {
        const auto tr = quartic::core::rk4_quartic(u, x0, 0.0, times, dt);
        compensated = tr.compensated;
        benchmark::DoNotOptimize(tr.x[0]);
    }
    state.SetLabel(compensated ? "compensated" : "plain double");
    state.counters["steps_per_s"] =
        benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
}

// (+1,+1) at E = 1: far from any separatrix, plain double state.
void BM_RK4QuarticPlain(benchmark::State& state) { run_quartic(state, {0.5, 1.0}, 0.8556); }
// (+1,-1) at E ~ -4e-3: within 0.1 of the barrier height, compensated.
void BM_RK4QuarticCompensated(benchmark::State& state) { run_quartic(state, {0.5, -1.0}, 1.4128); }
BENCHMARK(BM_RK4QuarticPlain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RK4QuarticCompensated)->Unit(benchmark::kMillisecond);

void BM_RK4RigidBody(benchmark::State& state) {
    constexpr double dt = 1e-3;
    constexpr double steps = 1e6;
    const std::vector<double> times{steps * dt};
    for (auto _ : state) {
        const auto tr = quartic::core::rk4_rigid_body({3, 2, 1}, {1.0, 0.5, -0.7}, times, dt);
        benchmark::DoNotOptimize(tr.omega[0]);
    }
    state.counters["steps_per_s"] =
        benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RK4RigidBody)->Unit(benchmark::kMillisecond);

}  // namespace
