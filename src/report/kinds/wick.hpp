#pragma once
// kind: wick: the Wick rotation (0,+1) -> (0,-1) (Discussion, Fig. S1): real-time
// amplitude² ε; the imaginary-time bounce uses -ε, the transit +ε.
#include "report/kinds/kind.hpp"

namespace quartic::report {

struct WickSpec {
    static constexpr std::string_view name = "wick";
    static constexpr FigureSize default_size{10, 5};
    static const KeyTable<WickSpec>& keys();

    Interval t_range{-4, 4};
    Interval y_range{-4, 4};
    double energy = 1;
    int samples = 400;
    int markers = 33;
};

void read_spec(MapReader& top, WickSpec& spec);
Work work(const WickSpec& spec);
BuiltFigure build_figure(const Experiment& e, const WickSpec& spec, const plot::Style& style);

}  // namespace quartic::report
