#pragma once
// kind: flip_timing: the Dzhanibekov flip interval and plateau fraction against the
// distance δ = 1 - C3/C1 to the separatrix.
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
Work work(const FlipTimingSpec& spec);
BuiltFigure build_figure(const Experiment& e, const FlipTimingSpec& spec, const plot::Style& style);

}  // namespace quartic::report
