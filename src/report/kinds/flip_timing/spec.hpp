// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: flip_timing: the Dzhanibekov flip interval and plateau fraction against the
// distance δ = 1 - C3/C1 to the separatrix.
#include <vector>

#include "core/flip_timing.hpp"
#include "core/rigid_body.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

struct FlipTimingSpec {
    static constexpr std::string_view name = "flip_timing";
    static constexpr FigureSize default_size{8, 4.5};
    static const KeyTable<FlipTimingSpec>& keys();

    double C1 = 1;
    core::Vec3 moments{8, 5, 3};
    Interval distance_range{1e-8, 0.5};  // δ = 1 - C3/C1, on a log grid
    int samples = 25;
    double level = 0.9;  // the plateau: |ω2| >= level · max|ω2|
    bool rk4 = true;
    long rk4_steps = 16384;  // per period
};

void read_spec(MapReader& top, FlipTimingSpec& spec);
Work work(const FlipTimingSpec& spec, const FigureSettings& figure);

// The flip interval T/2 and the plateau fraction at each distance δ.
struct FlipTimingCurves {
    std::vector<double> distance, flip, plateau;
};

struct FlipTimingResult {
    FlipTimingCurves line;                      // spectral, on the dense grid
    std::vector<double> asymptote;              // 2 ln(4/√δ)/√C1 at line.distance
    std::vector<core::FlipTimingPoint> points;  // spectral and (when asked) RK4, samples
    FlipTimingCurves rk4;                       // the RK4 values of points
    // Over the points, when RK4 ran: max relative |ΔT/2|, max |Δ plateau|, max drift.
    double max_relative_flip_error = 0, max_plateau_error = 0, energy_drift = 0;
};

FlipTimingResult compute(const Experiment& e, const FlipTimingSpec& spec);
Json figure_data(const Experiment& e, const FlipTimingSpec& spec, const FlipTimingResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const FlipTimingSpec& spec,
                                   const FlipTimingResult& r);
plot::Figure draw(const Experiment& e, const FlipTimingSpec& spec, const FlipTimingResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
