#pragma once
// The work an experiment asks for, estimated from its spec before anything is computed
// and held to one budget (docs/design.md §3, "Costs"), so that what `check` accepts
// finishes in about a minute and within 1 GiB on the 2-core machine. Each kind gives
// its estimate (`Work work(const KindSpec&)` in kinds/KIND.cpp); experiment.cpp checks it
// with the other keys, at the position of the key that drives it.
#include <string_view>
#include <vector>

namespace quartic::report {

// One estimate and the keys that set it, most telling first: a refusal points at the
// first the file gives (else at `kind`) and names them all.
struct Cost {
    double value = 0;
    std::vector<std::string_view> keys;
};

struct Work {
    // RK4 steps over every integration of the figure, in units of one step of a rigid
    // body's sparse-sampled RK4 (measured 20 M steps/s; the 1D quartic runs 40-70 M/s and
    // counts as one too; flip timing, which keeps every step, counts 6).
    Cost rk4_steps;
    Cost memory_bytes;  // the largest buffer the figure holds at once
    Cost frame_pixels;  // animation frames × pixels per frame (both formats)
};

// About a minute each on the 2-core machine: 1e9 steps of 50 ns; 1e9 animation pixels
// at the measured 2.3 s per 120 frames of 960 x 540 with both encoders (37 s).
inline constexpr double rk4_step_budget = 1e9;
inline constexpr double memory_budget = 1024.0 * 1024 * 1024;  // 1 GiB
inline constexpr double frame_pixel_budget = 1e9;

}  // namespace quartic::report
