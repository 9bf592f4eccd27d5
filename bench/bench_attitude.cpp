// SPDX-License-Identifier: BSD-3-Clause
// The 3D attitude views (issue: the flip you can see), from figures/attitude-flip.yaml:
//   BM_AttitudeFrame3D   one 800 x 600 view of the T-handle with 4x MSAA, after warm-up
//                        (the GL module loaded and the context made by the first
//                        iteration, which the measurement discards): target 10 ms;
//   BM_AttitudeClip      the 120-frame, one-period, 960 x 540 animation (each frame the
//                        3D body and the ω(t) panel, drawn and encoded) as MP4 only and as
//                        GIF only: targets 1.5 s and 3 s on the 2-core machine.
// `cpu_s` and `cpu_ms` are the process's CPU time per iteration over all threads (llvmpipe
// rasterizes on two, x264 encodes on two): less sensitive than the time to a busy machine.
#include <benchmark/benchmark.h>

#include <string>

#include <sys/resource.h>

#include "render3d/renderer.hpp"
#include "report/experiment.hpp"
#include "report/kinds/attitude/view.hpp"
#include "report/pipeline.hpp"

namespace {

using namespace quartic;

const std::string flip = QUARTIC_FIGURES "/attitude-flip.yaml";

double process_cpu_seconds() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    auto s = [](timeval t) { return double(t.tv_sec) + double(t.tv_usec) / 1e6; };
    return s(u.ru_utime) + s(u.ru_stime);
}

void BM_AttitudeFrame3D(benchmark::State& state) {
    const report::Experiment e = report::load_experiment(flip);
    const auto& spec = std::get<report::AttitudeSpec>(e.spec);
    const report::detail::AttitudeSolution s(spec.bodies.front());
    report::detail::ViewSettings view{spec.azimuth, spec.elevation, spec.trail, 800.0 / 600, {}};
    const double T = spec.bodies.front().T;
    view.camera = report::detail::fit_camera(s, view, T);
    const auto R = s.attitude.rotation(0.3 * T);
    const auto times = report::detail::trail_times(s, 0.3 * T);
    const plot::Style style = report::build_experiment(e).built.figure.style;
    const auto scene = report::detail::attitude_scene(
        s, R, report::detail::tip_path(s, spec.trail, times), view, style);
    const render3d::RenderOptions options{800, 600, 4};
    benchmark::DoNotOptimize(render3d::render(scene, options).rgba.data());  // warm-up
    const double cpu0 = process_cpu_seconds();
    for (auto _ : state) benchmark::DoNotOptimize(render3d::render(scene, options).rgba.data());
    state.counters["cpu_ms"] = 1e3 * (process_cpu_seconds() - cpu0) / double(state.iterations());
}

void BM_AttitudeClip(benchmark::State& state, report::AnimationFormat format) {
    report::Experiment e = report::load_experiment(flip);
    report::set_animation(e, {format});
    const report::Rendered r = report::build_experiment(e);
    std::size_t bytes = 0;
    const double cpu0 = process_cpu_seconds();
    for (auto _ : state) bytes = report::animation_outputs(r).front().bytes.size();
    state.counters["cpu_s"] = (process_cpu_seconds() - cpu0) / double(state.iterations());
    state.counters["MB"] = double(bytes) / 1e6;
    state.counters["frames"] = report::animation_frame_count(e);
}

}  // namespace

BENCHMARK(BM_AttitudeFrame3D)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_AttitudeClip, mp4, quartic::report::AnimationFormat::mp4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_AttitudeClip, gif, quartic::report::AnimationFormat::gif)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
