// SPDX-License-Identifier: BSD-3-Clause
// kind: flip_timing, read and checked (templates/SCHEMA.md).
#include "report/kinds/flip_timing/spec.hpp"

namespace quartic::report {

const KeyTable<FlipTimingSpec>& FlipTimingSpec::keys() {
    static const KeyTable<FlipTimingSpec> table{
        {"C1", &FlipTimingSpec::C1, Bounds::above_up_to(0, 1e12),
         "the normalized form: y(0) on the plateau, C3 = C1 (1 − δ)"},
        {"moments", &FlipTimingSpec::moments, Bounds::any(), "[8, 5, 3] has exact binary scalings"},
        // δ in (0, 1); below 1e-12 a double state no longer resolves the gap well enough
        // for RK4.
        {"distance_range", &FlipTimingSpec::distance_range, Bounds{1e-12, 1, false, true},
         "δ on a logarithmic grid"},
        {"samples", &FlipTimingSpec::samples, Bounds::closed(2, 1000), "distances δ"},
        {"plateau_level", &FlipTimingSpec::level, Bounds{0, 1, true, true},
         "the plateau is \\|ω2\\| ≥ level · max\\|ω2\\|"},
        {"rk4", &FlipTimingSpec::rk4, Bounds::any(), "measure with RK4 too"},
        {"rk4_steps", &FlipTimingSpec::rk4_steps, Bounds::closed(256, 1e7), "RK4 steps per period"},
    };
    return table;
}

void read_spec(MapReader& top, FlipTimingSpec& spec) {
    read_keys(top, FlipTimingSpec::keys(), spec);
}

// With RK4, each distance keeps every step over 1.4 periods (core::flip_timing_curve):
// 72 bytes a step (times, the trajectory, the samples) and about 6 times the cost of a
// sparse-sampled step (measured: 1.4e7 steps in 4.5 s).
Work work(const FlipTimingSpec& spec, const FigureSettings&) {
    Work w;
    if (!spec.rk4) return w;
    const double steps = 1.4 * double(spec.rk4_steps);
    w.rk4_steps = {6 * steps * spec.samples, {"rk4_steps", "samples"}};
    w.memory_bytes = {72 * steps, {"rk4_steps"}};
    return w;
}

}  // namespace quartic::report
