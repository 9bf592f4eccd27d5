// SPDX-License-Identifier: BSD-3-Clause
// Animation writers: 120 frames of 960x540 busy synthetic content (moving gradients,
// discs, bars and lines, drawn with plain loops) encoded as MP4 (video::Mp4Encoder,
// libx264 ultrafast, CRF 20) and as GIF (video::GifEncoder). Targets: 120 frames in at most
// 1.5 s as MP4 and 3 s as GIF, not counting drawing them, which BM_AnimationFrames
// measures alone (the encoders pause the clock while a frame is drawn). The clip
// benchmarks also report `cpu_s`, the process's CPU time per clip over all threads
// (x264 runs two), drawing included: on a busy machine it is the steadier number.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include <sys/resource.h>

#include "video/gif.hpp"
#include "plot/raster.hpp"
#include "video/mp4.hpp"

namespace {

constexpr int W = 960, H = 540, frames = 120, fps = 30;

// sin as 0..255 over a period of 1024 steps.
const std::array<std::uint8_t, 1024> wave = [] {
    std::array<std::uint8_t, 1024> t{};
    for (int i = 0; i < 1024; ++i)
        t[std::size_t(i)] = std::uint8_t(std::lround(127.5 + 127.5 * std::sin(i * M_PI / 512)));
    return t;
}();

std::uint8_t w(int i) { return wave[std::size_t(i & 1023)]; }

void fill_rect(quartic::plot::Raster& r, int x0, int y0, int x1, int y1, std::uint32_t c) {
    for (int y = std::max(0, y0); y < std::min(H, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(W, x1); ++x) r.at(x, y) = c;
}

// Frame t: two travelling colour waves, 12 discs on Lissajous paths, 6 sliding bars and
// a fan of sweeping lines: every pixel changes every frame.
void draw_frame(quartic::plot::Raster& r, int t) {
    for (int y = 0; y < H; ++y) {
        std::uint32_t* row = &r.pixels[std::size_t(y) * W];
        const int g = w(3 * y - 7 * t);
        for (int x = 0; x < W; ++x)
            row[x] = 0xff000000u | std::uint32_t(w(2 * x + 9 * t)) << 16 | std::uint32_t(g) << 8 |
                     std::uint32_t(w(x + y + 5 * t));
    }
    for (int k = 0; k < 12; ++k) {
        const int cx = W / 2 + (W / 2 - 60) * (w(t * (k + 3) + 90 * k) - 128) / 128;
        const int cy = H / 2 + (H / 2 - 60) * (w(t * (k + 5) / 2 + 256 + 70 * k) - 128) / 128;
        const int rad = 20 + 4 * k;
        const std::uint32_t c = quartic::plot::argb32(w(80 * k), w(80 * k + 341), w(80 * k + 682));
        for (int y = std::max(0, cy - rad); y < std::min(H, cy + rad); ++y)
            for (int x = std::max(0, cx - rad); x < std::min(W, cx + rad); ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) < rad * rad) r.at(x, y) = c;
    }
    for (int k = 0; k < 6; ++k) {
        const int x0 = (t * (4 + 3 * k) + 150 * k) % (W + 200) - 100;
        fill_rect(r, x0, 40 + 80 * k, x0 + 120, 60 + 80 * k, quartic::plot::argb32(20, 20, 20));
    }
    for (int k = 0; k < 16; ++k) {  // lines from the bottom centre, sweeping
        const double a = M_PI * (k + 0.05 * t) / 16;
        for (int s = 0; s < 500; ++s) {
            const int x = W / 2 + int(s * std::cos(a)), y = H - 1 - int(s * std::sin(a) / 2);
            if (x >= 0 && x < W && y >= 0 && y < H) r.at(x, y) = 0xffffffffu;
        }
    }
}

void BM_AnimationFrames(benchmark::State& state) {
    quartic::plot::Raster frame(W, H);
    for (auto _ : state) {
        for (int t = 0; t < frames; ++t) draw_frame(frame, t);
        benchmark::DoNotOptimize(frame.pixels.data());
    }
    state.counters["s_per_frame"] =
        benchmark::Counter(double(frames) * double(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// User + system CPU time of the process, all threads, in seconds.
double process_cpu_seconds() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    auto s = [](timeval t) { return double(t.tv_sec) + double(t.tv_usec) / 1e6; };
    return s(u.ru_utime) + s(u.ru_stime);
}

template <class Encode>
void encode_clip(benchmark::State& state, Encode encode) {
    quartic::plot::Raster frame(W, H);
    std::size_t bytes = 0;
    const double cpu0 = process_cpu_seconds();
    for (auto _ : state) bytes = encode(state, frame);
    state.counters["cpu_s"] = (process_cpu_seconds() - cpu0) / double(state.iterations());
    state.counters["MB"] = double(bytes) / 1e6;
}

// The clip as MP4 with these options; the file's size.
std::size_t mp4_clip(benchmark::State& s, quartic::plot::Raster& frame,
                     const quartic::video::Mp4Options& options) {
    quartic::video::Mp4Encoder mp4(W, H, fps, options);
    for (int t = 0; t < frames; ++t) {
        s.PauseTiming();
        draw_frame(frame, t);
        s.ResumeTiming();
        mp4.add({frame.pixels.data(), frame.width, frame.height, frame.stride()});
    }
    return mp4.finish().size();
}

void BM_Mp4_120Frames(benchmark::State& state) {
    encode_clip(state, [](benchmark::State& s, quartic::plot::Raster& frame) {
        return mp4_clip(s, frame, {});
    });
}

// The size/time curve behind Mp4Options' preset and CRF (docs/design.md §4): the same
// clip at each x264 preset (argument 0: veryfast, superfast, ultrafast) and CRF
// (argument 1).
void BM_Mp4_Preset(benchmark::State& state) {
    static const char* const presets[] = {"veryfast", "superfast", "ultrafast"};
    quartic::video::Mp4Options options;
    options.preset = presets[state.range(0)];
    options.crf = int(state.range(1));
    state.SetLabel(options.preset);
    encode_clip(state, [&options](benchmark::State& s, quartic::plot::Raster& frame) {
        return mp4_clip(s, frame, options);
    });
}

void BM_Gif_120Frames(benchmark::State& state) {
    encode_clip(state, [](benchmark::State& s, quartic::plot::Raster& frame) {
        quartic::video::GifEncoder gif(W, H, fps);
        for (int t = 0; t < frames; ++t) {
            s.PauseTiming();
            draw_frame(frame, t);
            s.ResumeTiming();
            gif.add({frame.pixels.data(), frame.width, frame.height, frame.stride()});
        }
        return gif.finish().size();
    });
}

}  // namespace

BENCHMARK(BM_AnimationFrames)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Mp4_120Frames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Mp4_Preset)
    ->ArgNames({"preset", "crf"})
    ->ArgsProduct({{0, 1, 2}, {18, 20, 23}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_Gif_120Frames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
