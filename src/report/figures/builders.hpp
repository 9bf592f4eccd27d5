#pragma once
// The figure of an experiment: each kind's builder (declared beside its spec in
// report/kinds/KIND.hpp, defined in figures/KIND.cpp) takes the validated experiment and
// the style to draw with, and returns the figure, its data and metrics.
#include "plot/style.hpp"
#include "report/experiment.hpp"
#include "report/figures/built_figure.hpp"

namespace quartic::report {

// Dispatches on e.spec.
BuiltFigure build_figure(const Experiment& e, const plot::Style& style);

}  // namespace quartic::report
